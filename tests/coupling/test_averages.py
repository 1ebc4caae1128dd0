"""The time averages users compare with experiments (coupling/averages/particleAverages):
solidFractionMean, particleVelocityMean, particleFractionMean per cell, against a lattice of
spheres translated at a known velocity (no gravity, no contacts, gas moving with them: no
drag), evaluated here independently from the trajectories x_i(t_k) = x_i(0) + v0 t_k at
the ends of the coupling intervals after averageFrom:

  particleFractionMean_c = sum_k sum_{i in c at t_k} V_p dt / (V_c T)          (1e-12)
  particleVelocityMean_c = v0 where a centre has been, 0 elsewhere            (1e-13)
  sum_c solidFractionMean_c V_c = N V_p  (divided voidage: the volume kept)   (1e-12)
  solidFractionMean = particleFractionMean with centre voidage                (1e-12)
  cfdDemState: averagingTime = T                                              (1e-12)

serial and mpirun -np 2 (the mesh cut across the particles' path).  Run with
`test_averages.py [nprocs]`."""
import math
import os
import re
import sys
sys.path.insert(0, os.path.join(os.environ.get("CFDDEM_ROOT", os.path.join(os.path.dirname(__file__), "../..")), "tools"))
from cfddem.case import casekit as ck

nprocs = int(sys.argv[1]) if len(sys.argv) > 1 else 1
chk = ck.Checks()
lo, hi, n = (0, 0, 0), (0.02, 0.02, 0.04), (5, 5, 10)
h = 0.004                                   # cubic cells
dt, N, K = 1e-5, 10, 60                     # DEM dt, couplingInterval, couplings
dtc = dt * N
v0 = (0.5, 0.0, 1.0)                        # [m/s]: 3 mm across, 6 mm up in 6 ms
R = 0.001
averageFrom = 20 * dtc                      # the first 20 intervals are not averaged


def vector_field(path):
    txt = open(path).read()
    m = re.search(r"internalField\s+nonuniform\s+List<vector>\s*(\d+)\s*\((.*?)\)\s*;", txt, re.S)
    if not m:
        m = re.search(r"internalField\s+uniform\s+\(([^)]*)\)", txt)
        return None if not m else [tuple(float(w) for w in m.group(1).split())] * (n[0] * n[1] * n[2])
    v = [tuple(float(w) for w in t.split()) for t in re.findall(r"\(([^()]*)\)", m.group(2))]
    assert len(v) == int(m.group(1)), path
    return v


def scalar_field(path):
    v = ck.read_internal_field(path)
    if v is None:
        m = re.search(r"internalField\s+uniform\s+(\S+);", open(path).read())
        v = [float(m.group(1))] * (n[0] * n[1] * n[2])
    return v


for voidage in ("divided", "centre"):
    tag = f"{voidage}-np{nprocs}"
    case = ck.work_dir(f"averages-{tag}")
    ck.box_case(case, lo, hi, n, U_in=v0, deltaT=dtc, endTime=K * dtc,
                coupling=dict(demScript="in.liggghts", couplingInterval=N, voidage=voidage,
                              gasVelocity="U", alphaMin=0.05, averageFrom=averageFrom))
    dem = ck.dem_header(lo, hi, dt, N, gravity=False, pre="processors 2 1 1\n" if nprocs > 1 else "")
    # 2 mm spheres 3.7 mm apart in the lower-left part of the box, all moving with v0
    dem += f"""lattice sc 0.0037 origin 0.2 0.3 0.25
region pts block 0.0012 0.0150 0.0012 0.0188 0.0012 0.0300 units box
create_atoms 1 region pts units box
set group all diameter {2 * R} density 2500
velocity all set {v0[0]} {v0[1]} {v0[2]}
dump pos all custom {K * N} start.dump id x y z
run 0
undump pos
"""
    ck.write(f"{case}/in.liggghts", dem)
    ck.run_driver(case, nprocs, (2, 1, 1))
    tend = f"{K * dtc:g}"
    if nprocs > 1:
        ck.run(["reconstructPar", "-latestTime"], case, "log.reconstructPar")

    # the reference, from the initial positions and v0
    P = [tuple(map(float, l.split()[1:4])) for l in open(f"{case}/start.dump").read().split("ITEM: ATOMS")[1].splitlines()[1:] if l.strip()]
    Vp = 4 / 3 * math.pi * R ** 3
    Vc = h ** 3
    ncell = n[0] * n[1] * n[2]
    frac = [0.0] * ncell
    visited = [False] * ncell
    T = 0.0
    for k in range(1, K + 1):
        t = k * dtc
        if t <= averageFrom + 1e-9 * dtc:
            continue
        T += dtc
        for x, y, z in P:
            X = (x + v0[0] * t, y + v0[1] * t, z + v0[2] * t)
            i, j, l = (int(X[d] / h) for d in range(3))
            c = i + n[0] * (j + n[1] * l)       # blockMesh's cell order
            frac[c] += Vp * dtc
            visited[c] = True
    frac = [f / (Vc * T) for f in frac]

    pf = scalar_field(f"{case}/{tend}/particleFractionMean")
    sf = scalar_field(f"{case}/{tend}/solidFractionMean")
    uv = vector_field(f"{case}/{tend}/particleVelocityMean")
    print(f"[{tag}] {len(P)} spheres, averaged over {T:g} s, {sum(visited)} cells visited")
    scale = max(frac)
    chk.below(f"{tag}: max |particleFractionMean - reference| / max", max(abs(a - b) for a, b in zip(pf, frac)) / scale, 1e-12)
    du = max(math.dist(u, v0 if vis else (0, 0, 0)) for u, vis in zip(uv, visited))
    chk.below(f"{tag}: max |particleVelocityMean - (v0 where visited, else 0)| [m/s]", du, 1e-13)
    chk.rel(f"{tag}: sum solidFractionMean V_c = N V_p [m3]", sum(sf) * Vc, len(P) * Vp, 1e-12)
    if voidage == "centre":
        chk.below(f"{tag}: max |solidFractionMean - particleFractionMean|", max(abs(a - b) for a, b in zip(sf, pf)), 1e-12 * scale)
    state = open(f"{case}/{'processor0/' if nprocs > 1 and not os.path.exists(f'{case}/{tend}/cfdDemState') else ''}{tend}/cfdDemState").read()
    m = re.search(r"averagingTime\s+(\S+);", state)
    chk.true(f"{tag}: cfdDemState records averagingTime", m is not None)
    if m:
        chk.rel(f"{tag}: averagingTime [s]", float(m.group(1)), T, 1e-12)
    if nprocs == 1 and voidage == "divided":
        # the line sampler (cfddem sample) gives the cells' values along a line at 6 mm
        # (the third cell layer), at the cells' centres in x
        rc, out = ck.run([os.path.join(os.environ["CFDDEM_ROOT"], "cfddem"), "sample", case, "--height", "0.0101"], case, "log.sample", check=False)
        rows = list(__import__("csv").reader(open(f"{case}/postProcessing/lines/{tend}/z10.1mm.csv"))) if rc == 0 else [[]]
        chk.true("cfddem sample: exit 0, one row per cell across the width", rc == 0 and len(rows) == n[0] + 1, out[-500:])
        if rc == 0:
            head = rows[0]
            worst = 0.0
            for r in rows[1:]:
                x = float(r[0])
                c = int(x / h) + n[0] * (int(0.01 / h) + n[1] * int(0.0101 / h))
                worst = max(worst, abs(float(r[head.index("particleFractionMean")]) - pf[c]),
                            abs(float(r[head.index("particleVelocityMean_z")]) - uv[c][2]),
                            abs(x - (int(x / h) + 0.5) * h))
            chk.below("cfddem sample: values and positions = the cells' (particleFractionMean, particleVelocityMean_z, x)", worst, 1e-12)
    chk.true(f"{tag}: the drag is zero (the gas moves with the spheres: they keep v0)",
             abs(ck.read_table(f"{case}/coupling.dat")[-1][7]) < 1e-30)
chk.done()
