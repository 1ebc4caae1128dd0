"""Small OpenFOAM + LIGGGHTS cases for the coupling tests (written, never copied)."""
import math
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

# the paper's gas and particles (physics.md)
RHO_F = 1.205
MU_F = 1.8e-5
RHO_P = 2500.0
G = 9.81


def write(path, text):
    os.makedirs(os.path.dirname(path) or ".", exist_ok=True)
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
writeFormat ascii; writePrecision 12; timeFormat general; timePrecision 10;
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


def dem_header(lo, hi, dt, N, force="couple/cfd/force", gravity=True, extra="", pre=""):
    (x0, y0, z0), (x1, y1, z1) = lo, hi
    g = "fix gravi all gravity 9.81 vector 0.0 0.0 -1.0\n" if gravity else ""
    return f"""units si
atom_style granular
atom_modify map array
boundary f f f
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


def build_bin(name):
    return os.path.join(os.environ["CFDDEM_BUILD"], "bin", name)


def read_table(path):
    rows = []
    for line in open(path):
        if line.startswith("#") or not line.strip():
            continue
        rows.append([float(w) for w in line.split()])
    return rows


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
