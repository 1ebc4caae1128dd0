#!/usr/bin/python3
"""Restart: a checkpoint (OpenFOAM time folder + <time>/liggghts.restart with the particles,
their contact and liquid-bridge history, the per-atom coupling forces and every atom's total
force and torque) continued to the end must give the same result as the uninterrupted run,
bit for bit, serial and parallel.  A wet (Mikami) bed fluidized at 1.6 m/s, 0.02 s,
checkpoint at 0.01 s.  Compared at 0.02 s: every particle's x, v, omega (LIGGGHTS dump,
%.17g; and the atom order), the gas U, p, voidfraction, Ksl (writePrecision 17) and the
count of live bridges.

Writing the checkpoint must not perturb the run beyond round-off: the same run without the
checkpoint equals it within 1e-12 (largest difference / largest value of x, v, omega) 1 ms
after the checkpoint time (later, a round-off difference grows with the chaotic motion).

Variants (all bit-identical asserted):
  exact : forces that depend on positions only (springs, Mikami bridges, gravity, the coupling
          force held over the interval by couple/cfd/force)
  damped: the paper's contact (normal and tangential damping, Coulomb friction 0.3: tangential
          history and torques) and couple/cfd/force/implicit (Ksl (uf - v) every DEM step)
  np2   : damped under mpirun -np 2 (gas decomposed 2 x 1 x 1, LIGGGHTS processors 2 1 1:
          the bed is cut in two, particles cross between the ranks)

Also: a run killed while writing the LIGGGHTS restart (left as liggghts.restart.tmp) is
refused at that time with a message naming the previous checkpoint, and the previous
checkpoint still continues to the same result.
"""
import os
import re
import shutil
import sys

sys.path.insert(0, os.path.join(os.environ["CFDDEM_ROOT"], "tools"))
from cfddem.case import casekit as ck

chk = ck.Checks()


def particles(path):
    rows = [l.split() for l in open(path).read().split("ITEM: ATOMS")[1].split("\n")[1:] if l.strip()]
    return [r[0] for r in rows], {r[0]: [float(x) for x in r[1:]] for r in rows}


def thermo(case, step):
    """(kinetic energy, live bridges x 2) at a step, from log.liggghts"""
    m = re.findall(rf"^\s+{step}\s+\d+\s+(\S+)\s+(\S+)\s*$", open(f"{case}/log.liggghts").read(), re.M)
    return m[-1] if m else None


VARIANT = sys.argv[1] if len(sys.argv) > 1 else "exact"
NP = 2 if VARIANT == "np2" else 1
# where the gas fields of a time are: the case, or its processor folders
FIELD_DIRS = [f"processor{i}/" for i in range(NP)] if NP > 1 else [""]


def solver(case):
    cmd = [ck.build_bin("cfdDemFoam")]
    if NP > 1:
        cmd = ["mpirun", "-np", str(NP), "--oversubscribe"] + cmd + ["-parallel"]
    return ck.run(cmd, case, "log.cfdDemFoam", check=False)

# What makes the continued run bit-identical (coupling/liggghts/demEngine.cpp; each measured
# as the largest |dv| at 0.02 s in the damped variant without it):
#   - the checkpoint keeps every atom's total force and torque of the last step; the first
#     step after the checkpoint uses them, not LIGGGHTS' setup ones (re-evaluated with
#     full-step v and omega): without the forces 8.7e-3 m/s, without the torques 1.8e-7 m/s
#   - the run that writes the checkpoint sets up afresh after it, as the continued run does
#     (neighbour lists, atom order): without it 2.3e-17 m/s
#   - the continued run initialises LIGGGHTS twice, as the writing run did (write_restart
#     initialises; the neighbour cutoff of wet walls only comes in from the second init):
#     without it 1.7e-17 m/s
work = ck.work_dir("restart-" + VARIANT)
Lx, Ly, Lz, cell = 0.008, 0.008, 0.04, 0.004
DT, N, T1, T2 = 1e-6, 100, 0.01, 0.02
full = os.path.join(work, "full")
ck.box_case(full, (0, 0, 0), (Lx, Ly, Lz), (2, 2, 10), U_in=(0, 0, 1.6), deltaT=DT * N,
            endTime=T2, writeInterval=T1,
            coupling=dict(demScript="in.liggghts", couplingInterval=N, voidage="divided", modelType="B"))
# every digit of the gas state in the checkpoint (a silent no-op here once made the
# continued run differ at round-off)
ck.edit_file(f"{full}/system/controlDict", r"writePrecision\s+\d+", "writePrecision 17")

dem = ck.dem_header((0, 0, 0), (Lx, Ly, Lz), DT, N,
                    force="couple/cfd/force" if VARIANT == "exact" else "couple/cfd/force/implicit")
if VARIANT == "exact":
    for k in ("gamman", "gammat"):
        dem = dem.replace(f"{k} peratomtypepair 1 2343.7", f"{k} peratomtypepair 1 0")
    dem = dem.replace("coefficientFriction peratomtypepair 1 0.3", "coefficientFriction peratomtypepair 1 0")
create = ['create_box 1 domain', 'lattice sc 0.00105 origin 0.5 0.5 0.5',
          'region pts block 0.0005 0.0075 0.0005 0.0075 0.0005 0.012 units box',
          'create_atoms 1 region pts units box', 'set group all diameter 0.001 density 2500']
dem = dem.replace("create_box 1 domain\n",
                  'if "${cfdDemRestart} == 1" then "read_restart ${cfdDemRestartFile}" else '
                  + " ".join(f'"{c}"' for c in create) + "\n")
dem = dem.replace("pair_style gran model hooke/stiffness tangential history\n",
                  "fix st all property/global surfaceTension scalar 0.073\n"
                  "fix ca all property/global contactAngle peratomtype 0.0\n"
                  "fix lc all property/global liquidContent peratomtype 1e-2\n"
                  "pair_style gran model hooke/stiffness tangential history cohesion mikami\n")
walls = "".join(f"fix w{i} all wall/gran model hooke/stiffness tangential history cohesion mikami primitive type 1 {p}\n"
                for i, p in enumerate(["xplane 0", f"xplane {Lx}", "yplane 0", f"yplane {Ly}", "zplane 0"]))
dem = dem.replace("fix integr all nve/sphere\n", walls + "fix integr all nve/sphere\n")
dem += f"""compute nb all reduce sum f_liquidBridges[1]
dump d all custom {int(T2 / DT)} dump.*.particles id x y z vx vy vz omegax omegay omegaz
dump_modify d format "%d %.17g %.17g %.17g %.17g %.17g %.17g %.17g %.17g %.17g"
dump d1 all custom {int(T1 / DT) + 1000} early.*.particles id x y z vx vy vz omegax omegay omegaz
dump_modify d1 format "%d %.17g %.17g %.17g %.17g %.17g %.17g %.17g %.17g %.17g"
thermo_style custom step atoms ke c_nb
thermo_modify format float %.17g
thermo 1000
"""
if NP > 1:
    dem = dem.replace("communicate single vel yes\n", "communicate single vel yes\nprocessors 2 1 1\n")
ck.write(f"{full}/in.liggghts", dem)
ck.run(["blockMesh"], full, "log.blockMesh")
if NP > 1:
    ck.foam(f"{full}/system/decomposeParDict", "dictionary",
            "numberOfSubdomains 2;\nmethod simple;\ncoeffs { n (2 1 1); }\n")
    ck.run(["decomposePar", "-force"], full, "log.decomposePar")
# the same run without the checkpoint at 0.01 s (written at 0.02 s only)
nockpt = os.path.join(work, "no-checkpoint")
shutil.copytree(full, nockpt)
cdict = open(f"{nockpt}/system/controlDict").read().replace(f"writeInterval {T1}", f"writeInterval {T2}")
open(f"{nockpt}/system/controlDict", "w").write(cdict)

rc, out = solver(full)
chk.true("uninterrupted run 0 -> 0.02 s: exit 0", rc == 0, f"(exit {rc})")
ok1 = os.path.isfile(f"{full}/0.01/liggghts.restart") and not os.path.exists(f"{full}/0.01/liggghts.restart.tmp")
chk.true("checkpoint 0.01/ holds liggghts.restart (no .tmp left)", ok1)
tc = thermo(full, int(T1 / DT))
chk.true("live liquid bridges in the checkpoint (step 10000)", tc is not None and float(tc[1]) > 0,
         f"({float(tc[1]) / 2 if tc else 0:.0f} bridges)")


def continue_from(name, prepare=None):
    c = os.path.join(work, name)
    shutil.copytree(full, c, ignore=shutil.ignore_patterns("0.02", "dump.*", "early.*", "log.*"))
    cdict = open(f"{c}/system/controlDict").read().replace("startFrom startTime", "startFrom latestTime")
    open(f"{c}/system/controlDict", "w").write(cdict)
    if prepare:
        prepare(c)
    rc, out = solver(c)
    return c, rc, out


def numbers(path):
    return [w for w in re.findall(r"[-+]?\d[\d.eE+-]*", open(path).read())]


def field_difference(path_a, path_b):
    """largest |difference| / largest |value| of two field files' numbers; infinite unless
    both hold the same, non-zero count"""
    a = [float(w) for w in numbers(path_a)]
    b = [float(w) for w in numbers(path_b)]
    if not a or len(a) != len(b):
        return float("inf")
    return max(abs(p - q) for p, q in zip(a, b)) / max(max(abs(p) for p in a), 1e-300)


def compare(c, label):
    dump = f"dump.{int(T2 / DT)}.particles"
    oa, ra = particles(f"{full}/{dump}")
    ob, rb = particles(f"{c}/{dump}")
    chk.true(f"{label}: same particles at 0.02 s", ra.keys() == rb.keys(), f"({len(ra)} vs {len(rb)})")
    big = {}
    for name, sl in (("x", slice(0, 3)), ("v", slice(3, 6)), ("omega", slice(6, 9))):
        d = max((abs(p - q) for k in ra for p, q in zip(ra[k][sl], rb.get(k, ra[k])[sl])), default=0)
        big[name] = max(abs(p) for k in ra for p in ra[k][sl])
        chk.true(f"{label}: every particle's {name} bit-identical at 0.02 s", d == 0,
                 f"(largest difference {d:.3e}, largest |{name}| {big[name]:.3g})")
    # friction turns the particles (damped), frictionless contacts cannot (exact)
    if VARIANT == "exact":
        chk.true("frictionless contacts: no particle rotates (omega = 0)", big["omega"] == 0, f"({big['omega']:.3g} rad/s)")
    else:
        chk.true("friction active: particles rotate (|omega| max > 1 rad/s)", big["omega"] > 1, f"({big['omega']:.3g} rad/s)")
    chk.true(f"{label}: same atom order in LIGGGHTS (the force sums run in the same order)", oa == ob)
    for f in [d + "0.02/" + f for d in FIELD_DIRS for f in ("U", "p", "voidfraction", "Ksl")]:
        chk.true(f"{label}: {f} identical (writePrecision 17)", numbers(f"{full}/{f}") == numbers(f"{c}/{f}"))
        chk.true(f"{label}: {f} finite", not re.search(r"\b(nan|inf)\b", open(f"{c}/{f}").read(), re.I))
    # the time averages go on from the checkpoint's means and averagingTime: the running
    # sums are rebuilt from fields written at writePrecision 17, so equal to round-off
    for f in [d + "0.02/" + f for d in FIELD_DIRS for f in ("solidFractionMean", "particleVelocityMean", "particleFractionMean")]:
        d = field_difference(f"{full}/{f}", f"{c}/{f}")
        chk.below(f"{label}: {f} continued = uninterrupted (max |difference| / max |value|)", d, 1e-12)
    ta, tb = thermo(full, int(T2 / DT)), thermo(c, int(T2 / DT))
    print(f"{label}: kinetic energy, 2 x live bridges at step {int(T2 / DT)}: {ta} vs {tb}")
    chk.true(f"{label}: kinetic energy and live-bridge count at 0.02 s identical", ta is not None and ta == tb)


def particle_difference(c, dump):
    """{x, v, omega: largest difference / largest magnitude} between full and c"""
    _, ra = particles(f"{full}/{dump}")
    _, rb = particles(f"{c}/{dump}")
    chk.true(f"same particles in {dump}", ra.keys() == rb.keys(), f"({len(ra)} vs {len(rb)})")
    rel = {}
    for name, sl in (("x", slice(0, 3)), ("v", slice(3, 6)), ("omega", slice(6, 9))):
        d = max((abs(p - q) for k in ra for p, q in zip(ra[k][sl], rb.get(k, ra[k])[sl])), default=0)
        big = max(abs(p) for k in ra for p in ra[k][sl])
        rel[name] = d / big if big else d
    return rel


def compare_roundoff(c, label, tol=1e-12):
    """1 ms (1000 DEM steps) after the checkpoint: largest difference / largest magnitude
    per quantity below tol (round-off).  Later a round-off difference grows with the
    chaotic particle motion (measured: about x10 per ms at np 2), so 0.02 s is printed only"""
    early = f"early.{int(T1 / DT) + 1000}.particles"
    rel = particle_difference(c, early)
    for name, r in rel.items():
        chk.below(f"{label}: max |d{name}| / max |{name}| at {T1 + 1000 * DT:g} s", r, tol)
    # at 0.02 s the round-off has grown with the motion (measured at np 2: v 4e-10, omega
    # 8e-10, the gas 2e-13; serially 2e-16 and 0): bounded loosely, far below what a checkpoint
    # that changed the run would leave (a step's forces missing: of order 1e-3)
    late = particle_difference(c, f"dump.{int(T2 / DT)}.particles")
    print(f"{label}: at 0.02 s (round-off grown with the motion): " + ", ".join(f"{k} {v:.2e}" for k, v in late.items()))
    for name, r in late.items():
        chk.below(f"{label}: max |d{name}| / max |{name}| at 0.02 s (round-off grown, bound 1e-6)", r, 1e-6)
    for f in [d + "0.02/" + f for d in FIELD_DIRS for f in ("U", "p", "voidfraction", "Ksl")]:
        d = field_difference(f"{full}/{f}", f"{c}/{f}")
        chk.below(f"{label}: {f} max |difference| / max |value| (bound 1e-8)", d, 1e-8)


# writing a checkpoint does not perturb the run beyond round-off: the first step after it
# uses the forces and torques of the step before (LIGGGHTS' setup after write_restart
# re-evaluates them); neighbour lists and atom order rebuilt there sum in another order
rc, out = solver(nockpt)
chk.true("the same run without the checkpoint at 0.01 s: exit 0", rc == 0, f"(exit {rc})")
if rc == 0:
    compare_roundoff(nockpt, "without the checkpoint")

c, rc, out = continue_from("continued")
chk.true("continued 0.01 -> 0.02 s: exit 0, restart read", rc == 0 and "restart from checkpoint" in out, f"(exit {rc})")
chk.true("the coupling forces came with the restart", "coupling forces restored from the checkpoint" in out)
if rc == 0:
    compare(c, "continued")


if NP == 1:
    # killed while writing the LIGGGHTS restart of 0.02: 0.02/ has the gas, liggghts.restart.tmp only
    def killed(c):
        shutil.copytree(f"{full}/0.02", f"{c}/0.02")
        os.rename(f"{c}/0.02/liggghts.restart", f"{c}/0.02/liggghts.restart.tmp")


    c2, rc, out = continue_from("killed", killed)
    flat = re.sub(r"\s+", " ", out)
    chk.true("half-written checkpoint refused: non-zero exit, message names it and the checkpoint to start from (0.01)",
             rc != 0 and re.search(r"start time 0.02 has an incomplete LIGGGHTS restart .*0.02/liggghts.restart.tmp.*previous time folder"
                                   r" with a complete one \(0\.01\)", flat) is not None,
             f"(exit {rc})")
    shutil.rmtree(f"{c2}/0.02")
    rc, out = solver(c2)
    chk.true("the previous checkpoint (0.01) still continues: exit 0", rc == 0, f"(exit {rc})")
    if rc == 0:
        compare(c2, "after the killed write")
chk.done()
