#!/usr/bin/python3
"""SIGTERM (a cluster's time limit, kill) ends cfdDemFoam as before (killed by the signal),
but its log says first which checkpoint the run can continue from: the latest time folder
holding both the gas fields and liggghts.restart when the signal came.  A 5 x 5 x 40 mm
column of 0.5 mm spheres, a checkpoint every 0.002 s, run serially and under mpirun -np 2
(the signal to mpirun, which passes it on), stopped after its second checkpoint."""
import os
import re
import signal
import subprocess
import sys
import time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from rcase import ck, chk, column, lattice, time_dirs, SCALE   # noqa: E402

work = ck.work_dir("stop-signal")


def case(name, np):
    c = os.path.join(work, name)
    column(c, 0.005, 0.005, 0.04, 0.0025, 2e-6, 50, 1.0, 0.2,
           lattice(0.001, (0.0003, 0.0003, 0.005), (0.0047, 0.0047, 0.011)), d=0.0005, writeInterval=0.002,
           restartable=True)
    if np > 1:
        s = open(f"{c}/in.liggghts").read()
        open(f"{c}/in.liggghts", "w").write(s.replace("communicate single vel yes\n",
                                                      "communicate single vel yes\nprocessors 1 1 2\n"))
        ck.foam(f"{c}/system/decomposeParDict", "dictionary",
                "numberOfSubdomains 2;\nmethod simple;\ncoeffs { n (1 1 2); }\n")
        ck.run(["decomposePar", "-force"], c, "log.decomposePar")
    return c


def complete(c):
    return [t for t in time_dirs(c) if os.path.isfile(f"{c}/{t}/liggghts.restart")]


for name, np in (("serial", 1), ("np2", 2)):
    c = case(name, np)
    cmd = [ck.build_bin("cfdDemFoam")]
    if np > 1:
        cmd = ["mpirun", "-np", "2", "--oversubscribe"] + cmd + ["-parallel"]
    log = open(f"{c}/log.cfdDemFoam", "w")
    p = subprocess.Popen(cmd, cwd=c, stdout=log, stderr=subprocess.STDOUT, env=dict(os.environ, PWD=c))
    t0 = time.time()
    while len(complete(c)) < 2 and p.poll() is None and time.time() - t0 < 120 * SCALE:
        time.sleep(0.05)
    p.send_signal(signal.SIGTERM)
    try:
        rc = p.wait(timeout=60)
    except subprocess.TimeoutExpired:
        p.kill()
        rc = "hang"
    log.close()
    out = open(f"{c}/log.cfdDemFoam").read()
    done = complete(c)
    m = re.findall(r"cfdDem: stopped by SIGTERM; the last checkpoint of this run is time (\S+):", out)
    chk.true(f"{name}: SIGTERM after the second checkpoint ends the run (exit {rc}, not 0, no hang)",
             rc not in (0, "hang") and len(done) >= 2)
    # the latest complete one (or the one before, had the signal come between a restart's
    # rename and the line's update: microseconds)
    chk.true(f"{name}: the log names the last complete checkpoint ({m[-1] if m else 'none'}; complete: {done[-2:]})",
             len(m) == 1 and m[0] in done[-2:] and "continue from it" in out)
chk.done()
