#!/usr/bin/python3
"""The face-layering measure (tools/cfddem/post/layering.py) on synthetic profiles and
dumps with a known answer: a density 1 + a cos(2 pi z / P) has amplitude a at period P
and (nearly) none at incommensurate periods; uniform random particle heights have an
amplitude at the noise level, and particles piled at the cell faces a clear one."""
import math
import os
import sys
import tempfile

import numpy as np

root = os.environ.get("CFDDEM_ROOT", os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", ".."))
sys.path.insert(0, os.path.join(root, "tools"))
from cfddem.post.layering import fourier_amplitude, measure  # noqa: E402

fails = 0


def check(ok, what):
    global fails
    print(("ok   " if ok else "FAIL ") + what)
    fails += not ok


P = 0.004
z = np.arange(0.004, 0.040, P / 16) + P / 32
for a, phase in ((0.1, 0.0), (0.03, 1.1)):
    n = 1 + a * np.cos(2 * math.pi * (z - 0.004) / P + phase)
    got = fourier_amplitude(z - P / 32, n, P)
    check(abs(got - a) < 1e-9 * max(a, 1), f"cosine of amplitude {a} (phase {phase}): {got:.12f}")
    off = fourier_amplitude(z - P / 32, n, 0.7 * P)
    check(off < 0.15 * a, f"... at 0.7 x the period: {off:.4f} < 0.15 x {a}")


def write_dump(path, zs, step):
    with open(path, "w") as f:
        f.write(f"ITEM: TIMESTEP\n{step}\nITEM: NUMBER OF ATOMS\n{len(zs)}\n"
                "ITEM: BOX BOUNDS ff ff ff\n0 0.032\n0 0.008\n0 0.2\n"
                "ITEM: ATOMS id type x y z vx vy vz radius\n")
        for i, zz in enumerate(zs, 1):
            f.write(f"{i} 1 0.01 0.004 {zz:.9g} 0 0 0 0.0005\n")


rng = np.random.default_rng(7)
with tempfile.TemporaryDirectory() as d:
    for name, gen in (("uniform", lambda: rng.uniform(0.0, 0.05, 20000)),
                      ("faces", lambda: np.concatenate([rng.uniform(0.0, 0.05, 16000),
                                                        P * rng.integers(1, 12, 4000) + rng.normal(0, 2e-4, 4000)]))):
        run = os.path.join(d, name)
        os.makedirs(os.path.join(run, "DEM", "post"))
        for k in range(5):
            write_dump(os.path.join(run, "DEM", "post", f"dump{k * 100:010d}.liggghts"), gen(), k * 100)
        amp, noise, nd = measure(run, P)
        print(f"[{name}] amplitude {amp:.4f}, noise {noise:.4f}, {nd} dumps")
        if name == "uniform":
            check(amp < 4 * noise and amp < 0.02, f"uniform heights: no layering (amplitude {amp:.4f}, noise {noise:.4f})")
        else:
            check(amp > 5 * noise and amp > 0.1, f"particles piled at the faces: layering {amp:.4f} >> noise {noise:.4f}")
    # the profiles' CSV, with a label holding a comma (as "smoothingLength 3 mm, cellPoint"):
    # a CSV reader must read it back as five columns and the whole label
    import csv
    import subprocess
    out = os.path.join(d, "profiles.csv")
    r = subprocess.run([sys.executable, os.path.join(root, "tools", "cfddem", "post", "layering.py"),
                        "faces, piled=" + os.path.join(d, "faces"), "--cell", str(P), "--csv", out],
                       capture_output=True, text=True)
    check(r.returncode == 0, f"layering.py --csv exits 0 ({r.returncode}: {r.stderr.strip()[-200:]})")
    rows = list(csv.reader(open(out))) if os.path.exists(out) else []
    check(len(rows) > 1 and all(len(x) == 5 for x in rows) and rows[1][0] == "faces, piled",
          f"the CSV reads back as 5 columns with the label 'faces, piled' ({len(rows)} rows, "
          f"widths {sorted(set(len(x) for x in rows))}, first label {rows[1][0] if len(rows) > 1 else None!r})")
print(f"{fails} failure(s)")
sys.exit(1 if fails else 0)
