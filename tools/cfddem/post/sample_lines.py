#!/usr/bin/python3
"""Sample a case's cell fields along lines and write one CSV per line.

usage: sample_lines.py <case> [--time T|latest] [--height Z ...] [--line NAME X0 Y0 Z0 X1 Y1 Z1 ...]
                       [--fields F ...] [--plot PNG]        (also: cfddem sample ...)

  --height Z   a horizontal line across the bed's width (x) at height Z [m], at mid-depth
               (on a face between two rows of cells: the mean of those two rows)
  --line       any straight line, named NAME
  --fields     default: solidFractionMean particleVelocityMean particleFractionMean
               (the coupling's time averages); any volScalarField/volVectorField of the time
  --time       the time folder (default: the latest holding the fields)
  --plot       a figure of every field along every line

The sampling is OpenFOAM's own (`postProcess` with a `sets` function object, one point per
cell the line crosses, the cell's value: no interpolation between cells, so the profile is
what the solver and the coupling hold).  This tool writes system/sampleLines, runs
postProcess (log: log.sampleLines) and merges its output into
postProcessing/lines/<time>/<name>.csv with the columns
    x, y, z [m], then each scalar field, each vector field as <name>_x, _y, _z.
A decomposed case must be reconstructed first (reconstructPar -time T).  Errors name the
case, the time folder and the field, and exit 1; nothing written before is touched.
"""
import argparse
import csv
import glob
import os
import re
import subprocess
import sys

sys.path.insert(0, os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__)))))  # tools/
from cfddem.case.foamdict import time_folders  # noqa: E402

DEFAULT_FIELDS = ["solidFractionMean", "particleVelocityMean", "particleFractionMean"]


def die(msg):
    print(f"sample_lines: ERROR: {msg}", file=sys.stderr)
    sys.exit(1)


def field_class(path):
    """volScalarField / volVectorField from the file's header"""
    with open(path, errors="replace") as f:
        head = f.read(2000)
    m = re.search(r"class\s+(\w+)\s*;", head)
    return m.group(1) if m else None


def mesh_bounds(case):
    path = os.path.join(case, "constant", "polyMesh", "points")
    if not os.path.isfile(path):
        die(f"{case}: no mesh (constant/polyMesh/points): run blockMesh first")
    txt = open(path, errors="replace").read()
    body = txt[txt.index("(", txt.index("}")):] if "}" in txt else txt
    pts = [tuple(float(v) for v in t.split()) for t in re.findall(r"\(([-+\deE.\s]+)\)", body)]
    if not pts:
        die(f"{path}: cannot read the points (binary? set writeFormat ascii and run blockMesh again)")
    lo = tuple(min(p[d] for p in pts) for d in range(3))
    hi = tuple(max(p[d] for p in pts) for d in range(3))
    tol = 1e-9 * max(h - l for h, l in zip(hi, lo))
    ys = sorted({round(p[1] / tol) * tol for p in pts})
    return lo, hi, ys


def mid_depth_rows(lo, hi, ys):
    """y of the cell row(s) a --height line samples: mid-depth, or, when mid-depth is a
    face between two rows of cells (an even number across the depth), the centres of those
    two rows, whose values are averaged"""
    ym = 0.5 * (lo[1] + hi[1])
    tol = 1e-6 * (hi[1] - lo[1])
    if not any(abs(y - ym) < tol for y in ys):
        return [ym]
    below = max(y for y in ys if y < ym - tol)
    above = min(y for y in ys if y > ym + tol)
    return [0.5 * (below + ym), 0.5 * (ym + above)]


def main(argv=None):
    ap = argparse.ArgumentParser(prog="cfddem sample", description=__doc__.split("\n")[0],
                                 epilog="Output: <case>/postProcessing/lines/<time>/<line>.csv (x, y, z, then the fields).")
    ap.add_argument("case", help="the OpenFOAM case (a run folder: run/<variant>)")
    ap.add_argument("--time", default="latest", help="the time folder [s] (default: the latest holding the fields)")
    ap.add_argument("--height", type=float, action="append", default=[], metavar="Z",
                    help="a line across the width at height Z [m], at mid-depth (repeatable)")
    ap.add_argument("--line", nargs=7, action="append", default=[], metavar=("NAME", "X0", "Y0", "Z0", "X1", "Y1", "Z1"),
                    help="a straight line from (X0 Y0 Z0) to (X1 Y1 Z1) [m], named NAME (repeatable)")
    ap.add_argument("--fields", nargs="+", default=DEFAULT_FIELDS,
                    help="cell fields to sample (default: %(default)s)")
    ap.add_argument("--plot", metavar="PNG", help="a figure of every field along every line")
    a = ap.parse_args(argv)

    if a.time != "latest":
        try:
            float(a.time)
        except ValueError:
            die(f"--time {a.time}: a time folder's time [s], or latest")
    for name, *c in a.line:
        for x in c:
            try:
                float(x)
            except ValueError:
                die(f"--line {name} {' '.join(c)}: '{x}' is not a coordinate [m]")
    case = os.path.abspath(a.case)
    if not os.path.isdir(os.path.join(case, "system")):
        die(f"{a.case}: not an OpenFOAM case (no system/ folder)")
    times = time_folders(case)
    if a.time == "latest":
        have = [t for t in times if all(os.path.isfile(os.path.join(case, t, f)) for f in a.fields)]
        if not have:
            hint = " (a decomposed case: reconstructPar first)" if glob.glob(os.path.join(case, "processor*")) else ""
            die(f"{case}: no time folder holds all of {', '.join(a.fields)}{hint}")
        t = have[-1]
    else:
        t = next((d for d in times if abs(float(d) - float(a.time)) <= 1e-12 * max(1.0, abs(float(a.time)))), None)
        if t is None:
            die(f"{case}: no time folder {a.time} (there are: {' '.join(times) or 'none'})")
    scalars, vectors = [], []
    for f in a.fields:
        p = os.path.join(case, t, f)
        if not os.path.isfile(p):
            die(f"{case}/{t}/{f}: no such field")
        cls = field_class(p)
        if cls == "volScalarField":
            scalars.append(f)
        elif cls == "volVectorField":
            vectors.append(f)
        else:
            die(f"{case}/{t}/{f}: class {cls}, not a volScalarField or volVectorField")

    lo, hi, ys = mesh_bounds(case)
    lines = []          # (name, [(set name, start, end), ...]: the parts averaged), y written
    for z in a.height:
        if not lo[2] <= z <= hi[2]:
            die(f"--height {z}: outside the mesh (z from {lo[2]:g} to {hi[2]:g} m)")
        name = f"z{z * 1000:g}mm"
        rows_y = mid_depth_rows(lo, hi, ys)
        parts = [(name if len(rows_y) == 1 else f"{name}_row{k}", (lo[0], y, z), (hi[0], y, z))
                 for k, y in enumerate(rows_y)]
        lines.append((name, parts, 0.5 * (lo[1] + hi[1])))
        if len(rows_y) == 2:
            print(f"sample: {name}: mid-depth is a face between two rows of cells: the mean of the rows "
                  f"at y = {rows_y[0]:g} and {rows_y[1]:g} m")
    for name, *c in a.line:
        if not re.fullmatch(r"[A-Za-z][\w.-]*", name):
            die(f"--line {name}: a name of letters, digits, '_', '.', '-'")
        lines.append((name, [(name, tuple(map(float, c[:3])), tuple(map(float, c[3:])))], None))
    if not lines:
        die("no line: give --height Z or --line NAME X0 Y0 Z0 X1 Y1 Z1")

    # the function object: one point per cell crossed (midPoint), the cell's value
    eps = 1e-9 * max(h - l for h, l in zip(hi, lo))
    sets = []
    for name, p0, p1 in [part for _, parts, _ in lines for part in parts]:
        # a line on the mesh's boundary is moved inside by a round-off length
        q0 = tuple(min(max(v, l + eps), h - eps) for v, l, h in zip(p0, lo, hi))
        q1 = tuple(min(max(v, l + eps), h - eps) for v, l, h in zip(p1, lo, hi))
        sets.append(f"        {name}\n        {{\n            type midPoint;\n            axis xyz;\n"
                    f"            start ({q0[0]!r} {q0[1]!r} {q0[2]!r});\n            end ({q1[0]!r} {q1[1]!r} {q1[2]!r});\n        }}\n")
    fields = " ".join(a.fields)
    dict_text = f"""/* written by cfddem sample (tools/cfddem/post/sample_lines.py): edit freely, it is rewritten on every call */
FoamFile {{ version 2.0; format ascii; class dictionary; object sampleLines; }}
functions
{{
    sampleLines
    {{
        type sets;
        libs ("libsampling.so");
        interpolationScheme cell;
        setFormat csv;
        fields ({fields});
        sets
        (
{''.join(sets)}        );
    }}
}}
"""
    with open(os.path.join(case, "system", "sampleLines"), "w") as f:
        f.write(dict_text)
    log = os.path.join(case, "log.sampleLines")
    with open(log, "w") as f:
        r = subprocess.run(["postProcess", "-dict", "system/sampleLines", "-time", t, "-fields", f"({fields})"],
                           cwd=case, stdout=f, stderr=subprocess.STDOUT)
    if r.returncode != 0:
        die(f"postProcess failed (exit {r.returncode}) in {case}, see {log}")

    out_dir = os.path.join(case, "postProcessing", "lines", t)
    os.makedirs(out_dir, exist_ok=True)
    raw = os.path.join(case, "postProcessing", "sampleLines", t)

    def read_part(name):
        """(columns, rows) OpenFOAM wrote along the set `name`"""
        # OpenFOAM writes <line>_<scalar fields>.csv and <line>_<vector fields>.csv (names sorted)
        cols, rows, seen = ["x", "y", "z"], None, set()
        for path in sorted(glob.glob(os.path.join(raw, f"{glob.escape(name)}_*.csv"))):
            with open(path) as f:
                data = list(csv.reader(f))
            head, body = data[0], data[1:]
            names = [re.sub(r"_[012]$", "", h) for h in head[3:]]
            if not set(names) <= set(a.fields) or not names:
                continue                        # another line's file (a longer name)
            if rows is None:
                rows = [r[:3] for r in body]
            elif len(body) != len(rows):
                die(f"{path}: {len(body)} points, the other fields {len(rows)}")
            for k, r in enumerate(body):
                rows[k] += r[3:]
            for h, base in zip(head[3:], names):
                cols.append(f"{base}_{'xyz'[int(h[-1])]}" if base in vectors else h)
                seen.add(base)
        if rows is None or seen != set(a.fields):
            die(f"postProcess wrote no {', '.join(sorted(set(a.fields) - seen))} along {name} in {raw} (the line misses the mesh?), see {log}")
        if not rows:
            die(f"{name}: the line crosses no cell face, so OpenFOAM's midPoint sampling has no point on it "
                f"(a line inside one cell: the mesh has one cell across it?); sample along another direction "
                f"with --line")
        return cols, rows

    written = []
    for name, parts, y_mid in lines:
        cols, rows = read_part(parts[0][0])
        if len(parts) == 2:
            cols2, rows2 = read_part(parts[1][0])
            if cols2 != cols or len(rows2) != len(rows) or any(abs(float(r[d]) - float(q[d])) > eps
                                                               for r, q in zip(rows, rows2) for d in (0, 2)):
                die(f"{name}: the two cell rows either side of mid-depth were sampled at different points, see {log}")
            rows = [[r[0], repr(y_mid), r[2]] + [repr(0.5 * (float(u) + float(v))) for u, v in zip(r[3:], q[3:])]
                    for r, q in zip(rows, rows2)]
        dst = os.path.join(out_dir, f"{name}.csv")
        with open(dst, "w", newline="") as f:
            w = csv.writer(f)
            w.writerow(cols)
            w.writerows(rows)
        written.append((name, dst, cols, rows))
        print(f"sample: {name}: {len(rows)} cells -> {os.path.relpath(dst, os.getcwd())}")

    if a.plot:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
        qty = [c for c in written[0][2][3:]]
        fig, axs = plt.subplots(len(qty), 1, figsize=(6, 2.2 * len(qty)), sharex=True, squeeze=False)
        for name, _, cols, rows in written:
            p0 = [float(v) for v in rows[0][:3]]
            s = [sum((float(r[d]) - p0[d]) ** 2 for d in range(3)) ** 0.5 * 1000 for r in rows]
            for ax, q in zip(axs[:, 0], qty):
                ax.plot(s, [float(r[cols.index(q)]) for r in rows], marker=".", label=name)
                ax.set_ylabel(q, fontsize=8)
        axs[-1, 0].set_xlabel("distance along the line [mm]")
        axs[0, 0].legend(fontsize=8)
        axs[0, 0].set_title(f"{os.path.basename(case)}, t = {t} s")
        fig.tight_layout()
        fig.savefig(a.plot, dpi=110)
        print(f"sample: figure {a.plot}")


if __name__ == "__main__":
    main()
