#!/usr/bin/python3
"""Bad input, table-driven: every row mutates one entry of a tiny, well-formed coupled case
(8 spheres, 2 x 2 x 4 cells, 2 CFD steps) and asserts that cfdDemFoam exits non-zero
before its first step with a message that names the file and the entry.

The two base cases (dry and wet) must run first: a row can only fail for its own reason.

Usage: badinput.py [serial|np2]
  serial: the table (ctest reliability_bad_input)
  np2:    an error seen on one rank only (a particle of rank 1 has an invalid radius...)
          must end `mpirun -np 2` within seconds with that rank's message; a LIGGGHTS
          error->one (MPI_Abort) shows its message too.
"""
import os
import re
import shutil
import subprocess
import sys
import time

sys.path.insert(0, os.path.join(os.environ["CFDDEM_ROOT"], "tools"))
from cfddem.case import casekit as ck

LO, HI, NCELL = (0, 0, 0), (0.01, 0.01, 0.02), (2, 2, 4)
DT, N = 1e-5, 10
GOOD = dict(demScript="in.liggghts", couplingInterval=N, voidage="centre", modelType="B")
ATOMS = """lattice sc 0.004 origin 0.5 0.5 0.5
region pts block 0.001 0.009 0.001 0.009 0.001 0.009 units box
create_atoms 1 region pts units box
set group all diameter 0.001 density 2500
"""
WET = """fix st all property/global surfaceTension scalar 0.073
fix ca all property/global contactAngle peratomtype 0.0
fix lc all property/global liquidContent peratomtype 1e-3
pair_style gran model hooke/stiffness tangential history cohesion mikami
"""


def dem_script(wet=False):
    s = ck.dem_header(LO, HI, DT, N) + ATOMS
    if wet:
        s = s.replace("pair_style gran model hooke/stiffness tangential history\n", WET)
    return s


def base_case(path, wet=False):
    ck.box_case(path, LO, HI, NCELL, U_in=(0, 0, 0.2), deltaT=DT * N, endTime=2 * DT * N,
                coupling=dict(GOOD))
    ck.write(f"{path}/in.liggghts", dem_script(wet))
    ck.run(["blockMesh"], path, "log.blockMesh")


# --- mutations ------------------------------------------------------------------------
def props(**kv):
    """couplingProperties = GOOD with entries changed (None removes one)."""
    def f(case):
        d = {k: v for k, v in dict(GOOD, **kv).items() if v is not None}
        ck.coupling_properties(case, **d)
    return f


def raw_props(text):
    def f(case):
        ck.foam(f"{case}/constant/couplingProperties", "dictionary", text)
    return f


def sub(relpath, old, new, count=1):
    def f(case):
        p = os.path.join(case, relpath)
        s = open(p).read()
        if old not in s:
            raise SystemExit(f"test defect: '{old}' not in {relpath}")
        open(p, "w").write(s.replace(old, new, count))
    return f


def remove(relpath):
    def f(case):
        p = os.path.join(case, relpath)
        shutil.rmtree(p) if os.path.isdir(p) else os.remove(p)
    return f


def l_shaped_mesh(case):
    """the mesh without its corner x > 5 mm, z < 10 mm: the DEM box is still its bounding box,
    and the lattice's 4 particles in that corner are outside the mesh"""
    vs = " ".join(f"({x} {y} {z})" for z in (0, 0.01, 0.02) for y in (0, 0.01) for x in (0, 0.005, 0.01))
    ck.foam(f"{case}/system/blockMeshDict", "dictionary", f"""
scale 1;
vertices ( {vs} );
blocks ( hex (0 1 4 3 6 7 10 9) (1 2 2) simpleGrading (1 1 1)
         hex (6 7 10 9 12 13 16 15) (1 2 2) simpleGrading (1 1 1)
         hex (7 8 11 10 13 14 17 16) (1 2 2) simpleGrading (1 1 1) );
boundary ( inlet {{ type patch; faces ((0 3 4 1)); }}
           outlet {{ type patch; faces ((12 13 16 15) (13 14 17 16)); }} );
defaultPatch {{ name walls; type wall; }}
""")
    ck.run(["blockMesh"], case, "log.blockMesh")


def both(*fs):
    def f(case):
        for g in fs:
            g(case)
    return f


CP, TP, CD, DEM = "constant/couplingProperties", "constant/transportProperties", "system/controlDict", "in.liggghts"
MIKAMI = "cohesion mikami"
# name, wet base?, mutation, file the message must name, regex the message must match
TABLE = [
    # couplingProperties: keys
    ("unknown key (typo)", False, props(couplingIntervall=N), CP, r"Unknown entry 'couplingIntervall'"),
    ("required key missing: couplingInterval", False, props(couplingInterval=None), CP, r"couplingInterval.*not found"),
    ("required key missing: demScript", False, props(demScript=None), CP, r"demScript.*not found"),
    ("required key missing: couplingModel", False, raw_props(f"demScript in.liggghts;\ncouplingInterval {N};\n"), CP, r"couplingModel.*not found"),
    ("unknown couplingModel", False, raw_props(f"couplingModel cfdem;\ndemScript in.liggghts;\ncouplingInterval {N};\n"), CP, r"[Uu]nknown couplingModel.*cfdem"),
    ("couplingProperties missing", False, remove(CP), CP, r"cannot find file|[Cc]annot open"),
    # couplingProperties: values and types
    ("couplingInterval 0", False, props(couplingInterval=0), CP, r"'couplingInterval' is 0: it must be a whole number >= 1"),
    ("couplingInterval negative", False, props(couplingInterval=-5), CP, r"'couplingInterval' is -5: it must be a whole number >= 1"),
    ("couplingInterval not a number", False, props(couplingInterval="ten"), CP, r"expected label.*word 'ten'.*couplingProperties\.couplingInterval"),
    ("couplingInterval not an integer", False, props(couplingInterval=2.5), CP, r"expected label.*double 2\.5.*couplingProperties\.couplingInterval"),
    ("alphaMin 0", False, props(alphaMin=0), CP, r"'alphaMin' is 0: it must be in \(0, 1\)"),
    ("alphaMin above 1", False, props(alphaMin=1.2), CP, r"'alphaMin' is 1.2: it must be in \(0, 1\)"),
    ("smoothingLength negative", False, props(smoothingLength=-0.001), CP, r"'smoothingLength' is -0.001: it must be >= 0"),
    ("alphaMin not a number", False, props(alphaMin="low"), CP, r"expected scalar.*word 'low'.*couplingProperties\.alphaMin"),
    ("unknown modelType", False, props(modelType="C"), CP, r"modelType C unknown"),
    ("unknown voidage model", False, props(voidage="bogus"), CP, r"[Uu]nknown .*bogus"),
    ("unknown drag model", False, props(drag="Ergun"), CP, r"[Uu]nknown .*Ergun"),
    ("unknown interpolation", False, props(interpolation="linear"), CP, r"'interpolation' must be cell or cellPoint"),
    ("unknown gasVelocity", False, props(gasVelocity="W"), CP, r"'gasVelocity' must be phi"),
    ("gasFeedback not a switch", False, props(gasFeedback="maybe"), CP, r"Expected 'true/false'.*found maybe.*couplingProperties\.gasFeedback"),
    ("demScreen not a switch", False, props(demScreen="loud"), CP, r"Expected 'true/false'.*found loud.*couplingProperties\.demScreen"),
    ("guard: unknown key", False, sub(CP, "modelType B;", "modelType B;\nguard { maxOverlap 0.1; }"), CP, r"Unknown entry 'guard.maxOverlap'"),
    ("guard: maxCFL 0", False, sub(CP, "modelType B;", "modelType B;\nguard { maxCFL 0; }"), CP, r"'maxCFL' is 0: it must be > 0"),
    # the DEM script
    ("demScript does not exist", False, props(demScript="nowhere.liggghts"), CP, r"demScript.*cannot open DEM script .*nowhere.liggghts"),
    ("demScript is a directory (unreadable)", False, both(remove(DEM), lambda c: os.makedirs(f"{c}/{DEM}")), DEM, r"demScript.*cannot read DEM script .*in.liggghts \(a directory"),
    ("LIGGGHTS command error in the script", False, sub(DEM, "fix integr all nve/sphere", "fix integr all nve/sphre"), DEM,
     r"ERROR.*(nve/sphre|[Ii]nvalid fix style).*the command: \S*in\.liggghts:\d+: fix integr all nve/sphre"),
    # ... in a file the script includes: that file and its line are named
    ("LIGGGHTS command error in an included file", False,
     both(lambda c: ck.write(f"{c}/integration.liggghts", "# the integrator\nfix integr all nve/sphre\n"),
          sub(DEM, "fix integr all nve/sphere", "include integration.liggghts")),
     "integration.liggghts", r"ERROR.*[Ii]nvalid fix style.*the command: \S*integration\.liggghts:2: fix integr all nve/sphre"),
    # ... a line read twice (a region defined again): where it is read the second time,
    #     in a later included file, or later in the same file
    ("LIGGGHTS command error, the same line read before from another file", False,
     both(lambda c: ck.write(f"{c}/probe.liggghts", "region probe block 0 0.001 0 0.001 0 0.001 units box\n"),
          lambda c: ck.write(f"{c}/probe2.liggghts", "# again\n\nregion probe block 0 0.001 0 0.001 0 0.001 units box\n"),
          sub(DEM, "fix integr all nve/sphere", "include probe.liggghts\ninclude probe2.liggghts\nfix integr all nve/sphere")),
     "probe2.liggghts", r"[Rr]euse of region ID.*the command: \S*/probe2\.liggghts:3: region probe block"),
    ("LIGGGHTS command error, the same line read before in the same file", False,
     both(lambda c: ck.write(f"{c}/probe.liggghts", "region probe block 0 0.001 0 0.001 0 0.001 units box\n"
                                                    "# again\nregion probe block 0 0.001 0 0.001 0 0.001 units box\n"),
          sub(DEM, "fix integr all nve/sphere", "include probe.liggghts\nfix integr all nve/sphere")),
     "probe.liggghts", r"[Rr]euse of region ID.*the command: \S*/probe\.liggghts:3: region probe block"),
    # ... a misspelt variable: LIGGGHTS' error->one, which writes nothing to the log
    ("LIGGGHTS error->one in a command: an undefined variable", False,
     sub(DEM, "fix integr all nve/sphere", "fix integr all nve/sphere\nvariable wrong equal ${nosuchvariable}"),
     DEM, r"ERROR on proc 0: Substitution for illegal variable.*the command: \S*in\.liggghts:\d+: variable wrong equal \$\{nosuchvariable\}"),
    # error->one: LIGGGHTS writes it to that rank's screen only and calls MPI_Abort
    ("LIGGGHTS error on one rank (error->one: seed not a prime)", False,
     sub(DEM, "fix integr all nve/sphere", "displace_atoms all random 2e-5 2e-5 2e-5 1234 units box\nfix integr all nve/sphere"),
     DEM, r"ERROR on proc 0: Random number generation.*prime.*seed used was 1234"),
    ("restart file missing (error->one)", False,
     sub(DEM, "region domain block 0 0.01 0 0.01 0 0.02 units box", "read_restart nowhere/settled.restart"),
     DEM, r"ERROR on proc 0: Cannot open restart file nowhere/settled.restart"),
    ("script lacks atom_modify map array", False, sub(DEM, "atom_modify map array\n", ""), DEM, r"atom_modify map array"),
    ("script lacks the couple/cfd/force fix", False, sub(DEM, "fix cfd2 all couple/cfd/force\n", ""), DEM, r"couple/cfd/force"),
    ("couple_every differs from couplingInterval", False, sub(DEM, f"couple_every {N} mpi", "couple_every 5 mpi"), CP, r"'couplingInterval' 10 differs from couple_every 5"),
    # time steps
    ("DEM dt x couplingInterval != CFD deltaT (script)", False, sub(DEM, f"timestep {DT}", "timestep 2e-05"), CP, r"DEM time step 2e-05 s x 10 .* differs from the CFD deltaT"),
    ("CFD deltaT != DEM dt x couplingInterval (controlDict)", False, sub(CD, f"deltaT {DT * N};", "deltaT 0.0002;"), CP, r"differs from the CFD deltaT 0.0002 s \(system/controlDict\)"),
    ("adjustTimeStep on", False, sub(CD, "adjustTimeStep no;", "adjustTimeStep yes;"), CD, r"adjustTimeStep must be off"),
    ("explicit force, coupling time > particle relaxation time", False,
     # 0.5 mm spheres of 0.5 kg/m3: Stokes tau = rho d^2/(18 mu) = 3.9e-4 s < 100 x 1e-5 s
     both(props(couplingInterval=100), sub(DEM, f"couple_every {N} mpi", "couple_every 100 mpi"),
          sub(DEM, "diameter 0.001 density 2500", "diameter 0.0005 density 0.5"),
          sub(CD, f"deltaT {DT * N};", f"deltaT {DT * 100};"), sub(CD, f"endTime {2 * DT * N};", f"endTime {2 * DT * 100};")),
     CP, r"coupling time 0.001 s \(couplingInterval 100 of constant/couplingProperties x the DEM time step\) exceeds the particle"
         r" relaxation time 0.000385\d* s with the explicit couple/cfd/force of the DEM script \"in.liggghts\""),
    ("the same, particles inserted after the start", False,
     # no particle at the start: the checks run at the first coupling with particles
     both(props(couplingInterval=100), sub(DEM, f"couple_every {N} mpi", "couple_every 100 mpi"),
          sub(DEM, "create_atoms 1 region pts units box\nset group all diameter 0.001 density 2500\n",
              "fix pts all particletemplate/sphere 15485863 atom_type 1 density constant 0.5 radius constant 0.00025\n"
              "fix pdd all particledistribution/discrete 32452843 1 pts 1.0\n"
              "fix ins all insert/pack seed 49979687 distributiontemplate pdd start 50 insert_every 1000 overlapcheck yes "
              "all_in yes particles_in_region 8 region pts\n"),
          sub(CD, f"deltaT {DT * N};", f"deltaT {DT * 100};"), sub(CD, f"endTime {2 * DT * N};", f"endTime {2 * DT * 100};")),
     CP, r"no particles yet: the particle checks run at the first coupling with particles.*"
         r"coupling time 0.001 s \(couplingInterval 100 of constant/couplingProperties.*the DEM script \"in.liggghts\""),
    # gas properties
    ("rho negative", False, sub(TP, f"rho {ck.RHO_F};", "rho -1.2;"), TP, r"rho.*must .*positive"),
    ("nu zero", False, sub(TP, "nu ", "nu 0; //"), TP, r"nu.*must .*positive|positive.*nu"),
    ("rho missing", False, sub(TP, f"rho {ck.RHO_F};", ""), TP, r"rho.*not found"),
    ("nu in other units", False, sub(TP, "nu ", "nu [m^2 s^-2] "), TP, r"Entry 'nu' has the dimensions \[0 2 -2 0 0 0 0\]: it must be \[0 2 -1 0 0 0 0\]"),
    ("rho with wrong dimensions", False, sub(TP, f"rho {ck.RHO_F};", f"rho [0 2 -1 0 0 0 0] {ck.RHO_F};"), TP, r"Entry 'rho' has the dimensions \[0 2 -1 0 0 0 0\]: it must be \[1 -3 0 0 0 0 0\]"),
    # fields the solver relies on
    ("0/U missing", False, remove("0/U"), "0/U", r"cannot find file|[Cc]annot open"),
    ("0/p missing", False, remove("0/p"), "0/p", r"cannot find file|[Cc]annot open"),
    ("Ksl with wrong dimensions", False, sub("0/Ksl", "[1 -3 -1 0 0 0 0]", "[1 -3 0 0 0 0 0]"), "0/Ksl",
     r"0/Ksl has dimensions \[1 -3 0 0 0 0 0\]; expected \[1 -3 -1 0 0 0 0\]"),
    ("p in Pa (not kinematic)", False, sub("0/p", "[0 2 -2 0 0 0 0]", "[1 -1 -2 0 0 0 0]"), "0/p",
     r"0/p has dimensions \[1 -1 -2 0 0 0 0\]; expected \[0 2 -2 0 0 0 0\] \(kinematic pressure"),
    ("p zeroGradient at the inlet and walls (CFDEMcoupling's usual)", False,
     both(sub("0/p", "walls  { type fixedFluxPressure; value uniform 0; }", "walls  { type zeroGradient; }"),
          sub("0/p", "inlet  { type fixedFluxPressure; value uniform 0; }", "inlet  { type zeroGradient; }")), "0/p",
     r"0/p: patch 'inlet' has type zeroGradient \(U there: fixedValue\); this solver needs fixedFluxPressure"),
    ("U with wrong dimensions", False, sub("0/U", "[0 1 -1 0 0 0 0]", "[0 1 -2 0 0 0 0]"), "0/U", r"0/U has dimensions \[0 1 -2 0 0 0 0\]; expected \[0 1 -1 0 0 0 0\]"),
    ("g with wrong dimensions", False, sub("constant/g", "[0 1 -2 0 0 0 0]", "[0 1 -1 0 0 0 0]"), "constant/g", r"constant/g has dimensions \[0 1 -1 0 0 0 0\]; expected \[0 1 -2 0 0 0 0\]"),
    ("U 1e300 in the cells", False, sub("0/U", "internalField uniform (0 0 0.2);", "internalField uniform (0 0 1e300);"), "0/U",
     r"0/U: cell 0 has \(0 0 1e\+300\): a gas velocity above the speed of sound"),
    ("voidfraction 0 in the cells", False, sub("0/voidfraction", "internalField uniform 1;", "internalField uniform 0;"), "0/voidfraction",
     r"cell 0 has 0 .*values outside \(0, 1\]"),
    ("voidfraction 0 at the inlet", False, sub("0/voidfraction", "inlet  { type fixedValue; value uniform 1; }", "inlet  { type fixedValue; value uniform 0; }"),
     "0/voidfraction", r"patch inlet, face 0 has 0 .*values outside \(0, 1\]"),
    ("PIMPLE nOuterCorrectors 0", False, sub("system/fvSolution", "nOuterCorrectors 1;", "nOuterCorrectors 0;"), "fvSolution",
     r"'nOuterCorrectors' is 0: it must be >= 1"),
    ("PIMPLE nCorrectors 0", False, sub("system/fvSolution", "nCorrectors 2;", "nCorrectors 0;"), "fvSolution", r"'nCorrectors' is 0: it must be >= 1"),
    ("purgeWrite 1", False, sub(CD, "adjustTimeStep no;", "adjustTimeStep no; purgeWrite 1;"), CD, r"'purgeWrite' is 1: .*must be 0 \(keep all\) or >= 2"),
    ("writeInterval 0", False, sub(CD, "writeInterval 0.0002;", "writeInterval 0;"), CD, r"'writeInterval' is 0: it must be > 0"),
    ("writeInterval negative", False, sub(CD, "writeInterval 0.0002;", "writeInterval -1;"), CD, r"'writeInterval' is -1: it must be > 0"),
    ("guard given a value, not a dictionary", False, sub(CP, "modelType B;", "modelType B;\nguard off;"), CP, r"Entry 'guard' must be a dictionary"),
    ("smoothingLength in mm (2 for 2 mm)", False, props(smoothingLength=2), CP, r"smoothingLength 2 m needs .* diffusion sweeps per coupling"),
    # the CFD mesh must contain the DEM domain
    ("DEM domain larger than the CFD mesh", False,
     sub(DEM, "region domain block 0 0.01 0 0.01 0 0.02", "region domain block 0 0.01 0 0.01 0 0.04"), DEM, r"DEM domain .* not inside the CFD mesh"),
    ("particles outside the CFD mesh at start", False,
     both(sub(DEM, "region domain block 0 0.01 0 0.01 0 0.02", "region domain block 0 0.01 0 0.01 -0.01 0.02"),
          sub(DEM, "region pts block 0.001 0.009 0.001 0.009 0.001 0.009", "region pts block 0.001 0.009 0.001 0.009 -0.009 0.009")),
     DEM, r"DEM domain .* not inside the CFD mesh|outside the CFD mesh at start"),
    ("particles outside a mesh that is not a box", False, l_shaped_mesh, CP,
     r"4 particle\(s\) are outside the CFD mesh at their first coupling.*allowDemOutsideMesh true"),
    ("particles inserted later outside a mesh that is not a box", False,
     both(l_shaped_mesh,
          sub(DEM, "create_atoms 1 region pts units box\nset group all diameter 0.001 density 2500\n",
              "fix pts all particletemplate/sphere 15485863 atom_type 1 density constant 2500 radius constant 0.0005\n"
              "fix pdd all particledistribution/discrete 32452843 1 pts 1.0\n"
              "region corner block 0.0055 0.0095 0.0005 0.0095 0.0005 0.0095 units box\n"
              "fix ins all insert/pack seed 49979687 distributiontemplate pdd start 5 insert_every 1000 overlapcheck yes "
              "all_in yes particles_in_region 4 region corner\n")), CP,
     r"no particles yet: the particle checks run at the first coupling with particles.*"
     r"4 particle\(s\) are outside the CFD mesh at their first coupling"),
    # Mikami liquid-bridge properties
    ("surfaceTension negative", True, sub(DEM, "surfaceTension scalar 0.073", "surfaceTension scalar -0.073"), DEM, r"surfaceTension is -0.073, need >= 0"),
    ("liquidContent negative", True, sub(DEM, "liquidContent peratomtype 1e-3", "liquidContent peratomtype -1e-3"), DEM, r"liquidContent, atom type 1: value -0.001"),
    ("liquidContent >= 1", True, sub(DEM, "liquidContent peratomtype 1e-3", "liquidContent peratomtype 1.5"), DEM, r"liquidContent, atom type 1: value 1.5"),
    ("liquidContent missing", True, sub(DEM, "fix lc all property/global liquidContent peratomtype 1e-3\n", ""), DEM, r"liquidContent"),
    ("contactAngle above 90 degrees", True, sub(DEM, "contactAngle peratomtype 0.0", "contactAngle peratomtype 120"), DEM, r"contactAngle.*120.*0 .*90"),
    ("contactAngle negative", True, sub(DEM, "contactAngle peratomtype 0.0", "contactAngle peratomtype -10"), DEM, r"0 <= contactAngle <= 180. required"),
]
# entries that are accepted with a warning (exit 0): the regression outside its range
WARN = [
    ("V^ above the regression's range (0.05)", True, sub(DEM, "liquidContent peratomtype 1e-3", "liquidContent peratomtype 0.2"), r"cfdDem: LIGGGHTS \(DEM script \S*in.liggghts\): WARNING.*V\^ .*outside"),
    ("V^ below the regression's range (1e-5)", True, sub(DEM, "liquidContent peratomtype 1e-3", "liquidContent peratomtype 1e-7"), r"cfdDem: LIGGGHTS \(DEM script \S*in.liggghts\): WARNING.*V\^ .*outside 1e-5"),
    ("a `log` command in the DEM script (CFDEMcoupling's tutorials have one)", False,
     sub(DEM, "atom_modify map array", "log log.dem\natom_modify map array"),
     r"in\.liggghts:\d+: log log\.dem: this `log` command sends LIGGGHTS' output to another file than demLog"),
    ("surface tension in mN/m (73)", True, sub(DEM, "surfaceTension scalar 0.073", "surfaceTension scalar 73"), r"cfdDem: LIGGGHTS \(DEM script \S*in.liggghts\): WARNING.*a value in mN/m\?"),
]


def run_solver(case, np=1, timeout=60):
    cmd = [ck.build_bin("cfdDemFoam")]
    if np > 1:
        cmd = ["mpirun", "-np", str(np), "--oversubscribe"] + cmd + ["-parallel"]
    t0 = time.time()
    try:
        p = subprocess.run(cmd, cwd=case, stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                           universal_newlines=True, env=dict(os.environ, PWD=case), timeout=timeout)
        rc, out = p.returncode, p.stdout
    except subprocess.TimeoutExpired as e:
        rc, out = "timeout", (e.stdout or b"").decode(errors="replace") if isinstance(e.stdout, bytes) else (e.stdout or "")
    return rc, out, time.time() - t0


def one_line(out):
    return re.sub(r"\s+", " ", out)


def serial():
    chk = ck.Checks()
    work = ck.work_dir("badinput")
    bases = {}
    for wet in (False, True):
        b = os.path.join(work, "base-wet" if wet else "base-dry")
        base_case(b, wet)
        rc, out, _ = run_solver(b)
        chk.true(f"base case ({'wet' if wet else 'dry'}) runs: exit 0, 2 couplings", rc == 0 and "couplings 2" in out, f"(exit {rc})")
        if rc != 0:
            print(out[-3000:])
        bases[wet] = b
    names = set()
    for i, (name, wet, mutate, fname, rx) in enumerate(TABLE):
        assert name not in names, name
        names.add(name)
        case = os.path.join(work, f"{i:02d}")
        shutil.copytree(bases[wet], case, ignore=shutil.ignore_patterns("log.*", "0.0*", "1e-*", "2e-*"))
        mutate(case)
        rc, out, sec = run_solver(case)
        flat = one_line(out)
        m = re.search(rx, flat)
        named = fname is None or fname in flat
        stepped = "cfdDem timing" in out
        # one message: in a serial run no MPI_ABORT banner buries it (error->one)
        banner = "MPI_ABORT" in out or "ORTE_ERROR_LOG" in out
        # exit 1: the solver's own stop (FatalError exit); a signal (an abort, a crash) is no message
        ok = rc == 1 and m is not None and named and not stepped and not banner
        msg = m.group(0) if m else "(no match)"
        print(f"{'ok  ' if ok else 'FAIL'} {i:2d} {name}: exit {rc}, {sec:.1f} s, message /{rx}/ -> '{msg[:110]}'"
              + ("" if named else f"; file '{fname}' not named") + ("; MPI_ABORT banner" if banner else ""))
        if not ok:
            print("     output tail: " + flat[-1500:])
        chk.failed += not ok
    for name, wet, mutate, rx in WARN:
        case = os.path.join(work, "warn-" + re.sub(r"\W+", "-", name))
        shutil.copytree(bases[wet], case, ignore=shutil.ignore_patterns("log.*"))
        mutate(case)
        rc, out, sec = run_solver(case)
        # on the terminal (the solver's output), not only in log.liggghts
        m = re.search(rx, one_line(out))
        ok = rc == 0 and m is not None
        print(f"{'ok  ' if ok else 'FAIL'} warn {name}: exit {rc}, message /{rx}/ -> '{m.group(0)[:110] if m else '(none)'}'")
        chk.failed += not ok
    # the units written out, as OpenFOAM's tutorials do, are the expected ones: the run goes on
    case = os.path.join(work, "units-given")
    shutil.copytree(bases[False], case, ignore=shutil.ignore_patterns("log.*", "0.0*", "1e-*", "2e-*"))
    both(sub(TP, f"rho {ck.RHO_F};", f"rho [1 -3 0 0 0 0 0] {ck.RHO_F};"), sub(TP, "nu ", "nu [m^2 s^-1] "))(case)
    rc, out, _ = run_solver(case)
    chk.true("rho [1 -3 0 0 0 0 0] and nu [m^2 s^-1] given with their units: runs, 2 couplings",
             rc == 0 and "couplings 2" in out, f"(exit {rc})")
    # run again in the same folder (by hand, no Allrun): the first run's LIGGGHTS log is kept
    first = open(f"{case}/log.liggghts").read()
    rc, out, _ = run_solver(case)
    kept = os.path.exists(f"{case}/log.liggghts.1") and open(f"{case}/log.liggghts.1").read() == first
    chk.true("a second run in the same folder keeps the first run's log.liggghts as log.liggghts.1",
             rc == 0 and kept and os.path.getsize(f"{case}/log.liggghts") > 0)
    print(f"{len(TABLE)} distinct bad inputs (+{len(WARN)} warnings)")
    chk.done()


def np2():
    """mpirun -np 2: an error only one rank sees must end the whole job within seconds
    (MPI_Abort, not a hang in the next collective) with that rank's message."""
    chk = ck.Checks()
    work = ck.work_dir("badinput-np2")
    limit = 30.0     # s; a clean start-up and stop takes about 3 s here
    base = os.path.join(work, "base")
    base_case(base)
    ck.foam(f"{base}/system/decomposeParDict", "dictionary",
            "numberOfSubdomains 2;\nmethod simple;\ncoeffs { n (1 1 2); }\n")
    ck.run(["decomposePar", "-force"], base, "log.decomposePar")
    rc, out, sec = run_solver(base, np=2)
    chk.true("base case np 2 runs: exit 0, 2 couplings", rc == 0 and "couplings 2" in out, f"(exit {rc}, {sec:.1f} s)")
    rows = [
        # processor1's copy of a field is broken: only rank 1 reads it
        ("processor1/0/U unreadable (rank 1 only)", sub("processor1/0/U", "internalField", "internalField nonuniform List<vector> 3(", 1),
         r"\[1\].*(FATAL|ERROR).*processor1/0/U|processor1/0/U.*FATAL"),
        # ... and out of range: the message names the rank's own file, not processor0's
        ("processor1/0/voidfraction above 1 (rank 1 only)", sub("processor1/0/voidfraction", "internalField   uniform 1;", "internalField   uniform 1.5;"),
         r"FATAL ERROR.*processor1/0/voidfraction: cell 0 has 1.5 \(values outside \(0, 1\]\)"),
        ("processor1/0/Ksl with wrong dimensions (rank 1 only)", sub("processor1/0/Ksl", "[1 -3 -1 0 0 0 0]", "[1 -3 0 0 0 0 0]"),
         r"processor1/0/Ksl has dimensions \[1 -3 0 0 0 0 0\]; expected \[1 -3 -1 0 0 0 0\]"),
        # one particle (on rank 1: z > 10 mm) at 500 m/s: particle CFL 10, the guard stops all ranks
        ("one particle at 500 m/s (guard)", sub(DEM, "set group all diameter 0.001 density 2500\n",
                                                 "set group all diameter 0.001 density 2500\nset atom 8 vz 500.0\n"),
         r"cfdDem guard: particle CFL = 10 above the limit 1 at DEM step 0 .*particle 8"),
        # a LIGGGHTS error->one (each rank checks the seed): the message of the rank that
        # aborts first reaches the terminal (it went to a screen of /dev/null or none before)
        ("LIGGGHTS error->one under MPI (seed not a prime)",
         sub(DEM, "fix integr all nve/sphere", "displace_atoms all random 2e-5 2e-5 2e-5 1234 units box\nfix integr all nve/sphere"),
         r"LIGGGHTS stopped in DEM script .*in.liggghts.*ERROR on proc [01]: Random number generation.*prime"),
        # the same with the guard off: the particle leaves the DEM box in the first interval
        ("particle leaves the DEM domain (guard off): counted, run goes on",
         both(sub(DEM, "set group all diameter 0.001 density 2500\n", "set group all diameter 0.001 density 2500\nset atom 8 vz 500.0\n"),
              sub(CP, "modelType B;", "modelType B;\nguard { active false; }")),
         r"cfdDem: 1 particle\(s\) left the DEM domain by t = 0.0001 s \(removed by LIGGGHTS\), ids 1\(8\); 1 left in total"),
    ]
    for name, mutate, rx in rows:
        case = os.path.join(work, re.sub(r"\W+", "-", name))
        shutil.copytree(base, case, ignore=shutil.ignore_patterns("log.*"))
        # a fresh start: the base run's time folders go (the gas ones in processor*/, the
        # particles' checkpoint in the case's own)
        for d in ("processor0", "processor1", ""):
            for t in os.listdir(f"{case}/{d}"):
                if re.fullmatch(r"[0-9.e+-]+", t) and t != "0":
                    shutil.rmtree(f"{case}/{d}/{t}")
        mutate(case)
        rc, out, sec = run_solver(case, np=2, timeout=limit + 30)
        m = re.search(rx, one_line(out))
        expect_rc0 = "run goes on" in name
        ok = (rc == 0 if expect_rc0 else rc == 1) and sec < limit and m is not None    # 1: a stop, not a signal
        print(f"{'ok  ' if ok else 'FAIL'} np2 {name}: exit {rc} after {sec:.1f} s (limit {limit:.0f} s), "
              f"message /{rx}/ -> '{m.group(0)[:120] if m else '(none)'}'")
        if not ok:
            print("     output tail: " + one_line(out)[-1500:])
        chk.failed += not ok
    chk.done()


if __name__ == "__main__":
    np2() if sys.argv[1:] == ["np2"] else serial()
