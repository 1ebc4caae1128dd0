"""Small OpenFOAM + LIGGGHTS cases for the coupling tests (written, never copied)."""
import math
import glob
import os
import re
import subprocess
import sys

HEADER = """FoamFile
{{
    version 2.0;
    format ascii;
    class {cls};
    object {obj};
}}
"""

# the paper's gas and particles (its Table I)
RHO_F = 1.205
MU_F = 1.8e-5
RHO_P = 2500.0
G = 9.81


def write(path, text):
    os.makedirs(os.path.dirname(path) or ".", exist_ok=True)
    with open(path, "w") as f:
        f.write(text)


def edit_file(path, pattern, replacement, expect=1):
    """Replace the regular expression pattern in the file path; exactly `expect` matches, or
    stop naming the file (a test's edit that silently matched nothing would test nothing)"""
    text, n = re.subn(pattern, replacement, open(path).read())
    if n != expect:
        raise SystemExit(f"{path}: expected {expect} match(es) of {pattern!r} to set {replacement!r}, found {n}")
    with open(path, "w") as f:
        f.write(text)


def foam(path, cls, body):
    write(path, HEADER.format(cls=cls, obj=os.path.basename(path)) + body)


def box_case(case, lo, hi, n, U_in=(0, 0, 0), U0=None, deltaT=1e-4, endTime=1e-3,
             writeInterval=None, coupling=None, application="cfdDemFoam"):
    """A blockMesh box with patches inlet (z low), outlet (z high), walls."""
    (x0, y0, z0), (x1, y1, z1) = lo, hi
    U0 = U_in if U0 is None else U0
    foam(f"{case}/system/blockMeshDict", "dictionary", f"""
scale 1;
vertices ( ({x0} {y0} {z0}) ({x1} {y0} {z0}) ({x1} {y1} {z0}) ({x0} {y1} {z0})
           ({x0} {y0} {z1}) ({x1} {y0} {z1}) ({x1} {y1} {z1}) ({x0} {y1} {z1}) );
blocks ( hex (0 1 2 3 4 5 6 7) ({n[0]} {n[1]} {n[2]}) simpleGrading (1 1 1) );
boundary
(
    inlet  {{ type patch; faces ((0 3 2 1)); }}
    outlet {{ type patch; faces ((4 5 6 7)); }}
    walls  {{ type wall; faces ((0 4 7 3) (1 2 6 5) (0 1 5 4) (3 7 6 2)); }}
);
""")
    wi = writeInterval if writeInterval else endTime
    foam(f"{case}/system/controlDict", "dictionary", f"""
application {application};
startFrom startTime; startTime 0; stopAt endTime; endTime {endTime};
deltaT {deltaT}; writeControl runTime; writeInterval {wi};
writeFormat ascii; writePrecision 16; timeFormat general; timePrecision 10;
runTimeModifiable false; adjustTimeStep no;
""")
    foam(f"{case}/system/fvSchemes", "dictionary", """
ddtSchemes { default Euler; }
gradSchemes { default Gauss linear; }
divSchemes { default none; div(phi,U) Gauss limitedLinearV 1; }
laplacianSchemes { default Gauss linear corrected; }
interpolationSchemes { default linear; }
snGradSchemes { default corrected; }
""")
    foam(f"{case}/system/fvSolution", "dictionary", """
solvers { p { solver PCG; preconditioner DIC; tolerance 1e-10; relTol 0; }
          pFinal { $p; relTol 0; }
          "(U|UFinal)" { solver smoothSolver; smoother symGaussSeidel; tolerance 1e-10; relTol 0; } }
PIMPLE { momentumPredictor yes; nOuterCorrectors 1; nCorrectors 2; nNonOrthogonalCorrectors 0;
         pRefCell 0; pRefValue 0; }
""")
    u = "({} {} {})".format(*U_in)
    u0 = "({} {} {})".format(*U0)
    foam(f"{case}/0/U", "volVectorField", f"""
dimensions [0 1 -1 0 0 0 0];
internalField uniform {u0};
boundaryField
{{
    inlet  {{ type fixedValue; value uniform {u}; }}
    outlet {{ type pressureInletOutletVelocity; value uniform {u}; }}
    walls  {{ type slip; }}
}}
""")
    foam(f"{case}/0/p", "volScalarField", """
dimensions [0 2 -2 0 0 0 0];
internalField uniform 0;
boundaryField
{
    inlet  { type fixedFluxPressure; value uniform 0; }
    outlet { type fixedValue; value uniform 0; }
    walls  { type fixedFluxPressure; value uniform 0; }
}
""")
    foam(f"{case}/0/voidfraction", "volScalarField", """
dimensions [0 0 0 0 0 0 0];
internalField uniform 1;
boundaryField
{
    inlet  { type fixedValue; value uniform 1; }   // U at the inlet is then superficial
    ".*"   { type zeroGradient; }
}
""")
    for name, dims, val in (
                            ("Ksl", "[1 -3 -1 0 0 0 0]", "0"),
                            ("Us", "[0 1 -1 0 0 0 0]", "(0 0 0)")):
        cls = "volVectorField" if name == "Us" else "volScalarField"
        foam(f"{case}/0/{name}", cls, f"""
dimensions {dims};
internalField uniform {val};
boundaryField {{ ".*" {{ type zeroGradient; }} }}
""")
    foam(f"{case}/constant/transportProperties", "dictionary",
         f"rho {RHO_F};\nnu {MU_F / RHO_F!r};\n")
    foam(f"{case}/constant/g", "uniformDimensionedVectorField",
         f"dimensions [0 1 -2 0 0 0 0];\nvalue (0 0 {-G});\n")
    if coupling is not None:
        coupling_properties(case, **coupling)


def coupling_properties(case, **entries):
    body = "couplingModel liggghts;\n"
    for k, v in entries.items():
        v = f'"{v}"' if isinstance(v, str) and "/" in v else v
        body += f"{k} {v};\n"
    foam(f"{case}/constant/couplingProperties", "dictionary", body)


def dem_header(lo, hi, dt, N, force="couple/cfd/force", gravity=True, extra="", pre="", boundary="f f f"):
    (x0, y0, z0), (x1, y1, z1) = lo, hi
    g = "fix gravi all gravity 9.81 vector 0.0 0.0 -1.0\n" if gravity else ""
    return f"""units si
atom_style granular
atom_modify map array
boundary {boundary}
newton off
communicate single vel yes
{pre}region domain block {x0} {x1} {y0} {y1} {z0} {z1} units box
create_box 1 domain
neighbor 0.0002 bin
neigh_modify delay 0
fix m1 all property/global kn peratomtypepair 1 800
fix m2 all property/global kt peratomtypepair 1 228.6
fix m3 all property/global gamman peratomtypepair 1 2343.7
fix m4 all property/global gammat peratomtypepair 1 2343.7
fix m5 all property/global coefficientFriction peratomtypepair 1 0.3
pair_style gran model hooke/stiffness tangential history
pair_coeff * *
timestep {dt}
{g}fix integr all nve/sphere
{extra}
fix cfd all couple/cfd couple_every {N} mpi
fix cfd2 all {force}
"""


def run(cmd, cwd, log, check=True, env=None):
    """Run cmd in cwd, output to log; return (returncode, output)."""
    env = dict(os.environ if env is None else env, PWD=os.path.abspath(cwd))
    with open(os.path.join(cwd, log), "w") as f:
        r = subprocess.run(cmd, cwd=cwd, stdout=f, stderr=subprocess.STDOUT, env=env)
    out = open(os.path.join(cwd, log)).read()
    if check and r.returncode != 0:
        print(out[-4000:])
        raise SystemExit(f"FAILED: {' '.join(cmd)} (exit {r.returncode}), log {cwd}/{log}")
    return r.returncode, out


def run_driver(case, nprocs=1, split=(2, 1, 1), log="log.driver"):
    """blockMesh, then couplingDriver in `case`: serial, or under mpirun -np nprocs with the
    mesh decomposed `split` (method simple; None: the case's own decomposeParDict);
    returns (returncode, output)"""
    if split is not None:
        foam(f"{case}/system/decomposeParDict", "dictionary",
             f"numberOfSubdomains {nprocs};\nmethod simple;\ncoeffs {{ n ({split[0]} {split[1]} {split[2]}); }}\n")
    run(["blockMesh"], case, "log.blockMesh")
    cmd = [build_bin("couplingDriver")]
    if nprocs > 1:
        run(["decomposePar", "-force"], case, "log.decomposePar")
        cmd = ["mpirun", "-np", str(nprocs), "--oversubscribe"] + cmd + ["-parallel"]
    return run(cmd, case, log)


def build_bin(name):
    return os.path.join(os.environ["CFDDEM_BUILD"], "bin", name)


def read_table(path, by_step=False):
    """The numbers of a whitespace table ('#' lines skipped).  by_step: one row per value of
    the first column (a step or time), the last one written winning, in ascending order -
    a run continued from a checkpoint appends again the rows after the checkpoint"""
    rows = []
    for line in open(path):
        if line.startswith("#") or not line.strip():
            continue
        rows.append([float(w) for w in line.split()])
    if by_step:
        rows = [r for _, r in sorted({r[0]: r for r in rows}.items())]
    return rows


def function_object_table(case, name):
    """{time: first value} of a function object's output over every start of a run:
    postProcessing/<name>/<start time>/*.dat (a second start in one folder writes
    <file>_<time>.dat), each later file superseding what earlier ones hold after its start"""
    files = []
    for path in glob.glob(f"{case}/postProcessing/{name}/*/*.dat"):
        try:
            files.append((float(os.path.basename(os.path.dirname(path))), os.path.getmtime(path), path))
        except ValueError:
            continue
    out = {}
    for start, _, path in sorted(files):
        out = {t: v for t, v in out.items() if t <= start + 1e-12}
        out.update({round(r[0], 9): r[1] for r in read_table(path)})
    return out


# a fix print that continues its file when the run continues from a checkpoint
# (cfdDemRestart 1: append) and starts it afresh otherwise: fix print ... ${printTo} FILE
PRINT_TO = 'if "${cfdDemRestart} == 1" then "variable printTo string append" else "variable printTo string file"\n'


def work_dir(name):
    base = os.environ.get("CFDDEM_TEST_WORK", os.getcwd())
    d = os.path.join(base, name)
    subprocess.run(["rm", "-rf", d])
    os.makedirs(d)
    return d


class Checks:
    """Collects figure-vs-reference checks, prints each, exits non-zero on any failure."""

    def __init__(self):
        self.failed = 0

    def rel(self, what, value, ref, tol):
        err = abs(value - ref) / abs(ref)
        ok = err <= tol
        self.failed += not ok
        print(f"{'PASS' if ok else 'FAIL'}  {what}: {value:.10g}  reference {ref:.10g}"
              f"  rel. error {err:.3g} (tolerance {tol:g})")
        return ok

    def below(self, what, value, limit):
        ok = value <= limit
        self.failed += not ok
        print(f"{'PASS' if ok else 'FAIL'}  {what}: {value:.6g}  limit {limit:g}")
        return ok

    def true(self, what, cond, detail=""):
        self.failed += not cond
        print(f"{'PASS' if cond else 'FAIL'}  {what} {detail}")
        return cond

    def done(self):
        if self.failed:
            print(f"{self.failed} check(s) FAILED")
            sys.exit(1)
        print("all checks passed")


# --- independent reference formulas (the seed paper's eqs. 9-13, Ergun) -------------

def difelice_force(eps, ur, R, rho=RHO_F, mu=MU_F):
    """|f| of eqs. (9)-(13) for slip |u - v| = ur > 0 (model B: total fluid force)."""
    Re = 2 * rho * R * eps * ur / mu
    chi = 3.7 - 0.65 * math.exp(-(1.5 - math.log10(Re)) ** 2 / 2)
    cd0 = (0.63 + 4.8 / math.sqrt(Re)) ** 2
    f0 = 0.5 * cd0 * rho * math.pi * R ** 2 * eps ** 2 * ur * ur
    return f0 * eps ** (-(chi + 1))


def bisect(fun, a, b, tol=1e-13):
    fa = fun(a)
    for _ in range(200):
        m = 0.5 * (a + b)
        fm = fun(m)
        if (fm > 0) == (fa > 0):
            a, fa = m, fm
        else:
            b = m
        if b - a < tol * max(1.0, abs(m)):
            break
    return 0.5 * (a + b)


def ergun_dpdl(U, eps, d, rho=RHO_F, mu=MU_F):
    return 150 * mu * U * (1 - eps) ** 2 / (eps ** 3 * d ** 2) + 1.75 * rho * U ** 2 * (1 - eps) / (eps ** 3 * d)


def difelice_bed_dpdl(U, eps, d, rho=RHO_F, mu=MU_F):
    """Fixed bed, model B: dP/L = n f(eps, U/eps) with n = (1-eps)/V_p (superficial U)."""
    R = d / 2
    Vp = 4 / 3 * math.pi * R ** 3
    return (1 - eps) / Vp * difelice_force(eps, U / eps, R, rho, mu)


# --- a small bed of the paper's particles (packed-bed and fluidization-curve cases) ---

def insert_and_settle(N, Lx, Ly, seed, nsettle):
    """LIGGGHTS lines: N of the paper's spheres inserted at random in a loose box over the
    Lx x Ly base (solid fraction 0.15), falling at 0.3 m/s, then nsettle steps."""
    zfill = 0.0005 + N * 5.235988e-10 / 0.15 / (Lx * Ly)
    return f"""fix pts all particletemplate/sphere 49979687 atom_type 1 density constant {RHO_P} radius constant 0.0005
fix pdd all particledistribution/discrete 67867967 1 pts 1.0
region fill block 0.0005 {Lx - 0.0005} 0.0005 {Ly - 0.0005} 0.0005 {zfill} units box
fix ins all insert/pack seed {seed} distributiontemplate pdd vel constant 0. 0. -0.3 &
    insert_every once overlapcheck yes all_in yes particles_in_region {N} region fill
compute zp all property/atom z
compute zmean all reduce ave c_zp
compute zmax all reduce max c_zp
thermo_style custom step atoms ke c_zmean c_zmax
thermo 10000
thermo_modify lost ignore norm no
run 1
unfix ins
run {nsettle}
"""


def bed_case(case, N=2000, Lx=0.016, Ly=0.008, H=0.1, cell=0.004, dt=5e-6, interval=40,
             settle=0.25, frozen=False, levels=((0.3, 0.1),), modelType="B", nprocs=1,
             dem_split="2 1 1", cfd_split="(1 1 2)", seed=15485863, avg_from=0.5, lateral=None,
             restart=None, periodic=False, forces=False):
    """Insert N spheres (d 1 mm, 2500 kg/m3) in an Lx x Ly base, let them settle
    (DEM only, in the script), then couple; the inlet superficial velocity steps
    through levels = ((U [m/s], duration [s][, skip [s]]), ...) (skip: the start of
    the level left out of its average, default avg_from x duration).  frozen: the DEM stops
    integrating after settling (a fixed bed).  restart: instead of inserting and
    settling, start from this LIGGGHTS restart (path relative to the case, written
    by bed_settle with LIGGGHTS alone; its DEM/settled.dump must be in the case).
    periodic: the DEM is periodic across x and y (no side walls: no wall friction
    carrying part of the bed, no wall layering of eps); with lateral=(1, 1) the gas
    is 1-D, so slip side walls on the CFD side are the same flow.
    forces: the DEM also writes DEM/forces.dat, per coupling interval the averages over
    its DEM steps of the bottom wall's (distributor's) force on the particles and of the
    fluid force on them, z components [N] (bed_forces)."""
    n = (round(Lx / cell), round(Ly / cell), round(H / cell))
    if lateral:                         # cells across the base (1, 1: a 1-D bed)
        n = (lateral[0], lateral[1], n[2])
    T = sum(lv[1] for lv in levels)
    box_case(case, (0, 0, 0), (Lx, Ly, H), n, U_in=(0, 0, levels[0][0]), U0=(0, 0, 0),
             deltaT=dt * interval, endTime=T, writeInterval=T,
             coupling=dict(demScript="DEM/in.liggghts", couplingInterval=interval,
                           voidage="centre", modelType=modelType))
    # stepped inlet velocity
    table, t = [], 0.0
    for U, d, *_ in levels:
        table.append(f"({t + (1e-9 if t > 0 else 0)!r} (0 0 {U}))")
        t += d
        table.append(f"({t!r} (0 0 {U}))")
    txt = open(f"{case}/0/U").read().replace(
        f"inlet  {{ type fixedValue; value uniform (0 0 {levels[0][0]}); }}",
        "inlet  { type uniformFixedValue; uniformValue table (%s); value uniform (0 0 %s); }"
        % (" ".join(table), levels[0][0]))
    open(f"{case}/0/U", "w").write(txt)
    cd = open(f"{case}/system/controlDict").read()
    cd += """
functions
{
    pInlet  { type surfaceFieldValue; libs ("libfieldFunctionObjects.so"); regionType patch;
              name inlet; operation areaAverage; fields (p); writeFields false; log false; }
    pOutlet { type surfaceFieldValue; libs ("libfieldFunctionObjects.so"); regionType patch;
              name outlet; operation areaAverage; fields (p); writeFields false; log false; }
}
"""
    open(f"{case}/system/controlDict", "w").write(cd)
    foam(f"{case}/system/decomposeParDict", "dictionary",
         f"numberOfSubdomains {nprocs};\nmethod simple;\ncoeffs {{ n {cfd_split}; }}\n")
    pre = f"processors {dem_split}\n" if nprocs > 1 else ""
    walls = bed_walls(Lx, Ly, H, periodic, store_bottom=forces)
    if restart:
        write(f"{case}/DEM/in.liggghts", restart_header(restart, dt, interval, pre=pre, extra=walls,
                                                        boundary="p p f" if periodic else "f f f")
              + bed_monitor(interval, frozen) + (bed_force_monitor(interval, periodic) if forces else ""))
        write(f"{case}/reference.txt", f"N {N}\nLx {Lx}\nLy {Ly}\nH {H}\ncell {cell}\nn {n[0]} {n[1]} {n[2]}\n"
              f"dt {dt}\ninterval {interval}\nsettleSteps 0\n"
              f"levels {' '.join(':'.join(str(a) for a in lv) for lv in levels)}\navgFrom {avg_from}\nmodelType {modelType}\n"
              f"nprocs {nprocs}\n")
        return
    dem = dem_header((0, 0, 0), (Lx, Ly, H), dt, interval, pre=pre, extra=walls)
    nsettle = round(settle / dt)
    dem += insert_and_settle(N, Lx, Ly, seed, nsettle) + """velocity all set 0. 0. 0.
write_dump all custom DEM/settled.dump id x y z radius
""" + bed_monitor(interval, frozen, computes=False) + (bed_force_monitor(interval, periodic) if forces else "")
    write(f"{case}/DEM/in.liggghts", dem)
    write(f"{case}/reference.txt", f"N {N}\nLx {Lx}\nLy {Ly}\nH {H}\ncell {cell}\nn {n[0]} {n[1]} {n[2]}\ndt {dt}\n"
          f"interval {interval}\nsettleSteps {nsettle + 1}\nlevels {' '.join(':'.join(str(a) for a in lv) for lv in levels)}\n"
          f"avgFrom {avg_from}\nmodelType {modelType}\n")


def _bed_planes(Lx, Ly, H, periodic):
    planes = ("zplane 0.0", f"zplane {H}")
    if not periodic:
        planes = ("xplane 0.0", f"xplane {Lx}", "yplane 0.0", f"yplane {Ly}") + planes
    return planes


def bed_walls(Lx, Ly, H, periodic=False, store_bottom=False):
    """Primitive walls of the bed box; periodic: bottom and top only (x, y periodic).
    store_bottom: the bottom wall (the distributor) keeps its per-atom force (LIGGGHTS'
    store_force, fix property/atom force_<wall id>) for bed_force_monitor."""
    planes = _bed_planes(Lx, Ly, H, periodic)
    return "".join(
        f"fix w{i} all wall/gran model hooke/stiffness tangential history primitive type 1 {p}"
        + (" store_force yes" if store_bottom and p == "zplane 0.0" else "") + "\n"
        for i, p in enumerate(planes))


def bed_force_monitor(interval, periodic=False):
    """DEM/forces.dat: step, the bottom wall's force on the particles and the fluid force
    on them (z, summed over the particles) [N], each averaged over every DEM step of the
    coupling interval ending at step (fix ave/time 1 interval interval).  The fluid force
    is LIGGGHTS' per-atom dragforce, the total force the coupling hands over (model A: drag
    and pressure-gradient force).  Needs bed_walls(..., store_bottom=True)."""
    w = f"w{_bed_planes(0, 0, 0, periodic).index('zplane 0.0')}"
    return f"""compute wallz all reduce sum f_force_{w}[3]
compute fluidz all reduce sum f_dragforce[3]
fix frc all ave/time 1 {interval} {interval} c_wallz c_fluidz file DEM/forces.dat
"""


def bed_monitor(interval, frozen=False, computes=True):
    """DEM/bed.dat: step, mean particle height, kinetic energy every interval."""
    c = """compute zp all property/atom z
compute zmean all reduce ave c_zp
compute zmax all reduce max c_zp
thermo_style custom step atoms ke c_zmean c_zmax
thermo 10000
thermo_modify lost ignore norm no
""" if computes else ""
    return c + f"""{"unfix integr" if frozen else ""}
variable st equal step
variable zm equal c_zmean
variable ke equal ke
{PRINT_TO}fix pr all print {interval} "${{st}} ${{zm}} ${{ke}}" ${{printTo}} DEM/bed.dat screen no title "# step zmean ke"
"""


def restartable(script, create):
    """A dem_header script whose particles come from the LIGGGHTS lines `create` on a
    fresh start and from the checkpoint's restart when cfdDemFoam continues one
    (cfdDemRestart 1): the box and the particles are made only on a fresh start."""
    if "create_box 1 domain\n" not in script:
        raise ValueError("restartable: the script has no 'create_box 1 domain' line (not a dem_header script)")
    script = script.replace("create_box 1 domain\n",
                            'if "${cfdDemRestart} == 1" then "read_restart ${cfdDemRestartFile}" else "create_box 1 domain"\n')
    lines = [l for l in create.splitlines() if l.strip()]
    return script + 'if "${cfdDemRestart} == 0" then ' + " ".join('"%s"' % l for l in lines) + "\n"


def restart_header(restart, dt, N, force="couple/cfd/force", pre="", extra="", boundary="f f f"):
    """A coupled DEM script starting from a restart of a bed_settle run (same
    materials; the restart's step counter is 0 = CFD time 0).  A run continued from a
    checkpoint reads the checkpoint's restart instead (cfdDemRestart 1)."""
    return f"""units si
atom_style granular
atom_modify map array
boundary {boundary}
newton off
communicate single vel yes
{pre}if "${{cfdDemRestart}} == 1" then "read_restart ${{cfdDemRestartFile}}" else "read_restart {restart}"
neighbor 0.0002 bin
neigh_modify delay 0
fix m1 all property/global kn peratomtypepair 1 800
fix m2 all property/global kt peratomtypepair 1 228.6
fix m3 all property/global gamman peratomtypepair 1 2343.7
fix m4 all property/global gammat peratomtypepair 1 2343.7
fix m5 all property/global coefficientFriction peratomtypepair 1 0.3
pair_style gran model hooke/stiffness tangential history
pair_coeff * *
timestep {dt}
fix gravi all gravity 9.81 vector 0.0 0.0 -1.0
fix integr all nve/sphere
{extra}
fix cfd all couple/cfd couple_every {N} mpi
fix cfd2 all {force}
"""


def bed_settle(folder, N=3000, Lx=0.016, Ly=0.008, H=0.1, dt=5e-6, settle=0.25, seed=15485863,
               periodic=False):
    """LIGGGHTS alone: insert N of the paper's spheres in an Lx x Ly x H box (the
    materials of dem_header, the walls of bed_walls), let them settle under gravity
    for `settle` s, write folder/settled.restart and folder/settled.dump.
    Returns the script's path (run it in folder's parent: paths are DEM/...)."""
    name = os.path.basename(folder.rstrip("/"))
    dem = dem_header((0, 0, 0), (Lx, Ly, H), dt, 1, extra=bed_walls(Lx, Ly, H, periodic),
                     boundary="p p f" if periodic else "f f f").split("fix cfd all")[0]
    dem += insert_and_settle(N, Lx, Ly, seed, round(settle / dt)) + f"""velocity all set 0. 0. 0.
reset_timestep 0
write_restart {name}/settled.restart
write_dump all custom {name}/settled.dump id x y z radius
"""
    write(f"{folder}/in.settle", dem)
    return f"{folder}/in.settle"


def bed_reference(case):
    """A bed_case's reference.txt: {key: [words]}"""
    ref = {}
    for line in open(f"{case}/reference.txt"):
        k, *v = line.split()
        ref[k] = v
    return ref


def bed_step_time(ref):
    """The gas time [s] of a DEM step of a bed_case (its reference: dt, settleSteps)"""
    dt, s0 = float(ref["dt"][0]), int(ref["settleSteps"][0])
    return lambda step: round((step - s0) * dt, 9)


def bed_series(case):
    """Time series of the bed: t, dP of the bed (inlet - outlet - gas column) [Pa],
    mean particle height [m], per CFD step; and the levels ((U, duration, skip), ...)."""
    ref = bed_reference(case)
    levels = []
    for s in ref["levels"]:
        v = [float(a) for a in s.split(":")]
        levels.append((v[0], v[1], v[2] if len(v) > 2 else float(ref["avgFrom"][0]) * v[1]))
    H = float(ref["H"][0])
    pin = function_object_table(case, "pInlet")
    pout = function_object_table(case, "pOutlet")
    time = bed_step_time(ref)
    bed = {time(r[0]): r[1] for r in read_table(f"{case}/DEM/bed.dat")}
    ts = sorted(t for t in pin if t in pout)
    dp = [RHO_F * (pin[t] - pout[t]) - RHO_F * G * H for t in ts]
    z = [bed.get(t, float("nan")) for t in ts]
    return ts, dp, z, levels


def bed_forces(case):
    """{t: (F_wall, F_fluid)} from DEM/forces.dat (bed_force_monitor), t the CFD time at
    the end of the coupling interval the averages are over; None without the file."""
    path = f"{case}/DEM/forces.dat"
    if not os.path.exists(path):
        return None
    time = bed_step_time(bed_reference(case))
    return {time(r[0]): (r[1], r[2]) for r in read_table(path)}


def whole_cycles(t, z, a, b, halfwidth=0.04):
    """Sub-window [ta, tb] of [a, b] from the first to the last local minimum of the
    bed height z(t) (minimum within +-halfwidth s): an average over whole cycles of a
    slugging bed, where the bed's momentum is the same at both ends.  None when
    fewer than two minima (no cycle)."""
    idx = [i for i, ti in enumerate(t) if a < ti <= b + 1e-12]
    mins = []
    lo = hi = 0                        # the samples within +-halfwidth of t[idx[k]]: idx[lo:hi]
    for k, i in enumerate(idx):
        while t[idx[lo]] < t[i] - halfwidth:
            lo += 1
        while hi < len(idx) and t[idx[hi]] <= t[i] + halfwidth:
            hi += 1
        near = min(z[j] for j in idx[lo:hi])
        if z[i] == near and t[i] - a >= halfwidth and b - t[i] >= halfwidth:
            mins.append(t[i])
    return (mins[0], mins[-1], len(mins) - 1) if len(mins) >= 2 else None


def batches(t, x, a, b, nbatch=8):
    """The samples of x over a < t <= b in nbatch contiguous batches of equal sample
    count: [(first t, last t, batch mean), ...]."""
    sel = [(ti, xi) for ti, xi in zip(t, x) if a < ti <= b + 1e-12]
    if len(sel) < 2 * nbatch:
        raise SystemExit(f"batch_means: {len(sel)} samples in {a}-{b} s, fewer than 2 per batch ({nbatch})")
    edges = [round(k * len(sel) / nbatch) for k in range(nbatch + 1)]
    return [(sel[i][0], sel[j - 1][0], sum(xi for _, xi in sel[i:j]) / (j - i))
            for i, j in zip(edges[:-1], edges[1:])]


def batch_means(t, x, a, b, nbatch=8):
    """Mean of x over a < t <= b and its standard error from nbatch contiguous batches
    (batches: valid while a batch is long against the correlation time of x).
    Returns (mean, standard error, nbatch)."""
    v = [xi for ti, xi in zip(t, x) if a < ti <= b + 1e-12]
    means = [m for *_, m in batches(t, x, a, b, nbatch)]
    m = sum(v) / len(v)
    mb = sum(means) / nbatch
    var = sum((q - mb) ** 2 for q in means) / (nbatch - 1)
    return m, math.sqrt(var / nbatch), nbatch


def bed_levels(case, cycles=False, details=False, forces=False):
    """Time-averaged dP (bed only: inlet - outlet - gas column) and mean z per level.
    Each level (U, duration[, skip]) is averaged from skip (default avgFrom x
    duration) to its end; cycles: over whole cycles of the bed height within that
    window (whole_cycles) when it has some.  forces: each row also gets the averages of
    the bottom wall's and the fluid's force on the particles over the same window
    (F_wall, F_fluid) [N] (bed_forces; the case must have been written with forces=True)."""
    t, dp, z, levels = bed_series(case)
    F = bed_forces(case) if forces else None
    if forces and F is None:
        raise SystemExit(f"{case}/DEM/forces.dat missing: write the case with bed_case(..., forces=True)")
    out, t0 = [], 0.0
    for U, d, skip in levels:
        a, b, n = t0 + skip, t0 + d, 0
        if cycles:
            w = whole_cycles(t, z, a, b)
            if w:
                a, b, n = w
        sel = [i for i, ti in enumerate(t) if a < ti <= b + 1e-12]
        row = (U, sum(dp[i] for i in sel) / len(sel), sum(z[i] for i in sel) / len(sel))
        if details:
            row += ((a, b, n),)
        if forces:
            missing = [t[i] for i in sel if t[i] not in F]
            if missing:
                raise SystemExit(f"{case}/DEM/forces.dat: no entry for t = {missing[0]} s")
            row += (tuple(sum(F[t[i]][k] for i in sel) / len(sel) for k in (0, 1)),)
        out.append(row)
        t0 += d
    return out


def read_internal_field(path):
    """The cell values of an ASCII OpenFOAM volScalarField (nonuniform list or uniform:
    then None, the cell count being unknown here)."""
    txt = open(path).read()
    m = re.search(r"internalField\s+nonuniform\s+List<scalar>\s*(\d+)\s*\(([^)]*)\)", txt)
    if not m:
        return None
    v = [float(w) for w in m.group(2).split()]
    if len(v) != int(m.group(1)):
        raise SystemExit(f"{path}: internalField has {len(v)} values, header says {m.group(1)}")
    return v


def read_dump(path):
    """LIGGGHTS dump custom (id x y z radius) -> list of (x, y, z, r)."""
    lines = open(path).read().splitlines()
    i = next(k for k, l in enumerate(lines) if l.startswith("ITEM: ATOMS"))
    cols = lines[i].split()[2:]
    ix, iy, iz, ir = (cols.index(c) for c in ("x", "y", "z", "radius"))
    out = []
    for l in lines[i + 1:]:
        w = l.split()
        if len(w) == len(cols):
            out.append((float(w[ix]), float(w[iy]), float(w[iz]), float(w[ir])))
    return out


def bed_cells(case):
    """Per-cell eps from the settled particles (centre binning, done here
    independently of the coupling code) and the list of each particle's cell eps."""
    ref = bed_reference(case)
    Lx, Ly, H = (float(ref[k][0]) for k in ("Lx", "Ly", "H"))
    n = tuple(int(v) for v in ref["n"])
    hx, hy, h = Lx / n[0], Ly / n[1], H / n[2]
    P = read_dump(f"{case}/DEM/settled.dump")
    solid = {}
    cell_of = []
    for x, y, z, r in P:
        c = (min(int(x / hx), n[0] - 1), min(int(y / hy), n[1] - 1), min(int(z / h), n[2] - 1))
        solid[c] = solid.get(c, 0.0) + 4 / 3 * math.pi * r ** 3
        cell_of.append(c)
    eps = {c: 1 - v / (hx * hy * h) for c, v in solid.items()}
    return P, [eps[c] for c in cell_of], eps, n, h, Lx * Ly


def difelice_bed_dp(case, U):
    """Fixed bed: dP = sum_i f(eps_i, U/eps_i) / A with eps_i the eps of particle i's cell
    and U/eps_i its interstitial gas velocity (1-D flow)."""
    P, eps_i, _, _, _, A = bed_cells(case)
    return sum(difelice_force(e, U / e, r) for (_, _, _, r), e in zip(P, eps_i)) / A


def ergun_bed_dp(case, U, d=0.001):
    """Ergun summed over horizontal layers of cells at each layer's eps."""
    P, _, eps, n, h, A = bed_cells(case)
    dp = 0.0
    for k in range(n[2]):
        layer = [eps.get((i, j, k), 1.0) for i in range(n[0]) for j in range(n[1])]
        e = sum(layer) / len(layer)
        if e < 1:
            dp += ergun_dpdl(U, e, d) * h
    return dp


def bed_weight_per_area(case):
    P, _, _, _, _, A = bed_cells(case)
    return sum(4 / 3 * math.pi * r ** 3 * (RHO_P - RHO_F) * G for *_, r in P) / A
