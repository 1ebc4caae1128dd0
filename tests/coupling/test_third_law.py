"""Newton's third law every coupling interval: the drag summed over the
particles equals the gas source int Ksl (U - Us) dV (computed by the driver
from the fields) to round-off; for couple/cfd/force also against the force
LIGGGHTS itself applied (its fix's f_cfd2 sum, printed by the DEM script).
Model A and B, cell-valued and cellPoint-interpolated gas velocity, centre and
divided voidage, the smoothed solid fraction and momentum exchange (smoothingLength,
particleVoidage cellPoint), non-uniform gas, particles with different velocities."""
import math
import os
import sys
sys.path.insert(0, os.path.join(os.environ.get("CFDDEM_ROOT", os.path.join(os.path.dirname(__file__), "../..")), "tools"))
from cfddem.case import casekit as ck

nprocs = int(sys.argv[1]) if len(sys.argv) > 1 else 1
chk = ck.Checks()
lo, hi, n = (0, 0, 0), (0.02, 0.02, 0.04), (5, 5, 10)
dt, N, K = 1e-5, 10, 4
variants = [
    ("B", "cell", "centre", "couple/cfd/force"),
    ("A", "cell", "divided", "couple/cfd/force"),
    ("B", "cellPoint", "divided", "couple/cfd/force"),
    ("A", "cellPoint", "centre", "couple/cfd/force/implicit"),
    # smoothed solid fraction and momentum exchange (over 6 mm, 1.5 cells), eps at the particle
    ("B", "cellPoint", "divided", "couple/cfd/force", 0.006),
    ("A", "cellPoint", "divided", "couple/cfd/force/implicit", 0.006),
]
if nprocs > 1:
    # under mpirun: the smoothed variants (the filter's fluxes cross the processor faces)
    variants = [v for v in variants if len(v) > 4]
for model, interp, voidage, fix, *smooth in variants:
    tag = f"{model}-{interp}-{voidage}-{fix.split('/')[-1]}" + (f"-smooth{smooth[0]:g}" if smooth else "")
    case = ck.work_dir(f"thirdlaw-{tag}-np{nprocs}")
    extra = dict(smoothingLength=smooth[0], particleVoidage="cellPoint") if smooth else {}
    ck.box_case(case, lo, hi, n, U_in=(0, 0, 1.0), deltaT=dt * N, endTime=K * dt * N,
                coupling=dict(demScript="in.liggghts", couplingInterval=N, voidage=voidage,
                              modelType=model, interpolation=interp, alphaMin=0.05, **extra))
    # non-uniform interstitial gas velocity (held fixed by the driver)
    cells = []
    for k in range(n[2]):
        for j in range(n[1]):
            for i in range(n[0]):
                x, y, z = (i + .5) * 0.004, (j + .5) * 0.004, (k + .5) * 0.004
                cells.append((0.3 * math.sin(200 * y), -0.2 * math.cos(150 * z), 1.0 + 0.5 * math.sin(300 * x)))
    txt = open(f"{case}/0/U").read().replace(
        "internalField uniform (0 0 1.0);",
        "internalField nonuniform List<vector> %d (%s);" % (len(cells), " ".join("(%r %r %r)" % c for c in cells)))
    open(f"{case}/0/U", "w").write(txt)
    dem = ck.dem_header(lo, hi, dt, N, force=fix, gravity=False, pre="processors 1 1 2\n" if nprocs > 1 else "")
    dem += """lattice sc 0.0037 origin 0.2 0.3 0.25
region pts block 0.0003 0.0197 0.0003 0.0197 0.0003 0.0397 units box
create_atoms 1 region pts units box
set group all diameter 0.002 density 2500
variable vx atom 0.2*sin(900*z)
variable vy atom -0.1*cos(700*x)
variable vz atom 0.4*sin(500*y)
velocity all set v_vx v_vy v_vz
variable sx equal f_cfd2[1]
variable sy equal f_cfd2[2]
variable sz equal f_cfd2[3]
fix pr all print 1 "${sx} ${sy} ${sz}" file dragsum.dat screen no title "# sum of dragforce"
"""
    ck.write(f"{case}/in.liggghts", dem)
    # under mpirun the mesh is cut across x, the DEM across z: the decompositions do not line up
    ck.run_driver(case, nprocs, (2, 1, 1))
    rows = ck.read_table(f"{case}/coupling.dat")
    dem_sum = ck.read_table(f"{case}/dragsum.dat")
    worst = worst_dem = 0.0
    for k, r in enumerate(rows, start=1):
        src, f = r[2:5], r[7:10]
        scale = math.sqrt(sum(a * a for a in f)) or 1.0
        worst = max(worst, math.sqrt(sum((a - b) ** 2 for a, b in zip(src, f))) / scale)
        if fix == "couple/cfd/force" and k < len(rows):
            # forces of coupling k act on DEM steps kN+1 ... (k+1)N; print lines start at step 1
            d = dem_sum[k * N]
            worst_dem = max(worst_dem, math.sqrt(sum((a - b) ** 2 for a, b in zip(src, d))) / scale)
    print(f"[{tag}] |sum f| = {scale:.4g} N over {len(rows)} intervals")
    chk.below(f"{tag}: |sum_i f_i - int Ksl (U-Us) dV| / |sum f|, worst interval", worst, 1e-12)
    if fix == "couple/cfd/force":
        chk.below(f"{tag}: |LIGGGHTS' applied drag - gas source| / |sum f|, worst interval", worst_dem, 1e-12)
    chk.true(f"{tag}: drag is not trivially zero", scale > 1e-9, f"(|sum f| = {scale:.3g} N)")
chk.done()
