#!/usr/bin/python3
"""A run whose particles all leave the domain: 0.5 mm glass spheres in a 5 x 5 x 40 mm column
under 5 m/s of gas (Di Felice terminal velocity at eps = 1 below 5 m/s) are carried out
through the top, where the DEM box ends, within about 0.06 s; the run is set to end at
0.15 s with a write time at 0.04 s (particles still in) and every 0.04 s after it, so write
times fall after the last particle has left.

The run must end at once with exit 0 when the last particle has gone: the line
`all particles left the domain at t = ...; stopping`, the gas of that time written with
cfdDemState (particles 0, bedEmptiedAt) and no LIGGGHTS restart, finite fields, nothing
after it.  Continued from the last checkpoint with particles (0.04) it must empty at the
same time with the same gas state (bit for bit at writePrecision 17); continued from the
emptied checkpoint it must end at once, exit 0, saying there is nothing to continue.

    emptied.py serial | np2      (np2: mpirun -np 2, gas 1 x 1 x 2, LIGGGHTS processors 1 1 2)
"""
import math
import os
import re
import shutil
import subprocess
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from rcase import ck, chk, column, lattice, time_dirs, fields_finite, SCALE   # noqa: E402

VARIANT = sys.argv[1] if len(sys.argv) > 1 else "serial"
NP = 2 if VARIANT == "np2" else 1
case = ck.work_dir("emptied-" + VARIANT)
d = 0.0005
mg = 2500 * math.pi * d ** 3 / 6 * 9.81 * (1 - ck.RHO_F / 2500)
vt = ck.bisect(lambda v: ck.difelice_force(1.0, v, d / 2) - mg, 1e-3, 50)
chk.true("terminal velocity of a 0.5 mm sphere below the gas velocity 5 m/s", vt < 5.0, f"({vt:.3f} m/s)")
column(case, 0.005, 0.005, 0.04, 0.0025, 2e-6, 50, 0.15, 5.0,
       lattice(0.001, (0.0003, 0.0003, 0.025), (0.0047, 0.0047, 0.031)), d=d, writeInterval=0.04,
       restartable=True)
cd, n = re.subn(r"writePrecision\s+\d+", "writePrecision 17", open(f"{case}/system/controlDict").read())
cd = cd.replace("startFrom startTime", "startFrom latestTime")      # a plain rerun continues
if n != 1:
    raise SystemExit(f"{case}/system/controlDict: no writePrecision entry")
open(f"{case}/system/controlDict", "w").write(cd)
FIELDS = [f"processor{i}/" for i in range(NP)] if NP > 1 else [""]
if NP > 1:
    s = open(f"{case}/in.liggghts").read().replace("communicate single vel yes\n",
                                                   "communicate single vel yes\nprocessors 1 1 2\n")
    open(f"{case}/in.liggghts", "w").write(s)
    ck.foam(f"{case}/system/decomposeParDict", "dictionary",
            "numberOfSubdomains 2;\nmethod simple;\ncoeffs { n (1 1 2); }\n")
    ck.run(["decomposePar", "-force"], case, "log.decomposePar")


def solve(c):
    cmd = [ck.build_bin("cfdDemFoam")]
    if NP > 1:
        cmd = ["mpirun", "-np", str(NP), "--oversubscribe"] + cmd + ["-parallel"]
    try:
        p = subprocess.run(cmd, cwd=c, stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                           universal_newlines=True, timeout=240 * SCALE)
        rc, out = p.returncode, p.stdout
    except subprocess.TimeoutExpired:
        rc, out = "timeout", ""
    open(f"{c}/log.cfdDemFoam", "a").write(out)
    return rc, out


def times(c):
    return time_dirs(f"{c}/{FIELDS[0]}")


def state(c, t):
    p = f"{c}/{t}/cfdDemState"
    return dict(re.findall(r"(?m)^(\w+)\s+([^;]+);", open(p).read())) if os.path.isfile(p) else {}


def numbers(p):
    return re.findall(r"[-+]?\d[\d.eE+-]*", open(p).read())


rc, out = solve(case)
m = re.search(r"all particles left the domain at t = (\S+) s \(DEM step (\d+)\); stopping", out)
chk.true("exit 0 when the bed has emptied", rc == 0, f"(exit {rc})")
chk.true("the stop is said: 'all particles left the domain at t = ...; stopping'", m is not None,
         f"({out[-600:]})" if m is None else "")
t_empty = m.group(1) if m else None
last = times(case)[-1] if times(case) else None
chk.true("the last time folder is the emptying time, nothing after it", last == t_empty, f"({last} vs {t_empty})")
chk.true("the particles left before the first write time after 0.04 s (a write time after the last one left)",
         t_empty is not None and 0.04 < float(t_empty) < 0.08, f"(t = {t_empty})")
st = state(case, last) if last else {}
chk.true("its cfdDemState: particles 0, bedEmptiedAt = that time",
         st.get("particles") == "0" and st.get("bedEmptiedAt") == t_empty, f"({st})")
chk.true("no LIGGGHTS restart for the empty bed", last is not None and not os.path.exists(f"{case}/{last}/liggghts.restart")
         and not os.path.exists(f"{case}/{last}/liggghts.restart.tmp"))
chk.true("the gas fields of that time are finite", last is not None
         and all(not fields_finite(case, f"{fd}{last}") for fd in FIELDS))
chk.true("checkpoint 0.04 holds particles (liggghts.restart, cfdDemState particles > 0)",
         os.path.isfile(f"{case}/0.04/liggghts.restart") and int(state(case, "0.04").get("particles", "0")) > 0,
         f"({state(case, '0.04')})")
chk.true("no ERROR from LIGGGHTS", "ERROR" not in out)

# continued from the last checkpoint with particles: the same emptying, the same gas
cont = os.path.join(os.path.dirname(case), f"emptied-{VARIANT}-from-0.04")
shutil.rmtree(cont, ignore_errors=True)
shutil.copytree(case, cont, ignore=shutil.ignore_patterns("log.*"))
for fd in [""] + FIELDS:
    if t_empty and os.path.isdir(f"{cont}/{fd}{t_empty}"):
        shutil.rmtree(f"{cont}/{fd}{t_empty}")
cd = open(f"{cont}/system/controlDict").read().replace("startFrom startTime", "startFrom latestTime")
open(f"{cont}/system/controlDict", "w").write(cd)
rc2, out2 = solve(cont)
m2 = re.search(r"all particles left the domain at t = (\S+) s", out2)
chk.true("continued from 0.04: exit 0", rc2 == 0, f"(exit {rc2})")
chk.true("continued from 0.04: empties at the same time", m2 is not None and m2.group(1) == t_empty,
         f"({m2.group(1) if m2 else None} vs {t_empty})")
if t_empty and m2:
    for fd in FIELDS:
        for f in ("U", "p", "voidfraction"):
            a, b = f"{case}/{fd}{t_empty}/{f}", f"{cont}/{fd}{t_empty}/{f}"
            chk.true(f"continued from 0.04: {fd}{t_empty}/{f} bit-identical", numbers(a) == numbers(b))

# continued from the emptied checkpoint: nothing to do
rc3, out3 = solve(case)
chk.true("continued from the emptied checkpoint: exit 0", rc3 == 0, f"(exit {rc3})")
chk.true("... says there is nothing to continue", "nothing to continue" in out3, f"({out3[-400:]})")
chk.true("... and writes no new time", times(case)[-1] == last, f"({times(case)[-1]})")
chk.done()
