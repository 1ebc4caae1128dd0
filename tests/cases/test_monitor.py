"""The run monitor on synthetic LIGGGHTS dumps: each dump becomes one CSV row with the
right time, particle count, Lacey index (segregated -> 0, random -> ~1), bed height and
kinetic energy (hand values), and a half-written last dump is not read."""
import csv
import os
import shutil
import subprocess
import sys
import numpy as np

root = os.environ.get("CFDDEM_ROOT", "../..")
work = os.environ.get("CFDDEM_TEST_WORK", ".")
case = os.path.join(work, "monitor_case")
post = os.path.join(case, "DEM", "post")
os.makedirs(post, exist_ok=True)
for f in os.listdir(post):
    os.remove(os.path.join(post, f))

rng = np.random.default_rng(7)
N = 6000
Lx, Ly, H = 0.064, 0.008, 0.040
xyz = rng.uniform([0, 0, 0], [Lx, Ly, H], size=(N, 3))
v = np.zeros((N, 3)); v[:, 2] = 0.2                       # every particle at 0.2 m/s
r = np.full(N, 0.0005)


def write_dump(step, types, path, truncate=False):
    with open(path, "w") as f:
        f.write("ITEM: TIMESTEP\n%d\nITEM: NUMBER OF ATOMS\n%d\nITEM: BOX BOUNDS ff ff ff\n" % (step, N))
        f.write("0 %g\n0 %g\n0 0.8\nITEM: ATOMS id type x y z vx vy vz radius\n" % (Lx, Ly))
        rows = N // 2 if truncate else N
        for i in range(rows):
            f.write("%d %d %.9g %.9g %.9g %g %g %g %g\n" % (i + 1, types[i], *xyz[i], *v[i], r[i]))


seg = np.where(xyz[:, 2] < 0.024, 1, 2)                  # interface on a block boundary
mix = np.where(rng.random(N) < 0.5, 1, 2)
write_dump(0, seg, os.path.join(post, "dump0.liggghts"))
write_dump(50000, mix, os.path.join(post, "dump50000.liggghts"))
write_dump(100000, mix, os.path.join(post, "dump100000.liggghts"), truncate=True)

# the solver's inlet pressure (kinematic, OpenFOAM time from 0 = the end of settling at 0.5 s):
# 400 m2/s2 before 0.03 s, 520 after; dP_bed = rho p - rho g (gas column 0.1 m)
pdir = os.path.join(case, "postProcessing", "inletPressure", "0")
os.makedirs(pdir, exist_ok=True)
with open(os.path.join(pdir, "surfaceFieldValue.dat"), "w") as f:
    f.write("# Time  areaAverage(p)\n")
    for k in range(1, 101):
        t = k * 1e-3
        f.write("%g %g\n" % (t, 400.0 if t < 0.03 - 1e-12 else 520.0))

cmd = [sys.executable, os.path.join(root, "tools", "cfddem", "post", "monitor.py"), case,
       "--t-start", "0.5", "--t-end", "0.6", "--block", "0.008", "0.008", "0.008",
       "--box", "0", str(Lx), "0", str(Ly), "0", "0.04",
       "--t-gas", "0.5", "--rho-gas", "1.2", "--gas-column", "0.1"]
p = subprocess.run(cmd, capture_output=True, text=True)
print(p.stdout, p.stderr)
failures = []
if p.returncode == 0:
    failures.append("a half-written dump must be an error when the run has ended")
# now without the truncated file; with the particle VTK files LIGGGHTS writes beside the dumps
os.remove(os.path.join(post, "dump100000.liggghts"))
for step in (0, 50000):
    open(os.path.join(post, "particles_%d.vtk" % step), "w").write("# vtk DataFile Version 2.0\n")
p = subprocess.run(cmd, capture_output=True, text=True)
print(p.stdout, p.stderr)
rows = list(csv.DictReader(open(os.path.join(case, "postProcessing", "particles.csv"))))


def check(name, ok, detail):
    print("%-4s %s: %s" % ("ok" if ok else "FAIL", name, detail))
    if not ok:
        failures.append(name)


m = 6.5449847e-07 * 2500 / 1000 * 1000  # rho * 4/3 pi r^3 = 2500 * 5.2359878e-10 kg
check("exit status", p.returncode == 0, p.returncode)
check("one row per complete dump", len(rows) == 2, len(rows))
if len(rows) == 2:
    check("time of dump 0", abs(float(rows[0]["t"]) - 0.5) < 1e-12, rows[0]["t"])
    check("time of dump 50000 (dt 1e-6)", abs(float(rows[1]["t"]) - 0.55) < 1e-12, rows[1]["t"])
    check("particles", int(rows[0]["particles"]) == N, rows[0]["particles"])
    check("Lacey segregated = 0", abs(float(rows[0]["lacey"])) < 1e-9, rows[0]["lacey"])
    check("Lacey random ~ 1", abs(float(rows[1]["lacey"]) - 1) < 0.02, rows[1]["lacey"])
    # interval (0.5, 0.55]: samples 0.501..0.550 -> 29 at 400, 21 at 520
    dp_ref = 1.2 * (29 * 400.0 + 21 * 520.0) / 50 - 1.2 * 9.81 * 0.1
    check("dP joined as the interval mean (hand value %.3f Pa)" % dp_ref,
          abs(float(rows[1]["dp_bed"]) - dp_ref) < 1e-3, rows[1]["dp_bed"])
    ke = 0.5 * 2500 * 4 / 3 * np.pi * 0.0005 ** 3 * 0.2 ** 2
    check("mean kinetic energy (hand value %.4e J)" % ke,
          abs(float(rows[0]["mean_ke"]) / ke - 1) < 1e-5, rows[0]["mean_ke"])
    h = np.percentile(xyz[:, 2], 99) + 0.0005
    check("bed height (99th percentile + R = %.5f m)" % h,
          abs(float(rows[0]["bed_height"]) - h) < 1e-6, rows[0]["bed_height"])
# a dump at 0.15 + 25000 x 2e-6 = 0.19999999999999998 s and the pressure sample of the same
# instant (gas time 0.05 + 0.15 = 0.2): the sample is the dump's interval's, not the next one's
sys.path.insert(0, os.path.join(root, "tools"))
from cfddem.post.monitor import interval_mean  # noqa: E402
t_dump = 0.15 + 25000 * 2e-6
samples = [(0.195, 3.0), (0.05 + 0.15, 1.0), (0.205, 5.0)]
got = (interval_mean(samples, 0.19, t_dump), interval_mean(samples, t_dump, 0.21))
check("a sample at a dump's instant joins that dump's interval: (3 + 1) / 2 and 5 (by hand)", got == (2.0, 5.0), got)
# the VTK files as one ParaView time series on the gas time (t - 0.5 s): ParaView's
# file-series JSON (a .pvd names XML datasets only)
import json  # noqa: E402
series_path = os.path.join(post, "particles.vtk.series")
series = json.load(open(series_path)) if os.path.exists(series_path) else {}
check("particles.vtk.series: the VTK files at gas times 0 and 0.05 s",
      series.get("file-series-version") == "1.0"
      and [(f["name"], f["time"]) for f in series.get("files", [])] == [("particles_0.vtk", 0.0), ("particles_50000.vtk", 0.05)],
      series)
# a continued run's monitor (--resume-step) keeps the rows up to the checkpoint: read back
# from particles.csv at 6 digits, their times must still join the same pressure samples as
# the uninterrupted run's (settling 0.1 s, DEM dt 2e-6 s: the dump at 0.1 + 2500 dt and the
# sample at gas time 0.005 are both 0.10500000000000001, the CSV holds 0.105)
cont = os.path.join(work, "monitor_continued")
cpost = os.path.join(cont, "DEM", "post")
os.makedirs(cpost, exist_ok=True)
for f in os.listdir(cpost):
    os.remove(os.path.join(cpost, f))
for step in (0, 2500, 5000):
    write_dump(step, mix, os.path.join(cpost, "dump%d.liggghts" % step))
cdir = os.path.join(cont, "postProcessing", "inletPressure", "0")
os.makedirs(cdir, exist_ok=True)
with open(os.path.join(cdir, "surfaceFieldValue.dat"), "w") as f:
    f.write("# Time  areaAverage(p)\n")
    for k in range(1, 101):
        f.write("%g %g\n" % (k * 1e-4, 400.0 if k < 50 else 900.0 if k == 50 else 520.0))
ccmd = [sys.executable, os.path.join(root, "tools", "cfddem", "post", "monitor.py"), cont,
        "--t-start", "0.1", "--dt", "2e-6", "--t-end", "0.11", "--block", "0.008", "0.008", "0.008",
        "--box", "0", str(Lx), "0", str(Ly), "0", "0.04", "--t-gas", "0.1", "--rho-gas", "1.2", "--gas-column", "0.1"]
q1 = subprocess.run(ccmd, capture_output=True, text=True)
straight = open(os.path.join(cont, "postProcessing", "particles.csv")).read()
q2 = subprocess.run(ccmd + ["--resume-step", "2500"], capture_output=True, text=True)
continued = open(os.path.join(cont, "postProcessing", "particles.csv")).read()
dp = [row.split(",")[7] for row in straight.splitlines()[1:]]
check("continued monitor: particles.csv byte for byte the uninterrupted one's (dP %s)" % dp,
      q1.returncode == 0 and q2.returncode == 0 and continued == straight and len(dp) == 3,
      "same" if continued == straight else "\n" + straight + "against\n" + continued)
# (0.1, 0.105]: samples 1..50, 49 at 400 and the one at 0.005 at 900
dp_ref = 1.2 * (49 * 400.0 + 900.0) / 50 - 1.2 * 9.81 * 0.1
check("... its dP at 0.105 holds the sample at 0.005 (hand value %.3f Pa)" % dp_ref,
      len(dp) == 3 and abs(float(dp[1]) - dp_ref) < 1e-3, dp[1] if len(dp) == 3 else dp)
# the report: mixing time rule (hand values), PNGs and summary written
sys.path.insert(0, os.path.join(root, "tools"))
from cfddem.post.report import mixing_time  # noqa: E402
check("mixing time: last crossing above 0.8", mixing_time([0, 1, 2, 3, 4], [0.1, 0.9, 0.7, 0.85, 0.9]) == 3.0,
      mixing_time([0, 1, 2, 3, 4], [0.1, 0.9, 0.7, 0.85, 0.9]))
check("mixing time: not reached when the end is below 0.8",
      mixing_time([0, 1, 2], [0.1, 0.9, 0.7]) is None, "None")
nan = float("nan")
check("mixing time: an undefined M counts as not mixed (from the sample after it)",
      mixing_time([0, 1, 2, 3, 4], [0.1, 0.9, nan, 0.85, 0.9]) == 3.0,
      mixing_time([0, 1, 2, 3, 4], [0.1, 0.9, nan, 0.85, 0.9]))
from cfddem.post.report import time_average  # noqa: E402
t_from = 0.25 + 0.1 * (0.65 - 0.25)          # 0.29000000000000004: the window of a 0.25 s settling, 0.4 s of gas
check("time average: the row at the window's start is in (t_from %r; mean of 2 and 3 = 2.5)" % t_from,
      abs(time_average([0.28, 0.29, 0.30], [1.0, 2.0, 3.0], t_from) - 2.5) < 1e-12,
      time_average([0.28, 0.29, 0.30], [1.0, 2.0, 3.0], t_from))
out = os.path.join(work, "report")
p = subprocess.run([sys.executable, os.path.join(root, "tools", "cfddem", "post", "report.py"),
                    "--run", "dry", case, "--out", out, "--t-start", "0.5", "--snapshots", "0.5", "0.55"],
                   capture_output=True, text=True)
print(p.stdout, p.stderr)
summ = json.load(open(os.path.join(out, "summary.json"))) if p.returncode == 0 else {}
check("report exit", p.returncode == 0, p.returncode)
check("report PNGs", all(os.path.getsize(os.path.join(out, f)) > 10000
                         for f in ("time-series.png", "snapshots-dry.png")), os.listdir(out))
check("a dry run's report has no bridges figure (its bridges are undefined)", "bridges.png" not in os.listdir(out),
      os.listdir(out))
check("mixing time of the synthetic run (0.05 s after the start)",
      abs(summ.get("dry", {}).get("mixing_time_s", -1) - 0.05) < 1e-9, summ.get("dry"))
# a NaN input: refused, no summary.json half written
bad = os.path.join(work, "report-nan")
p = subprocess.run([sys.executable, os.path.join(root, "tools", "cfddem", "post", "report.py"),
                    "--run", "dry", case, "--out", bad, "--t-start", "0.5", "--weight-per-area", "nan"],
                   capture_output=True, text=True)
check("report --weight-per-area nan: refused (exit 2), naming the option, no summary.json",
      p.returncode == 2 and "--weight-per-area nan" in p.stderr and not os.path.exists(os.path.join(bad, "summary.json")),
      (p.returncode, p.stderr[-200:]))
# no snapshot time near any dump (here: a DEM step 10 x too small puts every dump before it):
# refused, naming the time, and the earlier report in --out kept (it used to take the last
# dump for every time asked for, silently); a time beyond a run's dumps beside others that
# are near is left out with a note (a shorter run in a report of several)
p = subprocess.run([sys.executable, os.path.join(root, "tools", "cfddem", "post", "report.py"),
                    "--run", "dry", case, "--out", out, "--t-start", "0.5", "--dt", "1e-7", "--snapshots", "0.55"],
                   capture_output=True, text=True)
check("report --snapshots 0.55 with no dump near it: refused (exit 2), naming the time; the earlier report kept",
      p.returncode == 2 and "no particle dump near t = 0.55 s" in p.stderr
      and os.path.exists(os.path.join(out, "summary.json")) and os.path.exists(os.path.join(out, "snapshots-dry.png")),
      (p.returncode, p.stderr[-300:]))
# the dumps' times from the run's inputs.json when no option gives them: DEM step 2e-6 s, the
# settling 0.4 s at 1e-5 s (40,000 steps), so the dumps of steps 0 and 50,000 are at 0.32 and
# 0.42 s: a snapshot at 0.42 s is drawn, one at 0.55 s (the dump of step 50,000 under the
# options' old defaults) refused
case2 = os.path.join(work, "with-inputs")
shutil.rmtree(case2, ignore_errors=True)
shutil.copytree(case, case2)
json.dump({"demTimeStep": 2e-6, "settleTime": 0.4, "settleTimeStep": 1e-5}, open(os.path.join(case2, "inputs.json"), "w"))
p = subprocess.run([sys.executable, os.path.join(root, "tools", "cfddem", "post", "report.py"),
                    "--run", "dry", case2, "--out", os.path.join(work, "report-inputs"), "--snapshots", "0.42"],
                   capture_output=True, text=True)
check("report with the run's inputs.json: the dump at 0.42 s drawn", p.returncode == 0
      and os.path.exists(os.path.join(work, "report-inputs", "snapshots-dry.png")), (p.returncode, p.stderr[-300:]))
p = subprocess.run([sys.executable, os.path.join(root, "tools", "cfddem", "post", "report.py"),
                    "--run", "dry", case2, "--out", os.path.join(work, "report-inputs2"), "--snapshots", "0.55"],
                   capture_output=True, text=True)
check("... and 0.55 s refused (its dumps span 0.32-0.42 s, from the run's inputs.json)",
      p.returncode == 2 and "dumps span 0.32-0.42 s" in p.stderr and "the run's inputs.json" in p.stderr,
      (p.returncode, p.stderr[-300:]))
p = subprocess.run([sys.executable, os.path.join(root, "tools", "cfddem", "post", "report.py"),
                    "--run", "dry", case2, "--out", os.path.join(work, "report-inputs3"), "--snapshots", "0.42", "0.8"],
                   capture_output=True, text=True)
check("... and of 0.42 and 0.8 s, 0.8 left out with a note, the report written",
      p.returncode == 0 and "t = 0.8 s, left out of its snapshots" in p.stderr
      and os.path.exists(os.path.join(work, "report-inputs3", "snapshots-dry.png")), (p.returncode, p.stderr[-300:]))
print("%d failed" % len(failures))
sys.exit(1 if failures else 0)
