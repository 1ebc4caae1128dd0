#!/usr/bin/python3
"""Realisations of the --np2 comparison on one settled bed: how far apart two runs of the
same bed, serial or np 2, come out over the compared window.

After `./Allrun --np2` (B-np1: serial, B-np2: np 2), each of REALISATIONS below copies
both cases and sets one particle's velocity component from 0 (the settled bed is at rest)
to 1e-9 m/s at the start (LIGGGHTS `set atom`), a perturbation far below anything
measured; the chaotic bed then follows another history.  The runs are deterministic (the
same input gives the same numbers to every digit), so these copies are the only way to see
a run's scatter.  Serial copies run two
at a time, np 2 copies alone.

usage: realisations.py [--evaluate]   (--evaluate: the copies already run, only the table)
Writes np2-same-bed.csv (per run: mean dP and bed height over the window of check.py,
their batch-mean standard errors, the whole-bed bursts) and np2-same-bed.png."""
import csv
import math
import os
import shutil
import statistics
import subprocess
import sys
here = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(os.environ.get("CFDDEM_ROOT") or os.path.join(here, "..", ".."), "tools"))
from cfddem.case import casekit as ck

REALISATIONS = [(500, "vx"), (700, "vy"), (100, "vx"), (900, "vy")]   # (atom id, component)
BURST = 0.019       # [m] a whole-bed burst: the highest particle above 19 mm (between bursts: 15-18 mm)
evaluate_only = "--evaluate" in sys.argv


def copy(base, r):
    atom, comp = REALISATIONS[r - 1]
    case = os.path.join(here, f"{base}-r{r}")
    if not evaluate_only:
        shutil.rmtree(case, ignore_errors=True)
        os.makedirs(os.path.join(case, "DEM"))
        for d in ("0", "constant", "system"):
            shutil.copytree(os.path.join(here, base, d), os.path.join(case, d))
        for f in ("reference.txt", "DEM/settled.dump"):
            shutil.copy(os.path.join(here, base, f), os.path.join(case, f))
        script = open(os.path.join(here, base, "DEM", "in.liggghts")).read()
        marker = "read_restart ../DEM/settled.restart\"\n"
        if marker not in script:
            raise SystemExit(f"{base}/DEM/in.liggghts: no '{marker.strip()}' line to perturb after")
        script = script.replace(marker, marker + f"set atom {atom} {comp} 1e-9\n", 1)
        ck.write(os.path.join(case, "DEM", "in.liggghts"), script)
    return case


def run(case, nprocs):
    ck.run(["blockMesh"], case, "log.blockMesh")
    cmd = ["cfdDemFoam"]
    if nprocs > 1:
        ck.run(["decomposePar", "-force"], case, "log.decomposePar")
        cmd = ["mpirun", "-np", str(nprocs), "--oversubscribe"] + cmd + ["-parallel"]
    return subprocess.Popen(cmd, cwd=case, stdout=open(os.path.join(case, "log.cfdDemFoam"), "w"),
                            stderr=subprocess.STDOUT)


def wait(procs):
    for case, p in procs:
        if p.wait() != 0:
            raise SystemExit(f"{case}: cfdDemFoam failed, see {case}/log.cfdDemFoam")


for base in ("B-np1", "B-np2"):
    if not os.path.isfile(os.path.join(here, base, "log.cfdDemFoam")):
        raise SystemExit(f"{base}/ has not run: ./Allrun --np2 first")
if evaluate_only:
    missing = [f"{b}-r{r}" for b in ("B-np1", "B-np2") for r in range(1, len(REALISATIONS) + 1)
               if not os.path.isfile(os.path.join(here, f"{b}-r{r}", "log.cfdDemFoam"))]
    if missing:
        raise SystemExit(f"--evaluate: {', '.join(missing)} not run: realisations.py without --evaluate first")
elif not shutil.which("cfdDemFoam"):
    raise SystemExit("cfdDemFoam is not on PATH: source <package>/etc/cfddem.sh first")
serial = [copy("B-np1", r) for r in range(1, len(REALISATIONS) + 1)]
par = [copy("B-np2", r) for r in range(1, len(REALISATIONS) + 1)]
if not evaluate_only:
    for k in range(0, len(serial), 2):
        print("running", ", ".join(os.path.basename(c) for c in serial[k:k + 2]), flush=True)
        wait([(c, run(c, 1)) for c in serial[k:k + 2]])
    for c in par:
        print("running", os.path.basename(c), flush=True)
        wait([(c, run(c, 2))])


def highest(case):
    """{t: the highest particle's z} from the monitor's thermo lines in log.liggghts
    (every 10000 DEM steps: step atoms ke zmean zmax)"""
    time = ck.bed_step_time(ck.bed_reference(case))
    out = {}
    for line in open(os.path.join(case, "log.liggghts")):
        w = line.split()
        if len(w) == 5 and w[0].isdigit() and w[1].isdigit():
            out[time(int(w[0]))] = float(w[4])
    return out


rows = []
for name in ["B-np1"] + [os.path.basename(c) for c in serial] + ["B-np2"] + [os.path.basename(c) for c in par]:
    case = os.path.join(here, name)
    t, dp_t, z_t, levels = ck.bed_series(case)
    (U, d, skip), = levels
    dp, se_dp, nb = ck.batch_means(t, dp_t, skip, d)
    z, se_z, _ = ck.batch_means(t, z_t, skip, d)
    # bursts: 0.5 s windows of the compared window whose highest particle is above BURST
    top = highest(case)
    windows = {math.floor(2 * ti) for ti, zt in top.items() if skip < ti < d - 1e-9 and zt > BURST}
    r = name.rsplit("-r", 1)[1] if "-r" in name else "0"
    rows.append(dict(run=name, ranks=2 if name.startswith("B-np2") else 1, realisation=r,
                     perturbation="none" if r == "0" else "atom %d %s set from 0 to 1e-9 m/s" % REALISATIONS[int(r) - 1],
                     window_from_s=skip, window_to_s=d,
                     dp_Pa=round(dp, 4), dp_se_Pa=round(se_dp, 4), height_mm=round(z * 1e3, 4),
                     height_se_mm=round(se_z * 1e3, 4), burst_windows_of_0p5s=len(windows)))
    print(rows[-1])
with open(os.path.join(here, "np2-same-bed.csv"), "w", newline="") as f:
    w = csv.DictWriter(f, list(rows[0]))
    w.writeheader()
    w.writerows(rows)


stats = {}
for ranks in (1, 2):
    h = [r["height_mm"] for r in rows if r["ranks"] == ranks]
    m, sd = statistics.mean(h), statistics.stdev(h)
    stats[ranks] = (m, sd, len(h))
    se = sum(r["height_se_mm"] for r in rows if r["ranks"] == ranks) / len(h)
    print(f"{'serial' if ranks == 1 else 'np 2  '}: {len(h)} runs, mean bed height {m:.3f} mm, standard deviation"
          f" between runs {sd:.3f} mm (mean batch-mean standard error of a run {se:.3f} mm)")
# no parallel bias: the np 2 runs' mean height within 2.5 standard errors of the serial runs'
(m1, sd1, n1), (m2, sd2, n2) = stats[1], stats[2]
se_diff = math.hypot(sd1 / math.sqrt(n1), sd2 / math.sqrt(n2))
chk = ck.Checks()
chk.below(f"mean bed height, np 2 runs against serial runs: |difference of the means| / its standard error"
          f" ({(m2 - m1) / m1 * 100:+.2f} %)", abs(m2 - m1) / se_diff, 2.5)
print(f"two runs differ by {math.hypot(sd1, sd2) / m1 * 100:.2f} % (one standard deviation) in the mean bed height;"
      " check.py --np2 compares one pair with 2 %")
try:
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
except ImportError as e:
    print("no plot:", e)
    chk.done()
    sys.exit(0)
fig, ax = plt.subplots(figsize=(7, 3.6))
for k, r in enumerate(rows):
    colour = "tab:blue" if r["ranks"] == 1 else "tab:orange"
    ax.errorbar(k, r["height_mm"], yerr=r["height_se_mm"], fmt="o", color=colour, capsize=3,
                mfc="white" if r["realisation"] != "0" else colour)
    ax.annotate(str(r["burst_windows_of_0p5s"]), (k, r["height_mm"]), textcoords="offset points", xytext=(6, -3),
                fontsize=7)
ax.set_xticks(range(len(rows)))
ax.set_xticklabels([("serial" if r["ranks"] == 1 else "np 2") + f" r{r['realisation']}" for r in rows],
                   rotation=45, fontsize=7)
ax.set_ylabel("mean bed height [mm]")
ax.set_title("one settled bed, runs perturbed by 1e-9 m/s (open); bars: batch-mean standard error;\n"
             "numbers: 0.5 s windows with a whole-bed burst", fontsize=8)
fig.tight_layout()
fig.savefig(os.path.join(here, "np2-same-bed.png"), dpi=110)
print("wrote np2-same-bed.csv, np2-same-bed.png")
chk.done()
