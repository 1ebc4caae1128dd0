#!/usr/bin/python3
"""The speed-versus-error benchmark (tests/benchmarks/speed_vs_error.py, `./cfddem bench
speed-vs-error`) end to end on a short run: a copy of the quickstart (settled 0.05 s), the
reference (DEM dt 1e-6 s) and dt 5e-6 s for 0.04 s of gas, dumps every 5 ms.

The benchmark read its case's parameters from the Allrun's shell lines; when the cases moved
them to caseParameters it stopped working (a float('0.4;') crash) and nothing noticed. Here:
  - it exits 0 and writes its CSV and figure into --out, nothing into the repository;
  - both rows ok, with positive CPU times; the reference's own errors 0;
  - dt 5e-6 s is cheaper than the reference (5 x fewer DEM steps: speed-up > 2) and, over
    this short window, within the benchmark's budget (5 % in dP and height, 0.05 in M);
  - the settings and the case's bed are those of caseParameters (4,000 particles: the dP of
    both rows is of the quickstart's bed, W/A = 200.5 Pa, within the start-up range 0.5-3 W/A).
"""
import csv
import os
import re
import subprocess
import sys

root = os.environ.get("CFDDEM_ROOT", os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", ".."))
sys.path.insert(0, os.path.join(root, "tools"))
from cfddem.case import casekit as ck  # noqa: E402

chk = ck.Checks()
work = ck.work_dir("speed-vs-error-smoke")
case = os.path.join(work, "quickstart")
subprocess.run(["cp", "-r", os.path.join(root, "cases", "quickstart"), case], check=True)
for d in ("run", "results", "settled"):
    subprocess.run(["rm", "-rf", os.path.join(case, d)])
cp = os.path.join(case, "caseParameters")
text, n = re.subn(r"(?m)^settleTime\s+[^;]+;", "settleTime          0.05;", open(cp).read())
assert n == 1, "caseParameters: no settleTime entry"
open(cp, "w").write(text)

out = os.path.join(work, "out")
committed = os.path.join(root, "tests", "benchmarks", "results", "speed-vs-error.csv")
before = open(committed, "rb").read() if os.path.exists(committed) else None
r = subprocess.run([sys.executable, os.path.join(root, "tests", "benchmarks", "speed_vs_error.py"),
                    "--case", case, "--only", "ref,dt5e-6", "--tgas", "0.04", "--dump-interval", "0.005",
                    "--work", os.path.join(work, "runs"), "--out", out],
                   capture_output=True, text=True, timeout=900)
print(r.stdout[-2000:], r.stderr[-2000:])
chk.true("speed_vs_error.py exits 0", r.returncode == 0, f"(exit {r.returncode})")
path = os.path.join(out, "speed-vs-error.csv")
chk.true("its CSV and figure are in --out", os.path.exists(path) and os.path.exists(os.path.join(out, "speed-vs-error.png")))
rows = {row["setting"]: row for row in csv.DictReader(open(path))} if os.path.exists(path) else {}
chk.true("two rows, ref and dt5e-6, both ok", set(rows) == {"ref", "dt5e-6"} and
         all(row["status"] == "ok" for row in rows.values()), f"({ {k: v['status'] for k, v in rows.items()} })")
if set(rows) == {"ref", "dt5e-6"}:
    ref, fast = rows["ref"], rows["dt5e-6"]
    chk.true("CPU times positive", float(ref["cpu_s_per_sim_s"]) > 0 and float(fast["cpu_s_per_sim_s"]) > 0,
             f"({ref['cpu_s_per_sim_s']}, {fast['cpu_s_per_sim_s']} s per simulated s)")
    chk.true("the reference's errors are 0", float(ref["dp_err"]) == 0 and float(ref["height_err"]) == 0
             and float(ref["lacey_max_abs_diff"]) == 0)
    chk.true("the settings' steps: dt 1e-6 s x 100 and 5e-6 s x 20 (CFD step 1e-4 s both)",
             (float(ref["dem_dt"]), int(ref["coupling_interval"]), float(fast["dem_dt"]), int(fast["coupling_interval"]))
             == (1e-6, 100, 5e-6, 20))
    chk.true("dt 5e-6 s is more than 2 x cheaper than the reference (5 x fewer DEM steps)",
             float(fast["speedup_vs_ref"]) > 2, f"({fast['speedup_vs_ref']} x)")
    chk.true("dt 5e-6 s within the budget over this window", fast["within_budget"] == "True",
             f"(dP {fast['dp_err']}, height {fast['height_err']}, M {fast['lacey_max_abs_diff']})")
    wa = 200.5      # the quickstart's buoyant bed weight per base area [Pa]
    chk.true("the quickstart's bed: both dP within 0.5-3 W/A (the start-up)",
             all(0.5 * wa < float(row["dp_mean_Pa"]) < 3 * wa for row in rows.values()),
             f"({ref['dp_mean_Pa']}, {fast['dp_mean_Pa']} Pa)")
chk.true("the repository's speed-vs-error.csv untouched",
         (open(committed, "rb").read() if os.path.exists(committed) else None) == before)
chk.done()
