"""The particle exchange (couplingProperties `exchange manyToMany|allreduce`) on 1 ... 8
ranks, with DEM (`processors`) and CFD (decomposeParDict) grids that line up and that do
not: simple, and an irregular manual one (Debian's OpenFOAM ships scotch and metis as
dummy stubs): cells dealt to the ranks in interleaved slabs, so that the sub-domains are
not boxes and their bounding boxes overlap - a centre lies in several ranks' boxes but in
one rank's cells.

The case: a lattice of 1.5 mm spheres (non-touching, no gravity: the DEM is the same at
any decomposition, so every difference is the coupling's) moving at 0.2-0.4 m/s through a
non-uniform gas held fixed by the driver, 2.5 mm cells, so particles are cut by cell and
processor faces and some cross processors during the run; voidage divided (the halo
ranks add volume), one particle outside the mesh.  Against the serial run with the
old exchange (allreduce), every coupling interval:
  - the gas source int Ksl (U - Us) dV and the drag summed over the particles (1e-12
    relative to |sum f|), the solid volume sum (1 - eps) V (1e-12), min eps;
  - each particle's drag as LIGGGHTS applied it (dump f_dragforce at the end; 1e-12 of
    the largest): every particle gets exactly one force, the serial one;
  - third law within each run (1e-12) and the solid volume = the particles' volume
    inside the mesh (1e-12), the particle outside counted once;
  - serial manyToMany equals serial allreduce bit for bit (the same order of sums);
  - the per-rank report (postProcessing/exchange.json) adds up: its ranks and cells are the
    run's, the couplings are the intervals after the start-up exchange, the DEM ranks own
    every particle once, the CFD ranks locate every particle inside the mesh once, and
    what the ranks send is what they receive.
Usage: test_exchange.py np2|np4|np8"""
import json
import math
import os
import re
import sys
sys.path.insert(0, os.path.join(os.environ.get("CFDDEM_ROOT", os.path.join(os.path.dirname(__file__), "../..")), "tools"))
from cfddem.case import casekit as ck

which = sys.argv[1] if len(sys.argv) > 1 else "np2"
chk = ck.Checks()
lo, hi, n = (0, 0, 0), (0.02, 0.02, 0.04), (8, 8, 16)
dt, N, K = 1e-5, 10, 4
D = 0.0015

# (np, DEM processors, CFD decomposition, exchange, lined up: a particle's DEM rank is the
# rank of its cells, True / False / None: not asked).  The same grid cuts at the same planes
# in both, but LIGGGHTS numbers the ranks z fastest (MPI's Cartesian order) and OpenFOAM's
# simple x fastest: with two directions cut they agree only with 'map xyz'
runs = {
    "np2": [(2, "2 1 1", ("simple", "(1 1 2)"), "manyToMany", False),
            (2, "2 1 1", ("simple", "(1 1 2)"), "allreduce", None),
            (2, "1 1 2", ("simple", "(1 1 2)"), "manyToMany", True)],
    "np4": [(4, "2 2 1 map xyz", ("simple", "(2 2 1)"), "manyToMany", True),
            (4, "2 2 1", ("simple", "(2 2 1)"), "manyToMany", False),   # the same planes, ranks 1 and 2 swapped
            (4, "1 1 4", ("manual", None), "manyToMany", None),          # irregular
            (4, "1 2 2", ("simple", "(2 1 2)"), "allreduce", None)],
    "np8": [(8, "2 2 2 map xyz", ("simple", "(2 2 2)"), "manyToMany", True),
            (8, "1 2 4", ("manual", None), "manyToMany", None),
            (8, "4 2 1", ("simple", "(1 2 4)"), "manyToMany", False)],
}[which]


def make_case(name, nprocs, dem_grid, cfd, exchange):
    case = ck.work_dir(f"exchange-{name}")
    ck.box_case(case, lo, hi, n, U_in=(0, 0, 1.0), deltaT=dt * N, endTime=K * dt * N,
                coupling=dict(demScript="in.liggghts", couplingInterval=N, voidage="divided",
                              modelType="A", interpolation="cellPoint", alphaMin=0.05,
                              allowDemOutsideMesh="true", exchange=exchange))
    cells = []
    for k in range(n[2]):
        for j in range(n[1]):
            for i in range(n[0]):
                x, y, z = (i + .5) * 0.0025, (j + .5) * 0.0025, (k + .5) * 0.0025
                cells.append((0.3 * math.sin(200 * y), -0.2 * math.cos(150 * z), 1.0 + 0.5 * math.sin(300 * x)))
    txt = open(f"{case}/0/U").read().replace(
        "internalField uniform (0 0 1.0);",
        "internalField nonuniform List<vector> %d (%s);" % (len(cells), " ".join("(%r %r %r)" % c for c in cells)))
    open(f"{case}/0/U", "w").write(txt)
    pre = f"processors {dem_grid}\n" if nprocs > 1 else ""
    dem = ck.dem_header((-0.005, -0.005, -0.005), (0.025, 0.025, 0.045), dt, N, gravity=False, pre=pre)
    dem += f"""lattice sc 0.0021 origin 0.31 0.27 0.23
region pts block 0.0003 0.0197 0.0003 0.0197 0.0003 0.0397 units box
create_atoms 1 region pts units box
create_atoms 1 single 0.022 0.01 0.01 units box
set group all diameter {D} density 2500
variable vx atom 0.2*sin(900*z)
variable vy atom -0.3*cos(700*x)
variable vz atom 0.4*sin(500*y)
velocity all set v_vx v_vy v_vz
dump drag all custom {N * K} drag.dump id x y z f_dragforce[1] f_dragforce[2] f_dragforce[3]
dump_modify drag sort id
"""
    ck.write(f"{case}/in.liggghts", dem)
    if cfd:
        method, coeffs = cfd
        body = f"numberOfSubdomains {nprocs};\nmethod {method};\n"
        if coeffs:
            body += f"coeffs {{ n {coeffs}; }}\n"
        if method == "manual":
            # interleaved slabs of 2 x 3 x 5 cells, dealt round the ranks: non-convex
            # sub-domains whose bounding boxes span most of the mesh
            owner = [((i // 2) + 2 * (j // 3) + 3 * (k // 5)) % nprocs
                     for k in range(n[2]) for j in range(n[1]) for i in range(n[0])]
            body += 'coeffs { dataFile "cellDecomposition"; }\n'
            ck.foam(f"{case}/constant/cellDecomposition", "labelList",
                    "%d\n(\n%s\n)\n" % (len(owner), "\n".join(map(str, owner))))
        ck.foam(f"{case}/system/decomposeParDict", "dictionary", body)
    _, log = ck.run_driver(case, nprocs, split=None)
    return case, log


def last_dump(path):
    """position -> (fx, fy, fz) of the last snapshot.  By position, not id: LIGGGHTS'
    create_atoms numbers the particles per processor, and the positions (no contacts) are
    the same at any decomposition (to a few 1e-17 m; rounded to 1e-10 m here)."""
    lines = open(path).read().split("ITEM: TIMESTEP")[-1].splitlines()
    at = next(k for k, l in enumerate(lines) if l.startswith("ITEM: ATOMS"))
    out = {}
    for l in lines[at + 1:]:
        w = l.split()
        if len(w) >= 7:
            out[tuple(round(float(v), 10) for v in w[1:4])] = tuple(float(v) for v in w[4:7])
    return out


def figures(case, log, tag, nprocs):
    rows = ck.read_table(f"{case}/coupling.dat")
    created = sum(int(m) for m in re.findall(r"Created (\d+) atoms", open(f"{case}/log.liggghts").read()))
    Vin = (created - 1) * math.pi / 6 * D ** 3
    worst = 0.0
    for r in rows:
        f, src = r[7:10], r[2:5]
        worst = max(worst, math.dist(f, src) / (math.hypot(*f) or 1.0))
    chk.below(f"{tag}: third law |sum f - int Ksl (U-Us) dV| / |sum f|, worst of {len(rows)} intervals", worst, 1e-12)
    chk.rel(f"{tag}: solid volume on the mesh = particles inside, last interval", rows[-1][1], Vin, 1e-12)
    chk.true(f"{tag}: the particle outside the mesh counted once, every interval",
             all(int(r[10]) == 1 for r in rows), f"(lost {[int(r[10]) for r in rows]})")
    chk.true(f"{tag}: outside-the-mesh warning printed", "outside the CFD mesh" in log)
    report(case, tag, nprocs, len(rows), created)
    return rows, last_dump(f"{case}/drag.dump")


def report(case, tag, nprocs, intervals, created):
    """postProcessing/exchange.json against the run's own figures (its ranks and mesh, the
    particles LIGGGHTS created, the intervals in coupling.dat)"""
    path = f"{case}/postProcessing/exchange.json"
    chk.true(f"{tag}: {path} written", os.path.exists(path))
    if not os.path.exists(path):
        return
    r = json.load(open(path))
    ranks = r["ranks"]
    chk.true(f"{tag}: exchange.json: the run's ranks", ranks == nprocs, f"({ranks} vs {nprocs})")
    rank_sum = lambda k: sum(r["perRank"][k])     # noqa: E731  (per coupling, summed over the ranks)
    chk.true(f"{tag}: exchange.json: one entry per rank for every figure",
             all(len(v) == ranks for v in r["perRank"].values()), f"({ranks} ranks)")
    chk.true(f"{tag}: exchange.json: one coupling per interval of coupling.dat (the start-up exchange not counted)",
             r["couplings"] == intervals, f"({r['couplings']} vs {intervals})")
    chk.true(f"{tag}: exchange.json: the particles LIGGGHTS created", r["particles"] == created,
             f"({r['particles']} vs {created})")
    chk.true(f"{tag}: exchange.json: the ranks' cells are the mesh's", rank_sum("cells") == n[0] * n[1] * n[2],
             f"({rank_sum('cells')})")
    chk.rel(f"{tag}: exchange.json: each particle owned by one DEM rank", rank_sum("demLocal"), created, 1e-12)
    chk.rel(f"{tag}: exchange.json: each particle inside the mesh located by one CFD rank", rank_sum("located"),
            created - 1, 1e-12)
    chk.true(f"{tag}: exchange.json: a rank weighs at least the particles it located",
             all(w >= l for w, l in zip(r["perRank"]["weighed"], r["perRank"]["located"])))
    sent, received = rank_sum("bytesSent"), rank_sum("bytesReceived")
    chk.below(f"{tag}: exchange.json: bytes sent - bytes received over the ranks (/ bytes sent)",
              abs(sent - received) / max(sent, 1.0), 1e-12)
    chk.true(f"{tag}: exchange.json: bytes move between ranks only", (sent > 0) == (ranks > 1), f"({sent:.0f} B)")
    chk.true(f"{tag}: exchange.json: every time finite and not negative",
             all(math.isfinite(t) and t >= 0 for k, v in r["perRank"].items() if k.endswith("Time") for t in v))


ref_case, ref_log = make_case("serial-allreduce", 1, None, None, "allreduce")
ref_rows, ref_drag = figures(ref_case, ref_log, "serial allreduce", 1)
scale_f = max(math.hypot(*r[7:10]) for r in ref_rows)
fmax = max(math.hypot(*f) for f in ref_drag.values())
chk.true("serial: drag is not trivially zero", scale_f > 1e-9 and fmax > 0, f"(|sum f| {scale_f:.3g} N)")
print(f"[reference] serial allreduce: {len(ref_drag)} particles, |sum f| {scale_f:.4g} N, largest |f_i| {fmax:.4g} N")

if which == "np2":
    case, log = make_case("serial-manyToMany", 1, None, None, "manyToMany")
    rows, drag = figures(case, log, "serial manyToMany", 1)
    chk.true("serial manyToMany = serial allreduce bit for bit (coupling.dat, every interval)", rows == ref_rows)
    chk.true("serial manyToMany = serial allreduce bit for bit (each particle's drag)", drag == ref_drag)

for nprocs, dem_grid, cfd, exchange, lined_up in runs:
    name = f"np{nprocs}-dem{dem_grid.replace(' ', '')}-{cfd[0]}{(cfd[1] or '').replace(' ', '').strip('()')}-{exchange}"
    tag = f"np {nprocs}, DEM {dem_grid}, CFD {cfd[0]} {cfd[1] or ''}, {exchange}"
    case, log = make_case(name, nprocs, dem_grid, cfd, exchange)
    rows, drag = figures(case, log, tag, nprocs)
    dv = max(abs(a[1] - b[1]) / b[1] for a, b in zip(rows, ref_rows))
    ds = max(math.dist(a[2:5], b[2:5]) / scale_f for a, b in zip(rows, ref_rows))
    de = max(abs(a[5] - b[5]) for a, b in zip(rows, ref_rows))
    chk.true(f"{tag}: as many intervals as serial", len(rows) == len(ref_rows))
    chk.below(f"{tag}: solid volume vs serial, worst interval (relative)", dv, 1e-12)
    chk.below(f"{tag}: gas source vs serial, worst interval (/|sum f|)", ds, 1e-12)
    chk.below(f"{tag}: min eps vs serial, worst interval", de, 1e-12)
    chk.true(f"{tag}: every particle of the serial run has a drag", set(drag) == set(ref_drag),
             f"({len(drag)} vs {len(ref_drag)})")
    worst = max((math.dist(drag[i], ref_drag[i]) for i in ref_drag if i in drag), default=1.0) / fmax
    chk.below(f"{tag}: each particle's drag vs serial, worst (/ largest |f_i|)", worst, 1e-12)
    m = re.search(r"cfdDem check: balance over .*", log)
    if m:
        print(f"[{tag}] {m.group(0)}")
    if lined_up is not None:
        # the particles whose forces stay on their DEM rank: exchange.json's demOwnedHere
        # over the particles located (each owned once), and the start-up line and warning
        r = json.load(open(f"{case}/postProcessing/exchange.json"))["perRank"]
        share = sum(r["demOwnedHere"]) / max(sum(r["located"]), 1)
        said = re.search(r"cfdDem check: (\S+) % of the particles have their centre in their own DEM rank's cells", log)
        warned = "are in the cells of their own DEM rank" in log and "map xyz" in log
        if lined_up:
            chk.true(f"{tag}: lined up: >= 90 % of the particles in their own DEM rank's cells, no warning",
                     share >= 0.9 and not warned, f"({100 * share:.1f} %, warned {warned})")
        else:
            chk.true(f"{tag}: not lined up: < 80 % of the particles in their own DEM rank's cells, a warning naming 'map xyz'",
                     share < 0.8 and warned, f"({100 * share:.1f} %, warned {warned})")
        chk.true(f"{tag}: the start-up line gives the share", said is not None and
                 abs(float(said.group(1)) / 100 - share) < 0.05, f"({said.group(0) if said else 'no line'})")
chk.done()
