"""Voidage: the solid volume on the mesh equals the particles' volume (1e-12),
for `centre` and `divided`, with particles cut by walls and cell faces, one
particle outside the mesh (reported, not counted), serial and on 2 / 4 / 8 ranks
with the DEM split along z and the CFD along x (x y, x y z): grids that do not line up.  Divided: every cell's eps against the
29 sub-points of equal volume evaluated here (centre; 6 axis and 8 diagonal
directions at the radii halving the two shells; parts beyond a wall to the
centre's cell), 1e-12: particles wholly inside one cell and cut ones alike."""
import math
import os
import re
import sys
sys.path.insert(0, os.path.join(os.environ.get("CFDDEM_ROOT", os.path.join(os.path.dirname(__file__), "../..")), "tools"))
from cfddem.case import casekit as ck

nprocs = int(sys.argv[1]) if len(sys.argv) > 1 else 1
chk = ck.Checks()
lo, hi, n = (0, 0, 0), (0.02, 0.02, 0.02), (5, 5, 5)
R = 0.0015
dt, N = 1e-5, 5

def divided_reference(P, lo, hi, n):
    """eps per cell (OpenFOAM's order, x fastest) of the 29 equal-volume sub-points."""
    dirs = [tuple(float(d == k) * s for k in range(3)) for d in range(3) for s in (1, -1)]
    dirs += [(a / math.sqrt(3), b / math.sqrt(3), c / math.sqrt(3)) for a in (-1, 1) for b in (-1, 1) for c in (-1, 1)]
    r1, r2 = ((1 / 29 + 15 / 29) / 2) ** (1 / 3), ((15 / 29 + 1) / 2) ** (1 / 3)
    pts = [(0.0, 0.0, 0.0)] + [tuple(r1 * e for e in d) for d in dirs] + [tuple(r2 * e for e in d) for d in dirs]
    h = [(hi[k] - lo[k]) / n[k] for k in range(3)]
    Vc = h[0] * h[1] * h[2]
    Vs = [0.0] * (n[0] * n[1] * n[2])

    def cell(x):
        if not all(lo[k] <= x[k] <= hi[k] for k in range(3)):
            return None
        i = [min(int((x[k] - lo[k]) / h[k]), n[k] - 1) for k in range(3)]
        return i[0] + n[0] * (i[1] + n[1] * i[2])
    whole = 0
    for x, y, z, r in P:
        c0 = cell((x, y, z))
        if c0 is None:
            continue
        cells = [cell((x + r * o[0], y + r * o[1], z + r * o[2])) for o in pts]
        whole += all(c == c0 for c in cells)
        for c in cells:
            Vs[c0 if c is None else c] += 4 / 3 * math.pi * r ** 3 / 29
    return [1 - v / Vc for v in Vs], whole


eps_divided = None    # the unsmoothed divided voidage, serial: the smoothed run is compared with it
for voidage, smooth in (("centre", 0), ("divided", 0), ("divided", 0.006)):
    tag = voidage + (f"-smoothed{smooth:g}" if smooth else "")
    case = ck.work_dir(f"voidage-{tag}-np{nprocs}")
    extra = dict(smoothingLength=smooth) if smooth else {}
    ck.box_case(case, lo, hi, n, deltaT=dt * N, endTime=2 * dt * N,
                coupling=dict(demScript="in.liggghts", couplingInterval=N, voidage=voidage,
                              alphaMin=0.01, allowDemOutsideMesh="true", **extra))
    # lattice of 3 mm spheres, centres 0.5 mm from the walls (cut by them), one outside
    dem = ck.dem_header((-0.01, -0.01, -0.01), (0.03, 0.03, 0.03), dt, N, gravity=False,
                        pre="processors 1 1 *\n" if nprocs > 1 else "")
    dem += f"""lattice sc 0.0045 origin 0.111 0.111 0.111
region pts block 0.0004 0.0196 0.0004 0.0196 0.0004 0.0196 units box
create_atoms 1 region pts units box
create_atoms 1 single 0.025 0.01 0.01 units box
set group all diameter {2 * R} density 2500
dump pos all custom 1000 atoms.dump id x y z radius
"""
    ck.write(f"{case}/in.liggghts", dem)
    _, log = ck.run_driver(case, nprocs, {2: (2, 1, 1), 4: (2, 2, 1), 8: (2, 2, 2)}.get(nprocs, (2, 1, 1)))
    created = sum(int(m) for m in re.findall(r"Created (\d+) atoms", open(f"{case}/log.liggghts").read()))
    inside = created - 1
    Vref = inside * 4.0 / 3.0 * math.pi * R ** 3
    rows = ck.read_table(f"{case}/coupling.dat")
    last = rows[-1]
    print(f"[{tag}, np {nprocs}] {created} particles created, {inside} inside the mesh")
    chk.rel(f"{tag} np{nprocs}: solid volume on the mesh sum((1-eps)V) [m3]", last[1], Vref, 1e-12)
    chk.below(f"{tag} np{nprocs}: cells clipped (min eps must exceed alphaMin 0.01)", 0.01 - last[5], 0)
    chk.true(f"{tag} np{nprocs}: particle outside the mesh reported", int(last[10]) == 1,
             f"(lost = {int(last[10])}, expected 1)")
    chk.true(f"{tag} np{nprocs}: warning printed", "outside the CFD mesh" in log)
    if smooth and nprocs == 1:
        # the filter spreads: the densest cell holds less than without it (by 8 % measured; a
        # filter that did nothing would give the same value: 3 % asked), none goes negative
        eps = ck.read_internal_field(f"{case}/{2 * dt * N:g}/voidfraction")
        if chk.true(f"{tag} np{nprocs}: eps written per cell, in (0, 1] everywhere",
                    eps is not None and len(eps) == 125 and all(0 < e <= 1 for e in eps)):
            densest = max(1 - e for e in eps_divided)
            chk.below(f"{tag} np{nprocs}: the densest cell's solid fraction, at least 3 % below the unsmoothed "
                      f"run's {densest:.4f}", max(1 - e for e in eps), 0.97 * densest)
    if voidage == "divided" and nprocs == 1 and not smooth:
        eps = ck.read_internal_field(f"{case}/{2 * dt * N:g}/voidfraction")
        eps_divided = eps
        if chk.true("divided np1: the written voidfraction has a value per cell", eps is not None and len(eps) == 125):
            ref, whole = divided_reference(ck.read_dump(f"{case}/atoms.dump"), lo, hi, n)
            err = max(abs(a - b) for a, b in zip(eps, ref))
            print(f"[divided] {whole} particles wholly inside one cell, the others cut by faces or walls")
            chk.below("divided np1: largest |eps - eps from the 29 sub-points evaluated here| over the cells",
                      err, 1e-12)

# The filter's length: one particle (centre voidage: its volume in one cell) at the centre of
# a 42 mm cube of 2 mm cells, smoothingLength 4 mm. The discrete diffusion on a uniform grid
# grows the variance of the distribution by exactly 2 tau = smoothingLength^2 in each
# direction, and keeps its total and (the walls symmetric about it) its mean; the walls, 5.25
# lengths away, take about 2e-5 of the variance.
if nprocs == 1:
    L, ell = 0.042, 0.004
    nc = (21, 21, 21)
    case = ck.work_dir("voidage-smoothing-length")
    ck.box_case(case, (0, 0, 0), (L, L, L), nc, deltaT=dt * N, endTime=dt * N,
                coupling=dict(demScript="in.liggghts", couplingInterval=N, voidage="centre",
                              alphaMin=0.01, smoothingLength=ell))
    dem = ck.dem_header((0, 0, 0), (L, L, L), dt, N, gravity=False)
    dem += """create_atoms 1 single 0.021 0.021 0.021 units box
set group all diameter 0.001 density 2500
"""
    ck.write(f"{case}/in.liggghts", dem)
    ck.run(["blockMesh"], case, "log.blockMesh")
    ck.run([ck.build_bin("couplingDriver")], case, "log.driver")
    eps = ck.read_internal_field(f"{case}/{dt * N:g}/voidfraction")
    h = L / nc[0]
    Vc = h ** 3
    mass = mean = None
    if chk.true("smoothing length: voidfraction written per cell", eps is not None and len(eps) == 21 ** 3):
        a = [(1 - e) * Vc for e in eps]
        xyz = [((i + 0.5) * h, (j + 0.5) * h, (k + 0.5) * h)
               for k in range(nc[2]) for j in range(nc[1]) for i in range(nc[0])]
        mass = sum(a)
        mean = [sum(w * p[d] for w, p in zip(a, xyz)) / mass for d in range(3)]
        var = [sum(w * (p[d] - mean[d]) ** 2 for w, p in zip(a, xyz)) / mass for d in range(3)]
        chk.rel("smoothing length: solid volume kept", mass, math.pi / 6 * 1e-9, 1e-12)
        for d, c0 in enumerate((0.021, 0.021, 0.021)):
            chk.below(f"smoothing length: mean position {'xyz'[d]} kept [m]", abs(mean[d] - c0), 1e-12)
            chk.rel(f"smoothing length: variance in {'xyz'[d]} = smoothingLength^2", var[d], ell ** 2, 1e-4)
        chk.below("smoothing length: the particle's cell holds less than a third of it", max(a) / mass, 1 / 3)
chk.done()
