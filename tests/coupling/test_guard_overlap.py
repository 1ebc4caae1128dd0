"""The coupling guard stops a run whose particles overlap by more than
maxOverlapFraction of the smaller radius. Its binned search (each pair of the same
or neighbouring bins once) must find the largest overlap and name its pair exactly
as a search over all pairs does: guardOverlapCheck on dense, sparse, tall, lattice
(equal overlaps: the smallest ids) and partly deleted particle sets, and one pair
across the bin boundary in each of the 26 directions, with every overlap reported
(limit 1e-300). At the default limit 0.3 the same sets and 26 more pairs across the
bin boundaries overlapping by 0.31: an overlap is reported exactly when the largest
of all pairs exceeds 0.3, with its value and pair, and nothing when it does not."""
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
sets = re.findall(r"guardOverlapCheck \"?([\w.-]+)\"? \(limit ([0-9.eE+-]+)\): (\d+) particles, guard (.*?) ([0-9.eE+-]+) "
                  r"ids (-?\d+) (-?\d+), all pairs ([0-9.eE+-]+) ids (-?\d+) (-?\d+): (\w+)", out)
every = [s for s in sets if float(s[1]) < 1e-100]
default = [s for s in sets if float(s[1]) == 0.3]
chk.true("guardOverlapCheck reported 31 particle sets with every overlap reported", len(every) == 31,
         "" if len(every) == 31 else out[-2000:])
chk.true("and 57 at the default limit 0.3", len(default) == 57, "" if len(default) == 57 else out[-2000:])
for name, limit, n, what, v, a, b, vb, ab, bb, verdict in sets:
    if float(vb) > float(limit):
        chk.true(f"{name} ({n} particles, limit {limit}): the guard reports an overlap", what == "overlap / smaller radius",
                 f"({what})")
        chk.true(f"{name} (limit {limit}): largest overlap {v} (all pairs {vb}), pair {a}-{b} (all pairs {ab}-{bb})",
                 verdict == "same")
    else:
        chk.true(f"{name} ({n} particles, limit {limit}): largest overlap {vb} below it, nothing reported",
                 verdict == "same" and what != "overlap / smaller radius", f"(guard: {what} {v})")
above = sum(float(s[7]) > 0.3 for s in default)
chk.true(f"at the limit 0.3 some sets exceed it ({above}) and some do not ({len(default) - above})",
         0 < above < len(default))
chk.done()
