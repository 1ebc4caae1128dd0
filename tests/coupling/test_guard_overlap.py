"""The coupling guard stops a run whose particles overlap by more than
maxOverlapFraction of the smaller radius. Its binned search (each pair of the same
or neighbouring bins once) must find the largest overlap and name its pair exactly
as a search over all pairs does: guardOverlapCheck on dense, sparse, tall, lattice
(equal overlaps: the smallest ids) and partly deleted particle sets, and one pair
across the bin boundary in each of the 26 directions."""
import os
import re
import sys
sys.path.insert(0, os.path.join(os.environ.get("CFDDEM_ROOT", os.path.join(os.path.dirname(__file__), "../..")), "tools"))
from cfddem.case import casekit as ck

chk = ck.Checks()
case = ck.work_dir("guard-overlap")
ck.box_case(case, (0, 0, 0), (0.02, 0.01, 0.02), (2, 1, 2))
ck.run(["blockMesh"], case, "log.blockMesh")
_, out = ck.run([ck.build_bin("guardOverlapCheck")], case, "log.guardOverlapCheck", check=False)
sets = re.findall(r"guardOverlapCheck \"?(\w+)\"?: (\d+) particles, guard (.*?) ([0-9.eE+-]+) ids (-?\d+) (-?\d+), "
                  r"all pairs ([0-9.eE+-]+) ids (-?\d+) (-?\d+): (\w+)", out)
chk.true("guardOverlapCheck reported 31 particle sets", len(sets) == 31, "" if len(sets) == 31 else out[-2000:])
for name, n, what, v, a, b, vb, ab, bb, verdict in sets:
    chk.true(f"{name} ({n} particles): the guard reports an overlap", what == "overlap / smaller radius", f"({what})")
    chk.true(f"{name}: largest overlap {v} (all pairs {vb}), pair {a}-{b} (all pairs {ab}-{bb})",
             verdict == "same" and float(vb) > 0)
chk.done()
