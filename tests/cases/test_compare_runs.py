#!/usr/bin/python3
"""tools/cfddem/post/compare_runs.py on particles.csv files with hand-computed answers:
dumps every 0.02 s from 0.5 to 2.5 s, gas from 0.5 s;
  - M 0.1 before 1.2 s, 0.9 after, one dip to 0.7 at 1.4 s: mixing time 1.42 - 0.5 = 0.92 s;
  - bed height t / 10 m: mean over t >= 0.7 s = (0.7 + 2.5) / 2 / 10 = 0.16 m, its sd over those
    91 dumps 0.002 sqrt((91^2 - 1) / 12) = 0.052535 m (over all 101: 0.0583), highest 0.25 m at 2.5 s;
  - dP 600 Pa, none at the first dump: mean 600 Pa, sd 0, 0.96 W/A against 625 Pa;
  - the wet run's agglomerates at 1.0 s (7 / 3, 80 %); the dry run has none ("-");
  - a time past the run's end is "-"; a run whose M never stays above 0.8 is "not reached";
  - a CSV without a column, a missing file and a label given twice are refused, named.
"""
import json
import os
import shutil
import subprocess
import sys
import tempfile

root = os.environ.get("CFDDEM_ROOT", os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", ".."))
sys.path.insert(0, os.path.join(root, "tools"))
from cfddem.case import casekit as ck  # noqa: E402

TOOL = os.path.join(root, "tools", "cfddem", "post", "compare_runs.py")
chk = ck.Checks()
work = tempfile.mkdtemp(prefix="cfddem-compare-runs-", dir=os.environ.get("CFDDEM_WORK"))


def write(name, wet, mixes=True, drop=None):
    cols = ["t", "lacey", "bed_height", "dp_bed", "mean_ke"] + (
        ["agglomerates", "agglomerates_10", "largest_agglomerate_share"] if wet else [])
    cols = [c for c in cols if c != drop]
    lines = [",".join(cols)]
    for i in range(101):
        t = 0.5 + 0.02 * i
        m = 0.1 if (t < 1.2 - 1e-9 or not mixes) else (0.7 if abs(t - 1.4) < 1e-9 else 0.9)
        row = {"t": t, "lacey": m, "bed_height": t / 10, "dp_bed": "nan" if i == 0 else 600.0,
               "mean_ke": 1e-8, "agglomerates": 7 if abs(t - 1.0) < 1e-9 else 2,
               "agglomerates_10": 3 if abs(t - 1.0) < 1e-9 else 1, "largest_agglomerate_share": 0.8}
        lines.append(",".join(str(row[c]) for c in cols))
    path = os.path.join(work, name + ".csv")
    open(path, "w").write("\n".join(lines) + "\n")
    return path


def run(*args):
    return subprocess.run([sys.executable, TOOL, *args], capture_output=True, text=True)


dry, wet, still = write("dry", False), write("wet", True), write("still", True, mixes=False)
out = os.path.join(work, "c.json")
r = run("--run", "dry", dry, "--run", "wet", wet, "--run", "still", still, "--times", "1.0", "2.6",
        "--weight-per-area", "625", "--json", out)
print(r.stdout, r.stderr)
chk.true("exits 0 and writes its JSON", r.returncode == 0 and os.path.exists(out), f"(exit {r.returncode})")
if os.path.exists(out):
    f = json.load(open(out))["runs"]
    d, w, s = f["dry"], f["wet"], f["still"]
    chk.rel("mixing time (dip at 1.4 s)", d["mixing_time_s"], 0.92, 1e-9)
    chk.true("never above 0.8: no mixing time", s["mixing_time_s"] is None)
    chk.rel("mean bed height over t >= 0.7 s", d["bed_height_mean_m"], 0.16, 1e-9)
    chk.rel("bed height sd over t >= 0.7 s", d["bed_height_sd_m"], 0.002 * ((91 ** 2 - 1) / 12) ** 0.5, 1e-9)
    chk.rel("highest bed", d["highest_bed_m"], 0.25, 1e-12)
    chk.rel("highest bed at", d["highest_bed_at_s"], 2.5, 1e-12)
    chk.rel("mean dP (the first dump has none)", d["dp_bed_mean_Pa"], 600.0, 1e-12)
    chk.below("dP sd", d["dp_bed_sd_Pa"], 1e-9)
    chk.true("M at 1.0 s", abs(d["lacey"]["1"] - 0.1) < 1e-12, f"({d['lacey']['1']})")
    chk.true("M past the end: null", d["lacey"]["2.6"] is None)
    chk.true("wet agglomerates at 1.0 s: 7 / 3, 80 %", w["agglomerates"]["1"] == [7, 3, 0.8], f"({w['agglomerates']['1']})")
    chk.true("dry agglomerates: null", d["agglomerates"]["1"] == [None, None, None])
lines = r.stdout.splitlines()
chk.true("table: one column per run", len(lines) > 2 and lines[0] == "| figure | dry | wet | still |")
chk.true("table: 0.92 s, not reached, 0.960 W/A, the dry run's agglomerates '-'",
         "| 0.92 s | 0.92 s | not reached |" in r.stdout and "600.0 Pa (0), 0.960 W/A" in r.stdout
         and "| -, - |" in r.stdout and "7 / 3 (80.0 %), -" in r.stdout)

bad = write("nolacey", False, drop="lacey")
r = run("--run", "x", bad)
chk.true("a CSV without the lacey column: refused, naming the file and the column",
         r.returncode != 0 and bad in r.stderr and "'lacey'" in r.stderr, f"({r.stderr.strip()})")
r = run("--run", "x", os.path.join(work, "none"))
chk.true("a missing run: refused, naming it", r.returncode != 0 and "none" in r.stderr and "no such file" in r.stderr,
         f"({r.stderr.strip()})")
r = run("--run", "a", dry, "--run", "a", wet)
chk.true("a label given twice: refused", r.returncode != 0 and "twice" in r.stderr, f"({r.stderr.strip()})")
if not chk.failed:
    shutil.rmtree(work, ignore_errors=True)
chk.done()
