#!/usr/bin/python3
"""A decomposed case run the wrong way: each must stop at start with exit 1, say what to do,
and leave what the case holds as it was.  A 5 x 5 x 40 mm column of 0.5 mm spheres under
0.2 m/s of gas (they settle, none leaves), gas 1 x 1 x 2 and LIGGGHTS processors 1 1 2,
a checkpoint every 0.002 s.  In a decomposed case the gas fields are in processor*/<t>/ and
the particles' checkpoint in the case's own <t>/, so each misuse below mixed two runs or
lost one before it was refused:

  1. `mpirun -np 2 cfdDemFoam` without -parallel: two serial gas solvers in one folder
     (they wrote over each other's time folders, then crashed in MPI);
  2. a decomposed run continued serially: refused naming processor*/ and reconstructPar
     (OpenFOAM's "cannot find file 0.004/p" before);
  3. a parallel run after the case went on serially (reconstructPar, then a serial run to
     0.006): processor*/ end at 0.004, so it re-ran 0.004-0.006 and wrote over the serial
     run's particle checkpoint, whose gas stayed; refused, the checkpoint byte for byte
     as it was, and the remedy the message gives (decomposePar -latestTime -force) goes on;
  4. processor*/ decomposed from a mesh that was changed since: refused, naming both
     cell counts (it ran on the old mesh before); a mesh made in parallel after
     decomposePar (processor*/ newer than constant/polyMesh) runs.
"""
import os
import re
import shutil
import subprocess
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from rcase import ck, chk, column, lattice, time_dirs, SCALE   # noqa: E402

work = ck.work_dir("parallel-misuse")
base = os.path.join(work, "base")
column(base, 0.005, 0.005, 0.04, 0.0025, 2e-6, 50, 0.004, 0.2,
       lattice(0.001, (0.0003, 0.0003, 0.005), (0.0047, 0.0047, 0.011)), d=0.0005, writeInterval=0.002,
       restartable=True)
s = open(f"{base}/in.liggghts").read()
open(f"{base}/in.liggghts", "w").write(s.replace("communicate single vel yes\n",
                                                 "communicate single vel yes\nprocessors 1 1 2\n"))
cd = open(f"{base}/system/controlDict").read()
if "startFrom startTime" not in cd:
    raise SystemExit(f"{base}/system/controlDict: no 'startFrom startTime' to make latestTime")
open(f"{base}/system/controlDict", "w").write(cd.replace("startFrom startTime", "startFrom latestTime"))
ck.foam(f"{base}/system/decomposeParDict", "dictionary",
        "numberOfSubdomains 2;\nmethod simple;\ncoeffs { n (1 1 2); }\n")
ck.run(["decomposePar", "-force"], base, "log.decomposePar")


def copy(name):
    c = os.path.join(work, name)
    shutil.rmtree(c, ignore_errors=True)
    shutil.copytree(base, c)
    return c


def solver(c, parallel, mpi=None, hide_size=False):
    """cfdDemFoam in c: serial, under mpirun -np 2 with -parallel, or (mpi, not parallel)
    under mpirun -np 2 without it; hide_size: without the launcher's rank count in the
    environment (another MPI's launcher), so that the coupling asks MPI itself"""
    cmd = [ck.build_bin("cfdDemFoam")]
    if hide_size:
        cmd = ["env", "-u", "OMPI_COMM_WORLD_SIZE", "-u", "PMI_SIZE"] + cmd
    if parallel or mpi:
        cmd = ["mpirun", "-np", "2", "--oversubscribe"] + cmd + (["-parallel"] if parallel else [])
    try:
        p = subprocess.run(cmd, cwd=c, stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                           universal_newlines=True, env=dict(os.environ, PWD=c), timeout=120 * SCALE)
        rc, out = p.returncode, p.stdout
    except subprocess.TimeoutExpired:
        rc, out = "timeout", ""
    open(f"{c}/log.cfdDemFoam", "a").write(out)
    return rc, re.sub(r"\s+", " ", out)


def set_end(c, t):
    cd = open(f"{c}/system/controlDict").read()
    cd, n = re.subn(r"\bendTime\s+[^;]+;", f"endTime {t};", cd)
    if n != 1:
        raise SystemExit(f"{c}/system/controlDict: no endTime entry")
    open(f"{c}/system/controlDict", "w").write(cd)


def dem_grid(c, parallel):
    """LIGGGHTS' processors 1 1 2 for a parallel run, none for a serial one"""
    s = open(f"{c}/in.liggghts").read().replace("processors 1 1 2\n", "")
    if parallel:
        s = s.replace("communicate single vel yes\n", "communicate single vel yes\nprocessors 1 1 2\n")
    open(f"{c}/in.liggghts", "w").write(s)


def why(rc, out, want=1):
    """the exit, and the output's tail when it is not the one wanted"""
    return f"(exit {rc})" + ("" if rc == want else " " + out[-600:])


def listing(c):
    return sorted(os.path.relpath(os.path.join(r, f), c) for r, _, fs in os.walk(c) for f in fs)


# 1. mpirun without -parallel
c = copy("no-parallel")
before = listing(c)
rc, out = solver(c, parallel=False, mpi=True)
chk.true("mpirun -np 2 cfdDemFoam (no -parallel): exit 1 at start (the solver's check), naming -parallel and the command to use",
         rc == 1 and "mpirun without -parallel" in out and "mpirun -np 2 cfdDemFoam -parallel" in out
         and "checkDecomposition" in out,
         why(rc, out))
after = [f for f in listing(c) if f != "log.cfdDemFoam"]
chk.true("... and nothing written in the case (no time folder, no LIGGGHTS log)", after == before,
         f"(new: {sorted(set(after) - set(before))})")
rc, out = solver(c, parallel=False, mpi=True, hide_size=True)
after = [f for f in listing(c) if f != "log.cfdDemFoam"]
chk.true("... and with the launcher's rank count hidden: the coupling's own MPI check, exit 1, nothing written",
         rc == 1 and "mpirun without -parallel" in out and "liggghtsCoupling" in out and after == before, why(rc, out))

# the parallel run to 0.004 (checkpoints 0.002, 0.004)
c = copy("switched")
rc, out = solver(c, parallel=True)
chk.true("the decomposed column runs on 2 ranks to 0.004 s", rc == 0 and time_dirs(f"{c}/processor0") == ["0.002", "0.004"]
         and os.path.isfile(f"{c}/0.004/liggghts.restart"), f"(exit {rc}, processor0: {time_dirs(c + '/processor0')})")

# ... its latest time made no checkpoint (the particles' restart lost): the message names
# what to move aside, processor*/0.004/ (the gas) and 0.004/
nc = os.path.join(work, "no-checkpoint")
shutil.rmtree(nc, ignore_errors=True)
shutil.copytree(c, nc)
os.remove(f"{nc}/0.004/liggghts.restart")
rc, out = solver(nc, parallel=True)
chk.true("a parallel start time without its liggghts.restart: exit 1, naming the last checkpoint 0.002 and"
         " processor*/0.004/ to move aside", rc == 1 and "last complete checkpoint (0.002)" in out
         and "after moving processor*/0.004/ (and 0.004/) aside" in out, why(rc, out))

# 2. ... continued serially
set_end(c, 0.006)
rc, out = solver(c, parallel=False)
chk.true("the decomposed run continued serially: exit 1, naming processor*/0.004, -parallel and reconstructPar",
         rc == 1 and "gas fields of this time are in" in out and "processor*/0.004" in out
         and "mpirun -np 2 cfdDemFoam -parallel" in out and "reconstructPar" in out, why(rc, out))
chk.true("... and writes nothing (no 0.006)", not os.path.exists(f"{c}/0.006"))

# 3. reconstructed, on serially to 0.006; then in parallel again
ck.run(["reconstructPar"], c, "log.reconstructPar")
dem_grid(c, parallel=False)
rc, out = solver(c, parallel=False)
chk.true("reconstructPar, then the serial run goes on to 0.006", rc == 0 and os.path.isfile(f"{c}/0.006/liggghts.restart")
         and os.path.isfile(f"{c}/0.006/U"), f"(exit {rc})")
with open(f"{c}/0.006/liggghts.restart", "rb") as f:
    serial_restart = f.read()
set_end(c, 0.008)
dem_grid(c, parallel=True)
rc, out = solver(c, parallel=True)
chk.true("then the parallel run (processor*/ end at 0.004): exit 1, naming the later checkpoint 0.006 and the remedy",
         rc == 1 and "holds checkpoints (0.006 s) later than this parallel run's start 0.004" in out
         and "decomposePar -latestTime -force" in out, why(rc, out))
with open(f"{c}/0.006/liggghts.restart", "rb") as f:
    same = f.read() == serial_restart
chk.true("... the serial run's 0.006 checkpoint byte for byte as it was, nothing new in processor*/",
         same and time_dirs(f"{c}/processor0") == ["0.002", "0.004"])
ck.run(["decomposePar", "-latestTime", "-force"], c, "log.decomposePar2")
rc, out = solver(c, parallel=True)
chk.true("... its remedy: decomposePar -latestTime -force, and the parallel run goes on from 0.006 to 0.008",
         rc == 0 and "restart from checkpoint" in out and time_dirs(f"{c}/processor0") == ["0.006", "0.008"]
         and os.path.isfile(f"{c}/0.008/liggghts.restart"), f"(exit {rc}, processor0: {time_dirs(c + '/processor0')})")

# 4. the mesh refined after decomposePar
c = copy("stale-mesh")
bm = open(f"{c}/system/blockMeshDict").read()
bm, n = re.subn(r"\(\s*2\s+2\s+16\s*\)", "(2 2 32)", bm)
if n != 1:
    raise SystemExit(f"{c}/system/blockMeshDict: no (2 2 16) cells to refine")
open(f"{c}/system/blockMeshDict", "w").write(bm)
ck.run(["blockMesh"], c, "log.blockMesh2")
rc, out = solver(c, parallel=True)
chk.true("processor*/ of the 64-cell mesh under a 128-cell constant/polyMesh: exit 1, naming both, to move processor*/ aside",
         rc == 1 and "processor*/ hold a mesh of 64 cells" in out and "one of 128" in out and "Move processor*/ aside" in out
         and "decomposePar again" in out,
         why(rc, out))
chk.true("... and writes nothing", time_dirs(f"{c}/processor0") == [] and not os.path.exists(f"{c}/0.002"))
# ... but a mesh made in parallel after decomposePar (snappyHexMesh -parallel, refineMesh
# -parallel: processor*/ newer than constant/polyMesh) is the run's own: it runs
for d in ("processor0", "processor1"):
    for f in os.listdir(f"{c}/{d}/constant/polyMesh"):
        os.utime(f"{c}/{d}/constant/polyMesh/{f}")
rc, out = solver(c, parallel=True)
chk.true("processor*/ meshes newer than constant/polyMesh (made in parallel): the run goes on, exit 0",
         rc == 0 and time_dirs(f"{c}/processor0") == ["0.002", "0.004"], why(rc, out, 0))
chk.done()
