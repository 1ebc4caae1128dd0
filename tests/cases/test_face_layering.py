#!/usr/bin/python3
"""Face layering with the shipped defaults (issue 17, item 4): a short pseudo-2D bubbling
bed made from cases/quickstart as a user would (its constant/couplingProperties as shipped,
this bed in caseParameters) must show no component of the time-averaged particle-centre
density n(z) at the cell period above THRESHOLD.

The bed: 4,620 spheres of 1.2 mm, 1000 kg/m3 in a 22 x 10 mm column (150 mm tall for the
random insertion), 3 mm cells (7 x 1 x 50), 0.6 m/s, DEM dt 4e-6 s (18 steps per
collision), couplingInterval 25, settled 0.2 s, 0.5 s of gas, dumps every 5 ms; n(z) over
gas time 0.15-0.5 s (71 dumps), in bins of 1/16 cell from one cell above the inlet to 0.8
of the mean bed height (tools/cfddem/post/layering.py).

    test_face_layering.py                 the shipped defaults: amplitude < THRESHOLD
    test_face_layering.py --cell-values   the same bed with each particle's drag from its
                                          cell (caseParameters smoothingLength 0: Allrun
                                          writes particleVoidage and interpolation cell
                                          into couplingProperties): the amplitude must be ABOVE
                                          THRESHOLD (the check that the measure can fail;
                                          ctest cases_face_layering_cell_values, label long)

Measured (2026-12-25): the shipped defaults (smoothingLength one diameter, 1.2 mm; cellPoint)
amplitude 0.0135 (noise 0.0097); cell values 0.126 (noise 0.022, 5.7 x its noise); earlier, with
2.5 diameters, 0.003. THRESHOLD 0.03 is 3 x the noise of the default: the default passes by
2.2 x, cell values fail by 4.2 x. The run's own couplingProperties is checked to hold the drag
settings meant (an earlier --cell-values edited the case's couplingProperties, which Allrun
rewrites from caseParameters, and measured the smoothed drag: 0.0135). About 250 s of CPU
(cell values 150 s).
"""
import os
import re
import shutil
import subprocess
import sys
import tempfile

root = os.environ["CFDDEM_ROOT"]
sys.path.insert(0, os.path.join(root, "tools"))
from cfddem.post import layering  # noqa: E402

THRESHOLD = 0.03
CELL = 0.003                    # [m] cell height (bedSize 0.15 / 50)
PARAMETERS = {
    "nParticles": "4620", "particleDiameter": "0.0012", "particleDensity": "1000",
    "bedSize": "(0.022 0.01 0.15)", "cells": "(7 1 50)", "gasVelocity": "0.6",
    "variants": "(dry)", "settleTime": "0.2", "gasTime": "0.5", "demTimeStep": "4e-6",
    "couplingInterval": "25", "writeInterval": "0.5", "dumpInterval": "0.005",
    "vtkInterval": "0.5", "laceyBlock": "(0.0025 0.01 0.0025)",
}
cell_values = "--cell-values" in sys.argv[1:]

work = tempfile.mkdtemp(prefix="cfddem-face-layering-", dir=os.environ.get("CFDDEM_WORK"))
case = os.path.join(work, "bed")
shutil.copytree(os.path.join(root, "cases", "quickstart"), case,
                ignore=shutil.ignore_patterns("run", "results", "settled"))
cp = os.path.join(case, "caseParameters")
s = open(cp).read()
for k, v in PARAMETERS.items():
    s, n = re.subn(r"(?m)^%s\s+[^;]*;" % k, "%s %s;" % (k, v), s)
    assert n == 1, k
if cell_values:
    # as a user would: caseParameters, from which Allrun writes couplingProperties (an edit of
    # couplingProperties itself is overwritten by Allrun)
    assert not re.search(r"(?m)^smoothingLength\s", s), "caseParameters already sets smoothingLength"
    s += "smoothingLength 0;\n"
    print("--cell-values: caseParameters smoothingLength 0 (each particle's drag from its cell)")
open(cp, "w").write(s)

env = dict(os.environ, BED_SETTLED_ROOT=os.path.join(work, "settled"))
p = subprocess.run(["./Allrun", "--only", "dry"], cwd=case, env=env, capture_output=True, text=True, timeout=1500)
print(p.stdout[-1500:], p.stderr[-1500:])
if p.returncode != 0:
    raise SystemExit(f"FAIL: the bed did not run (exit {p.returncode}), see {case}")
run = os.path.join(case, "run", "dry")
# what the run used: the run folder's couplingProperties, as Allrun wrote it
used_text = open(os.path.join(run, "constant", "couplingProperties")).read()
used = {k: (re.search(r"(?m)^%s\s+([^;]*);" % k, used_text) or [None, "(package default)"])[1].strip()
        for k in ("smoothingLength", "particleVoidage", "interpolation", "voidage")}
print("the run's couplingProperties:", used, flush=True)
want_sl = 0.0 if cell_values else float(PARAMETERS["particleDiameter"])   # one diameter by default
want_at = "cell" if cell_values else "cellPoint"
try:
    sl = float(used["smoothingLength"])
except ValueError:
    sl = None
if sl != want_sl or (used["particleVoidage"], used["interpolation"]) != (want_at, want_at):
    raise SystemExit(f"FAIL: the run's drag settings {used} are not smoothingLength {want_sl:g}, "
                     f"particleVoidage and interpolation {want_at}")
# gas time 0.15 s: DEM step 0.2/4e-6 + 0.15/4e-6
first = round(0.2 / 4e-6) + round(0.15 / 4e-6)
amp, noise, nd = layering.measure(run, CELL, first)
print(f"face layering over {nd} dumps: amplitude {amp:.4f} at the cell period {CELL * 1e3:g} mm, "
      f"noise {noise:.4f} (ratio {amp / noise:.2f}); threshold {THRESHOLD}")
# the shipped defaults must not layer; cell values must (else the measure cannot see layering)
ok = nd >= 70 and ((amp > THRESHOLD) if cell_values else (amp < THRESHOLD))
print(("PASS" if ok else "FAIL") + f"  layering amplitude {amp:.4f} {'>' if cell_values else '<'} {THRESHOLD}"
      f" over >= 70 dumps ({nd})")
if ok:
    shutil.rmtree(work, ignore_errors=True)
sys.exit(0 if ok else 1)
