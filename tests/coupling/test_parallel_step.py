#!/usr/bin/python3
"""The whole coupled step under mpirun -np 2 against the serial one, from one checkpoint.

A bed of 1155 of the paper's spheres (lattice start, the paper's damped contact with
friction) under gas at 1.2 m/s runs serially to a checkpoint at 0.03 s, when it is moving.
From that checkpoint three runs go on for 8 coupling intervals (320 DEM steps): serially,
and twice under mpirun -np 2 with the bed cut across x for LIGGGHTS (processors 2 1 1)
and, for the gas, across y (simple (1 2 1)) or across the flow at z = 8 mm, through the
bed (manual), so the two cuts do not line up and particles touch and move across both.
Everything of a coupled step is in the comparison: LIGGGHTS with contacts between its
ranks, the exchange, locate, voidage and drag, and the gas solved on two ranks (its
linear solvers to 1e-14, so that their tolerance does not hide a difference).  All of it
twice: with each particle's drag from its cell's values, and with the shipped default (eps
and gas velocity at the particle, the solid fraction and momentum exchange smoothed over one
diameter: the filter's fluxes cross the processor faces; treating those faces as walls fails
the smoothed runs by 1e-4 of a diameter in x and 3-7 % in the fluid force).  Two runs of
the same algorithm differ by round-off only, and over 8 intervals a round-off difference
stays far below 1e-10 of the values (it grows about x10 per 1000 DEM steps with the
particles' chaotic motion, tests/reliability/restart.py).

Checked after every interval (LIGGGHTS dump, %.17g): each particle's x (/ the particle
diameter), v, omega and the fluid force LIGGGHTS applied (dragforce), largest difference /
largest magnitude <= 1e-10; at the end the gas U, p, voidfraction and Ksl (writePrecision
17, np 2 reconstructed), the same.  That the comparison means something: the particles
move (|v| > 0.05 m/s), the fluid force is not zero, and in each np 2 run both DEM ranks
and both gas ranks hold particles (postProcessing/exchange.json).

This is what separates a parallel defect from chaos: a long serial and a long np 2 run of
a fluidized bed follow different histories (cases/fluidization-curve --np2 compares their
time averages); here they start from one state and must stay together."""
import json
import os
import re
import shutil
import sys

sys.path.insert(0, os.path.join(os.environ["CFDDEM_ROOT"], "tools"))
from cfddem.case import casekit as ck

chk = ck.Checks()
work = ck.work_dir("parallel-step")
Lx, Ly, Lz = 0.016, 0.008, 0.04
DT, N, T1, K = 5e-6, 40, 0.03, 8
T2 = round(T1 + K * N * DT, 9)
TOL = 1e-10
# the drag from each particle's cell, and the shipped default: eps and gas velocity at the
# particle, solid fraction and momentum exchange smoothed over one diameter (the filter's
# fluxes cross the processor faces)
SMOOTHED = dict(smoothingLength=0.001, particleVoidage="cellPoint", interpolation="cellPoint")


dem = ck.dem_header((0, 0, 0), (Lx, Ly, Lz), DT, N)
create = ['create_box 1 domain', 'lattice sc 0.00105 origin 0.5 0.5 0.5',
          f'region pts block 0.0005 {Lx - 0.0005} 0.0005 {Ly - 0.0005} 0.0005 0.012 units box',
          'create_atoms 1 region pts units box', 'set group all diameter 0.001 density 2500']
dem = dem.replace("create_box 1 domain\n",
                  '${procs}if "${cfdDemRestart} == 1" then "read_restart ${cfdDemRestartFile}" else '
                  + " ".join(f'"{c}"' for c in create) + "\n")
dem = dem.replace("fix integr all nve/sphere\n",
                  ck.bed_walls(Lx, Ly, Lz) + "fix integr all nve/sphere\n")


def checkpoint(name, coupling):
    """the serial run to the checkpoint at T1"""
    first = os.path.join(work, name)
    ck.box_case(first, (0, 0, 0), (Lx, Ly, Lz), (4, 2, 10), U_in=(0, 0, 1.2), deltaT=DT * N,
                endTime=T1, writeInterval=T1,
                coupling=dict(demScript="in.liggghts", couplingInterval=N, voidage="centre", modelType="B",
                              **coupling))
    ck.edit_file(f"{first}/system/controlDict", r"writePrecision\s+\d+", "writePrecision 17")
    ck.edit_file(f"{first}/system/fvSolution", r"tolerance 1e-10", "tolerance 1e-14", expect=2)
    ck.write(f"{first}/in.liggghts", dem.replace("${procs}", ""))
    ck.run(["blockMesh"], first, "log.blockMesh")
    ck.run([ck.build_bin("cfdDemFoam")], first, "log.cfdDemFoam")
    chk.true(f"{name}: checkpoint {T1:g}/ written (liggghts.restart)", os.path.isfile(f"{first}/{T1:g}/liggghts.restart"))
    return first

DUMP = (f"dump d all custom {N} parts.*.dump id x y z vx vy vz omegax omegay omegaz "
        "f_dragforce[1] f_dragforce[2] f_dragforce[3]\n"
        'dump_modify d sort id format "%d' + " %.17g" * 12 + '"\n')


def continued(first, name, nprocs, gas_cut=None):
    c = os.path.join(work, name)
    shutil.copytree(first, c, ignore=shutil.ignore_patterns("log.*", "postProcessing"))
    cdict = open(f"{c}/system/controlDict").read()
    cdict = cdict.replace("startFrom startTime", "startFrom latestTime").replace(f"endTime {T1}", f"endTime {T2!r}")
    open(f"{c}/system/controlDict", "w").write(cdict)
    ck.write(f"{c}/in.liggghts", dem.replace("${procs}", "processors 2 1 1\n" if nprocs > 1 else "") + DUMP)
    cmd = [ck.build_bin("cfdDemFoam")]
    if nprocs > 1:
        if gas_cut == "y":
            body = "method simple;\ncoeffs { n (1 2 1); }\n"
        else:
            # across the flow at z = 8 mm, through the bed (simple (1 1 2) would cut above it):
            # the cells below on rank 0, those above on rank 1
            owner = [0 if k < 2 else 1 for k in range(10) for j in range(2) for i in range(4)]
            ck.foam(f"{c}/constant/cellDecomposition", "labelList",
                    "%d\n(\n%s\n)\n" % (len(owner), "\n".join(map(str, owner))))
            body = 'method manual;\ncoeffs { dataFile "cellDecomposition"; }\n'
        ck.foam(f"{c}/system/decomposeParDict", "dictionary", f"numberOfSubdomains {nprocs};\n" + body)
        ck.run(["decomposePar", "-time", f"{T1:g}", "-force"], c, "log.decomposePar")
        cmd = ["mpirun", "-np", str(nprocs), "--oversubscribe"] + cmd + ["-parallel"]
    ck.run(cmd, c, "log.cfdDemFoam")
    if nprocs > 1:
        ck.run(["reconstructPar", "-latestTime"], c, "log.reconstructPar")
    return c


def snapshots(case):
    out = {}
    for path in os.listdir(case):
        m = re.fullmatch(r"parts\.(\d+)\.dump", path)
        if m:
            lines = open(os.path.join(case, path)).read().split("ITEM: ATOMS")[1].splitlines()[1:]
            out[int(m.group(1))] = {int(w[0]): [float(x) for x in w[1:]] for w in (l.split() for l in lines) if w}
    return out


def field(path):
    """every number of a field file's internalField (scalar or vector)"""
    txt = open(path).read()
    m = re.search(r"internalField\s+nonuniform\s+List<\w+>\s*\d+\s*\((.*?)\)\s*;", txt, re.S)
    return [float(w) for w in re.findall(r"[-+]?\d[\d.eE+-]*", m.group(1))] if m else None


def compare(serial, par, tag):
    A, B = snapshots(serial), snapshots(par)
    steps = sorted(A)
    chk.true(f"{tag}: both runs dumped the {K + 1} intervals from the checkpoint on",
             steps == sorted(B) and len(steps) == K + 1, f"({len(A)} vs {len(B)})")
    worst = {"x": 0.0, "v": 0.0, "omega": 0.0, "fluid force": 0.0}
    vmax = fmax = 0.0
    for s in steps:
        a, b = A[s], B.get(s, {})
        if not chk.true(f"{tag}: step {s}: the same particles", a.keys() == b.keys(), f"({len(a)} vs {len(b)})"):
            continue
        for name, sl, scale in (("x", slice(0, 3), 0.001), ("v", slice(3, 6), None), ("omega", slice(6, 9), None),
                                ("fluid force", slice(9, 12), None)):
            big = scale or max(abs(p) for r in a.values() for p in r[sl])
            d = max(abs(p - q) for i in a for p, q in zip(a[i][sl], b[i][sl]))
            worst[name] = max(worst[name], d / big if big else d)
        vmax = max(vmax, max(abs(p) for r in a.values() for p in r[3:6]))
        fmax = max(fmax, max(abs(p) for r in a.values() for p in r[9:12]))
    for name, w in worst.items():
        chk.below(f"{tag} vs serial, every particle's {name}, worst of {len(steps)} intervals"
                  f" (largest difference / {'the diameter' if name == 'x' else 'largest magnitude'})", w, TOL)
    for f in ("U", "p", "voidfraction", "Ksl"):
        a, b = field(f"{serial}/{T2:g}/{f}"), field(f"{par}/{T2:g}/{f}")
        ok = a is not None and b is not None and len(a) == len(b)
        d = max(abs(p - q) for p, q in zip(a, b)) / max(max(abs(p) for p in a), 1e-300) if ok else float("inf")
        chk.below(f"{tag} vs serial, gas {f} at {T2:g} s (largest difference / largest magnitude)", d, TOL)
    chk.true(f"{tag}: the particles move (largest |v| > 0.05 m/s)", vmax > 0.05, f"({vmax:.3g} m/s)")
    chk.true(f"{tag}: the gas pushes them (largest |fluid force| > 0)", fmax > 0, f"({fmax:.3g} N)")
    ex = json.load(open(f"{par}/postProcessing/exchange.json"))["perRank"]
    chk.true(f"{tag}: both DEM ranks hold particles and both gas ranks locate particles (the bed is cut twice)",
             min(ex["demLocal"]) > 0 and min(ex["located"]) > 0, f"(DEM {ex['demLocal']}, gas {ex['located']})")


first = checkpoint("to-checkpoint", {})
serial = continued(first, "serial", 1)
compare(serial, continued(first, "np2-gas-y", 2, "y"), "np 2, gas cut in y")
compare(serial, continued(first, "np2-gas-z", 2, "z"), "np 2, gas cut in z")

first = checkpoint("to-checkpoint-smoothed", SMOOTHED)
serial = continued(first, "serial-smoothed", 1)
log = open(f"{serial}/log.cfdDemFoam").read()
chk.true("smoothed: the run smooths over 1 mm (its start-up check says so)",
         re.search(r"cfdDem check: smoothingLength 0\.001 m", log) is not None)
compare(serial, continued(first, "np2-gas-y-smoothed", 2, "y"), "np 2 smoothed, gas cut in y")
compare(serial, continued(first, "np2-gas-z-smoothed", 2, "z"), "np 2 smoothed, gas cut in z")
chk.done()
