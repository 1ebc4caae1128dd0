#!/usr/bin/python3
"""`cfddem sample --height` on meshes whose cells are known by index: a field holding each
cell's own index (blockMesh's order: c = ix + nx (iy + ny iz)) makes every sampled value
say which cell it came from.

  odd depth (3 cells): the row at mid-depth, iy = 1, one value per cell across the width;
  even depth (2 cells): mid-depth is the face between rows 0 and 1: the mean of the two,
                        c(ix, 0, iz) + nx / 2 (before, the values of row 1 alone);
  one cell across the width: no point on the line: exit 1, naming --line (before: a CSV of
                        no rows, exit 0)."""
import csv
import os
import subprocess
import sys

root = os.environ["CFDDEM_ROOT"]
sys.path.insert(0, os.path.join(root, "tools"))
from cfddem.case import casekit as ck   # noqa: E402

work = ck.work_dir("sample-lines")
chk = ck.Checks()
L, H = 0.012, 0.04


def indexed_case(name, n):
    case = os.path.join(work, name)
    ck.box_case(case, (0, 0, 0), (L, 0.006, H), n)
    ck.run(["blockMesh"], case, "log.blockMesh")
    ncell = n[0] * n[1] * n[2]
    ck.foam(f"{case}/0/cellIndex", "volScalarField", "dimensions [0 0 0 0 0 0 0];\n"
            f"internalField nonuniform List<scalar> {ncell}(" + " ".join(str(c) for c in range(ncell)) + ");\n"
            "boundaryField { \".*\" { type zeroGradient; } }\n")
    return case


def sample(case, z):
    p = subprocess.run([os.path.join(root, "cfddem"), "sample", case, "--height", str(z), "--fields", "cellIndex",
                        "--time", "0"], capture_output=True, text=True)
    path = os.path.join(case, "postProcessing", "lines", "0", "z%gmm.csv" % (z * 1000))
    rows = list(csv.DictReader(open(path))) if p.returncode == 0 and os.path.exists(path) else []
    return p, rows


z = 0.025                                    # in cell layer iz = 6 of 10 (4 mm cells)
for ny in (3, 2):
    n = (3, ny, 10)
    case = indexed_case("depth%d" % ny, n)
    p, rows = sample(case, z)
    iz = int(z / (H / n[2]))
    # the reference: the cells' own indices, the mean of the two rows for an even depth
    rows_y = [ny // 2] if ny % 2 else [ny // 2 - 1, ny // 2]
    ref = [sum(ix + n[0] * (iy + ny * iz) for iy in rows_y) / len(rows_y) for ix in range(n[0])]
    got = [float(r["cellIndex"]) for r in rows]
    ys = [float(r["y"]) for r in rows]
    chk.true("%d cells across the depth: exit 0, the cells %s (got %s) at y = mid-depth %g m"
             % (ny, ref, got, 0.003), p.returncode == 0 and got == ref and all(abs(y - 0.003) < 1e-12 for y in ys),
             (p.stdout + p.stderr)[-400:] if p.returncode else "")
    if ny == 2:
        chk.true("... said: the mean of the two rows", "mean of the rows" in p.stdout)
case = indexed_case("one-cell-wide", (1, 3, 10))
p, rows = sample(case, z)
chk.true("one cell across the width: exit 1, naming the one cell and --line",
         p.returncode == 1 and "crosses no cell face" in p.stderr and "--line" in p.stderr, p.stderr[-300:])
chk.done()
