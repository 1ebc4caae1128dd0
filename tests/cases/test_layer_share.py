"""layer_share.py against hand counts on a small written dump: five particles, three of them
below 5 mm (two of the lower layer, type 1, and one of the upper, type 2), and the refusals."""
import json
import os
import shutil
import subprocess
import sys
import tempfile

ROOT = os.environ["CFDDEM_ROOT"]
tool = os.path.join(ROOT, "tools", "cfddem", "post", "layer_share.py")
failures = []


def check(name, ok, got):
    print("%-4s %s: %s" % ("ok" if ok else "FAIL", name, got))
    if not ok:
        failures.append(name)


work = tempfile.mkdtemp(prefix="layer-share-")
dump = os.path.join(work, "dump0000001000.liggghts")
with open(dump, "w") as f:
    f.write("ITEM: TIMESTEP\n1000\nITEM: NUMBER OF ATOMS\n5\nITEM: BOX BOUNDS ff ff ff\n0 0.01\n0 0.01\n0 0.1\n"
            "ITEM: ATOMS id type x y z vx vy vz radius \n"
            "1 1 0.005 0.005 0.001 0 0 0 0.0005\n"
            "2 1 0.005 0.005 0.0049 0 0 0 0.0005\n"
            "3 2 0.005 0.005 0.003 0 0 0 0.0005\n"
            "4 1 0.005 0.005 0.0051 0 0 0 0.0005\n"
            "5 2 0.005 0.005 0.050 0 0 0 0.0005\n")
out = os.path.join(work, "share.json")
p = subprocess.run([sys.executable, tool, dump, "--json", out], capture_output=True, text=True)
rows = json.load(open(out)) if p.returncode == 0 else []
r = rows[0] if rows else {}
check("below 5 mm: 3 particles (the one at 5.1 mm not)", r.get("particles_below") == 3, r)
check("their lower-layer share 2/3", abs(r.get("lower_layer_share_below", -1) - 2 / 3) < 1e-12, r)
check("the bed's lower-layer share 3/5", abs(r.get("lower_layer_share_bed", -1) - 0.6) < 1e-12, r)
p = subprocess.run([sys.executable, tool, dump, "--below", "0.0011"], capture_output=True, text=True)
check("--below 1.1 mm: one particle, all of the lower layer", "1 particles below 1.1 mm, 100.0 %" in p.stdout, p.stdout)
p = subprocess.run([sys.executable, tool, os.path.join(work, "missing.liggghts")], capture_output=True, text=True)
check("a missing dump: refused (exit 2), naming it", p.returncode == 2 and "missing.liggghts: no such dump" in p.stderr,
      (p.returncode, p.stderr[-200:]))
p = subprocess.run([sys.executable, tool, dump, "--below", "-1"], capture_output=True, text=True)
check("--below -1: refused (exit 2)", p.returncode == 2 and "--below -1" in p.stderr, (p.returncode, p.stderr[-200:]))
shutil.rmtree(work)
print("%d failed" % len(failures))
sys.exit(1 if failures else 0)
