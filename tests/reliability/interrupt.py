#!/usr/bin/python3
"""Ctrl-C on a case's Allrun: SIGINT to the whole job (the terminal's process group) while a
coupled run is under way. The monitor ends on it; the solver, a background job of the
Allrun, must end too (it ran on to its end before), the Allrun exits 130 and says how to go
on, and a --continue then goes on from the checkpoint it names.

A copy of the shipped quickstart, its --short settling, its dry variant, a checkpoint every
0.01 s of gas; interrupted after the run's first progress line past the 0.01 s checkpoint."""
import os
import re
import shutil
import signal
import subprocess
import sys
import time

sys.path.insert(0, os.path.join(os.environ["CFDDEM_ROOT"], "tools"))
from cfddem.case import casekit as ck  # noqa: E402

ROOT = os.environ["CFDDEM_ROOT"]
chk = ck.Checks()
work = ck.work_dir("interrupt")
case = os.path.join(work, "quickstart")
shutil.copytree(os.path.join(ROOT, "cases", "quickstart"), case, ignore=shutil.ignore_patterns("run", "results"))
cp = open(os.path.join(case, "caseParameters")).read()
cp, n = re.subn(r"(?m)^writeInterval\s+[^;]+;", "writeInterval   0.01;", cp)
assert n == 1, "caseParameters: no writeInterval"
open(os.path.join(case, "caseParameters"), "w").write(cp)
env = dict(os.environ, BED_SETTLED_ROOT=os.path.join(work, "settled"))
args = ["--short", "--only", "dry", "--gas-time", "0.2"]
log = open(os.path.join(case, "allrun.log"), "w")
p = subprocess.Popen(["bash", os.path.join(case, "Allrun"), *args], cwd=case, env=env, stdout=log,
                     stderr=subprocess.STDOUT, start_new_session=True)
run = os.path.join(case, "run", "dry")
deadline = time.time() + 400
seen = False
while time.time() < deadline and p.poll() is None:
    text = open(os.path.join(case, "allrun.log"), errors="replace").read()
    # a progress line after the first checkpoint (gas time 0.01 s = t 0.16 s)
    if os.path.isfile(os.path.join(run, "0.01", "liggghts.restart")) and re.search(r"\[dry\] t = 0\.1[7-9]", text):
        seen = True
        break
    time.sleep(0.5)
chk.true("the run got past its first checkpoint (0.01 s of gas)", seen)
os.killpg(p.pid, signal.SIGINT)
try:
    rc = p.wait(timeout=120)
except subprocess.TimeoutExpired:
    os.killpg(p.pid, signal.SIGKILL)
    rc = None
log.close()
text = open(os.path.join(case, "allrun.log"), errors="replace").read()
print(text[-1500:])
chk.true("Ctrl-C: the Allrun exits 130", rc == 130, f"(exit {rc})")
try:
    os.killpg(p.pid, 0)
    alive = True
except ProcessLookupError:
    alive = False
chk.true("... and nothing of the job is left running (the solver stopped too)", not alive)
m = re.search(r"interrupted: the solver is stopped; its last complete checkpoint is at (\S+) s of gas: "
              r"\./Allrun --continue", text)
chk.true("... it names the last checkpoint and --continue", m is not None and float(m.group(1)) >= 0.01,
         f"({m.group(0) if m else 'no such line'})")
chk.true("... and no Python traceback", "Traceback" not in text)
# on from the named checkpoint to 0.02 s after it
end = "%g" % round((float(m.group(1)) if m else 0.01) + 0.02, 6)
r = subprocess.run(["bash", os.path.join(case, "Allrun"), "--short", "--only", "dry", "--gas-time", end, "--continue"],
                   cwd=case, env=env, capture_output=True, text=True, timeout=400)
chk.true(f"./Allrun --continue goes on from it to {end} s: exit 0, that checkpoint written, the run read its "
         "checkpoint's particles", r.returncode == 0 and os.path.isfile(os.path.join(run, end, "liggghts.restart"))
         and "of the checkpoint continued" in open(os.path.join(run, "log.cfdDemFoam"), errors="replace").read(),
         f"(exit {r.returncode}; {r.stderr[-300:]})")
chk.done()
