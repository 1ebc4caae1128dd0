"""CFDEMcoupling migration (tests/cases/cfdem-settling): the un-imported CFDEM case is
refused by cfdDemFoam with a pointer to `cfddem import-cfdem`; the import writes our
couplingProperties (original kept as .cfdem); the imported case runs and the sphere
settles at the terminal velocity of the Di Felice drag, solved here by bisection.
Import variants a CFDEM user meets (bigParticle, couple_every != couplingInterval, a
smoothing model, Archimedes with model B) fail naming the file and the entry and write
nothing; Archimedes/gradPForce with model A are accepted with a note."""
import math
import os
import re
import shutil
import subprocess
import sys

root = os.environ.get("CFDDEM_ROOT", os.path.join(os.path.dirname(os.path.abspath(__file__)), "../.."))
sys.path.insert(0, os.path.join(root, "tools"))
from cfddem.case import casekit as ck  # noqa: E402

chk = ck.Checks()
src = os.path.join(root, "tests", "cases", "cfdem-settling")
cfddem = os.path.join(root, "cfddem")


def fresh(name):
    d = os.path.join(ck.work_dir(name), "cfdem-settling")
    shutil.copytree(src, d)
    return d


def edit(path, old, new):
    s = open(path).read()
    assert old in s, (path, old)
    open(path, "w").write(s.replace(old, new))


def import_case(case):
    p = subprocess.run([cfddem, "import-cfdem", case], capture_output=True, text=True)
    return p.returncode, p.stdout + p.stderr


def foam_entries(path):
    """top-level 'key value;' lines of a flat dictionary"""
    out = {}
    for line in open(path):
        m = re.match(r'^(\w+)\s+("?[^";]*"?)\s*;', line)
        if m:
            out[m.group(1)] = m.group(2).strip('"')
    return out


# 1. cfdDemFoam on the CFDEM file as it is: stopped before the first step, hint to import
case = fresh("raw")
cfd = os.path.join(case, "CFD")
ck.run(["blockMesh"], cfd, "log.blockMesh")
rc, out = ck.run([ck.build_bin("cfdDemFoam")], cfd, "log.cfdDemFoam", check=False)
print("[raw CFDEM file] exit", rc, [l.strip() for l in out.splitlines() if "import-cfdem" in l][:1])
chk.true("un-imported CFDEM case: cfdDemFoam exits non-zero", rc != 0, f"(exit {rc})")
chk.true("un-imported CFDEM case: the message says to run cfddem import-cfdem",
         "cfddem import-cfdem" in out and "CFDEMcoupling" in out)
chk.true("un-imported CFDEM case: stopped before LIGGGHTS started",
         not os.path.exists(os.path.join(cfd, "log.liggghts")))
# ... and with couplingModel liggghts added by hand: the unknown-entry check gives the hint
cp = os.path.join(cfd, "constant", "couplingProperties")
edit(cp, "modelType B;", "couplingModel liggghts;\nmodelType B;")
rc, out = ck.run([ck.build_bin("cfdDemFoam")], cfd, "log.cfdDemFoam2", check=False)
chk.true("CFDEM file + couplingModel liggghts: refused, unknown entry named, hint to import",
         rc != 0 and "Unknown entry 'voidFractionModel'" in out and "cfddem import-cfdem" in out,
         f"(exit {rc})")

# 2. the import
case = fresh("run")
cfd = os.path.join(case, "CFD")
cp = os.path.join(cfd, "constant", "couplingProperties")
original = open(cp).read()
rc, out = import_case(cfd)
print(out)
chk.true("import: exit 0", rc == 0, f"(exit {rc})")
chk.true("import: the original kept as couplingProperties.cfdem",
         os.path.isfile(cp + ".cfdem") and open(cp + ".cfdem").read() == original)
got = foam_entries(cp)
want = {"couplingModel": "liggghts", "demScript": "../DEM/in.liggghts_run", "couplingInterval": "50",
        "modelType": "B", "voidage": "divided", "drag": "DiFelice", "alphaMin": "0.3"}
chk.true("import: the new couplingProperties holds exactly the mapped entries", got == want,
         f"({got})")
chk.true("import: a note for each dropped CFDEM selector (locate, IO, averaging, clock, turbulence)",
         all(f"entry '{k}'" in out for k in ("locateModel", "IOModel", "averagingModel", "clockModel",
                                             "turbulenceModelType")))
rc2, out2 = import_case(cfd)
chk.true("import again: refused (couplingProperties.cfdem exists)", rc2 != 0 and ".cfdem exists" in out2)

# 3. the imported case runs; the sphere reaches the Di Felice terminal velocity
ck.run(["blockMesh"], cfd, "log.blockMesh")
rc, out = ck.run([ck.build_bin("cfdDemFoam")], cfd, "log.cfdDemFoam")
print([l for l in out.splitlines() if "cfdDem timing" in l][0])
rows = ck.read_table(os.path.join(case, "DEM", "velocity.txt"), by_step=True)
dt = 5e-6                                            # timestep of DEM/in.liggghts_run
R, rho_p = 5e-5, 2500.0                              # set group all diameter 0.0001 density 2500
rho_f, nu = 1.205, 1.49377593360996e-05              # CFD/constant/transportProperties
mu = rho_f * nu
Vp = 4 / 3 * math.pi * R ** 3
eps = 1 - Vp / 0.01 ** 3                             # the sphere's cell (1 cm cubes)


def difelice(ur, R, rho_f, mu, eps):
    """Di Felice (1994): total fluid force on a sphere of radius R at slip ur and voidage eps"""
    Re = 2 * R * rho_f * eps * ur / mu
    cd = (0.63 + 4.8 / math.sqrt(Re)) ** 2
    chi = 3.7 - 0.65 * math.exp(-(1.5 - math.log10(Re)) ** 2 / 2)
    return 0.5 * cd * rho_f * math.pi * R ** 2 * (eps * ur) ** 2 * eps ** (-chi - 1)


def terminal_velocity(R, rho_p, rho_f, mu, eps):
    """the slip at which the Di Felice force carries the weight less the buoyancy (bisection)"""
    Vp = 4 / 3 * math.pi * R ** 3
    lo, hi = 1e-6, 10.0
    for _ in range(200):
        mid = 0.5 * (lo + hi)
        lo, hi = (lo, mid) if difelice(mid, R, rho_f, mu, eps) > (rho_p - rho_f) * Vp * ck.G else (mid, hi)
    return 0.5 * (lo + hi)


# terminal velocity: drag = weight - buoyancy (model B gives no buoyancy: +0.03 % in air)
u_t = terminal_velocity(R, rho_p, rho_f, mu, eps)
t_end = rows[-1][0] * dt
late = [r for r in rows if r[0] * dt >= t_end - 0.05 - 1e-12]
v_late = sum(-r[2] for r in late) / len(late)
v_prev = [-r[2] for r in rows if abs(r[0] * dt - (t_end - 0.1)) < 1e-9][0]
z0, z1 = rows[0][1], rows[-1][1]
print(f"settling: v over the last 0.05 s {v_late:.6f} m/s, Di Felice terminal velocity {u_t:.6f} m/s "
      f"(Re {2 * R * rho_f * eps * u_t / mu:.2f}, Stokes {rho_p * 4 * R * R * ck.G / (18 * mu):.4f} m/s), "
      f"fell {z0 - z1:.4f} m in {t_end:.2f} s")
chk.rel("settling velocity over the last 0.05 s vs the Di Felice terminal velocity", v_late, u_t, 0.01)
chk.below("|v(end) - v(end - 0.1 s)| / v(end): terminal reached", abs(-rows[-1][2] - v_prev) / v_late, 0.002)
chk.true("the drag matters (terminal velocity < 20 % of free fall g t)", u_t < 0.2 * ck.G * t_end)

# 3b. model A in water (buoyancy 40 % of the weight): the particles' pressure-gradient force
# must be the buoyancy once, with the solver's g (a g of zero in the face pressures would
# double it: the sphere would settle at 0.066 instead of 0.134 m/s)
case = fresh("water-A")
cfd = os.path.join(case, "CFD")
cp = os.path.join(cfd, "constant", "couplingProperties")
edit(cp, "//Archimedes", "Archimedes")
edit(cp, "/* gradPForce", "gradPForce /*")
edit(cp, "modelType B;", 'modelType "A";')
tp = os.path.join(cfd, "constant", "transportProperties")
edit(tp, "1.49377593360996e-05;", "1e-06;")
edit(tp, "1.205;", "1000;")
edit(os.path.join(case, "DEM", "in.liggghts_run"), "diameter 0.0001 density 2500", "diameter 0.001 density 2500")
rc, out = import_case(cfd)
chk.true("water, model A: imported", rc == 0, out[-300:])
ck.run(["blockMesh"], cfd, "log.blockMesh")
ck.run([ck.build_bin("cfdDemFoam")], cfd, "log.cfdDemFoam")
rows_w = ck.read_table(os.path.join(case, "DEM", "velocity.txt"), by_step=True)
R_w, rho_w, mu_w = 5e-4, 1000.0, 1e-3
eps_w = 1 - 4 / 3 * math.pi * R_w ** 3 / 0.01 ** 3
u_w = terminal_velocity(R_w, 2500.0, rho_w, mu_w, eps_w)
t_w = rows_w[-1][0] * dt
late_w = [-r[2] for r in rows_w if r[0] * dt >= t_w - 0.05 - 1e-12]
v_w = sum(late_w) / len(late_w)
print(f"water, model A: v over the last 0.05 s {v_w:.5f} m/s, Di Felice with buoyancy {u_w:.5f} m/s")
chk.rel("water, model A: settling velocity vs the Di Felice balance with buoyancy once", v_w, u_w, 0.01)

# 4. import variants: refused, naming file and entry, nothing written; or accepted with a note
variants = [
    ("bigParticle", [("CFD/constant/couplingProperties", "voidFractionModel divided;",
                      "voidFractionModel bigParticle;")],
     "couplingProperties: entry 'voidFractionModel'", "bigParticle"),
    ("couple_every mismatch", [("DEM/in.liggghts_run", "couple_every 50 mpi", "couple_every 40 mpi")],
     "in.liggghts_run: entry 'fix cfd all couple/cfd couple_every 40 mpi'", "couplingInterval 50"),
    ("smoothing", [("CFD/constant/couplingProperties", "smoothingModel off;",
                    "smoothingModel constDiffSmoothing;")],
     "couplingProperties: entry 'smoothingModel'", "constDiffSmoothing not supported"),
    ("Archimedes with B", [("CFD/constant/couplingProperties", "//Archimedes", "Archimedes")],
     "couplingProperties: entry 'forceModels'", "Archimedes with modelType B"),
    ("Archimedes and gradPForce with A", [("CFD/constant/couplingProperties", "//Archimedes", "Archimedes"),
                                          ("CFD/constant/couplingProperties", "/* gradPForce", "gradPForce /*"),
                                          ("CFD/constant/couplingProperties", "modelType B;", 'modelType "A";')],
     None, "in model A the buoyancy", {"modelType": "A"}),
    # CFDEM's tutorials write their Props as OpenFOAM regular-expression keys
    ("regex Props keys", [("CFD/constant/couplingProperties", "twoWayMPIProps\n", '"(twoWayMPIProps|M2MProps)"\n'),
                          ("CFD/constant/couplingProperties", "engineProps\n", '"(engineProps|turboEngineM2MProps)"\n')],
     None, "locateModel", {"demScript": "../DEM/in.liggghts_run", "drag": "DiFelice"}),
    ("no force model", [("CFD/constant/couplingProperties", "    DiFeliceDrag\n", "")],
     "couplingProperties: entry 'forceModels'", "no DiFeliceDrag"),
    ("scaled drag", [("CFD/constant/couplingProperties", 'DiFeliceDragProps\n{\n', 'DiFeliceDragProps\n{\n    scaleDrag 0.5;\n')],
     "couplingProperties: entry 'scaleDrag'", "scaleDrag 0.5 in DiFeliceDragProps not supported"),
    ("scaled particle volume", [("CFD/constant/couplingProperties", "scaleUpVol  1.0;", "scaleUpVol  1.5;")],
     "couplingProperties: entry 'scaleUpVol'", "scaleUpVol 1.5 in dividedProps not supported"),
    ("drag on the particles only", [("CFD/constant/couplingProperties", 'DiFeliceDragProps\n{\n',
                                     'DiFeliceDragProps\n{\n    treatForceDEM true;\n')],
     "couplingProperties: entry 'treatForceDEM'", "treatForceDEM true in DiFeliceDragProps not supported"),
    # CFDEM's usual zeroGradient p at the inlet: cfdDemFoam refuses it (the gas's weight would drive a flow)
    ("p zeroGradient at the inlet", [("CFD/0/p", "inlet  { type fixedFluxPressure; value uniform 0; }",
                                      "inlet  { type zeroGradient; }")],
     "0/p: entry 'inlet'", "needs fixedFluxPressure"),
]
for tag, edits, where, what, *expect in variants:
    case = fresh("variant-" + re.sub(r"\W+", "-", tag))
    for f, old, new in edits:
        edit(os.path.join(case, f), old, new)
    cp = os.path.join(case, "CFD", "constant", "couplingProperties")
    before = open(cp).read()
    rc, out = import_case(os.path.join(case, "CFD"))
    lines = [l for l in out.splitlines() if what in l and ("error" in l) == (where is not None)]
    print(f"[{tag}] exit {rc}: {lines[0] if lines else out[-300:]}")
    if where is None:
        chk.true(f"{tag}: imported, with a note", rc == 0 and lines and "note" in lines[0])
        written = foam_entries(cp)
        for k, v in expect[0].items():
            chk.true(f"{tag}: {k} {v} written", written.get(k) == v, f"({written.get(k)})")
        continue
    chk.true(f"{tag}: non-zero exit", rc != 0, f"(exit {rc})")
    chk.true(f"{tag}: the error names the file and the entry", any(where in l and "error" in l for l in lines))
    chk.true(f"{tag}: nothing written", open(cp).read() == before and not os.path.exists(cp + ".cfdem"))
# the command line: --help (exit 0, --dry-run explained); an option it does not know is
# refused as an option, not read as a case folder; nothing written
case = fresh("import-cli")
cp = os.path.join(case, "CFD", "constant", "couplingProperties") if os.path.isdir(os.path.join(case, "CFD")) \
    else os.path.join(case, "constant", "couplingProperties")
before = open(cp).read()
h = subprocess.run([cfddem, "import-cfdem", "--help"], capture_output=True, text=True)
b = subprocess.run([cfddem, "import-cfdem", "--bogus", case], capture_output=True, text=True)
chk.true("import-cfdem --help: exit 0, the usage and --dry-run explained",
         h.returncode == 0 and "usage: cfddem import-cfdem" in h.stdout and "--dry-run   print" in h.stdout)
chk.true("import-cfdem --bogus <case>: exit 2, 'unknown option', nothing written",
         b.returncode == 2 and "unknown option '--bogus'" in b.stderr and open(cp).read() == before
         and not os.path.exists(cp + ".cfdem"), b.stderr[-300:])
chk.done()
