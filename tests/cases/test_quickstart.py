"""A short run of the default case (cases/quickstart, ./Allrun --short) in a scratch copy:
it must produce every output (CSV time series with Lacey index, dP, bed height, KE and
live bridges; PNG plots and snapshots; summary; VTK particles; OpenFOAM fields), the
time-averaged bed pressure drop during fluidization must be within 5 % of the bed's
buoyant weight per area W/A (evaluated by hand from N, d, rho_p, rho_f), and - physics
checks, not tuned numbers - the dry Lacey index must rise faster than the wet one over
the same simulated time, while the wet bed (the default reading: phi = 1e-3, no capillary
force while surfaces overlap) fluidizes as agglomerates: it moves, expands to more than
twice its settled height (3.4 x measured in the regime map's identical run, with the shipped
smoothed drag; 4.5 x with cell values) and ends as more than one agglomerate (3 measured;
7 with cell values)."""
import glob
import math
import os
import shutil
import subprocess
import sys
import numpy as np

root = os.environ["CFDDEM_ROOT"]
work = os.environ.get("CFDDEM_TEST_WORK", os.getcwd())
sys.path.insert(0, os.path.join(root, "tools"))
from cfddem.post.plots import read_csv  # noqa: E402

case = os.path.join(work, "quickstart")
if os.environ.get("CFDDEM_REUSE_RUN"):
    # developers: check the outputs of an earlier run in the same work folder again
    p = subprocess.CompletedProcess([], 0, "")
else:
    shutil.rmtree(case, ignore_errors=True)
    shutil.copytree(os.path.join(root, "cases", "quickstart"), case,
                    ignore=shutil.ignore_patterns("run", "results"))
    env = dict(os.environ, BED_SETTLED_ROOT=os.path.join(work, "settled"))
    p = subprocess.run(["bash", os.path.join(case, "Allrun"), "--short"], env=env,
                       stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    print(p.stdout[-6000:])
failures = []


def check(name, ok, detail=""):
    print("%-4s %s %s" % ("ok" if ok else "FAIL", name, detail))
    if not ok:
        failures.append(name)


check("Allrun --short exit status", p.returncode == 0, p.returncode)
if p.returncode != 0:
    sys.exit(1)

N, Lx, Ly = 4000, 0.032, 0.008
R, rho_p, rho_f, g = 0.0005, 2500.0, 1.205, 9.81
W_A = N * rho_p * 4 / 3 * math.pi * R ** 3 * g * (1 - rho_f / rho_p) / (Lx * Ly)
t_settle, t_gas = 0.15, 0.4                    # the --short times of the Allrun

series = {}
for v in ("dry", "wet"):
    run = os.path.join(case, "run", v)
    csvp = os.path.join(run, "postProcessing", "particles.csv")
    check("%s: particles.csv" % v, os.path.exists(csvp))
    if not os.path.exists(csvp):
        continue
    d = read_csv(csvp)
    series[v] = d
    for col in ("t", "lacey", "dp_bed", "bed_height", "mean_ke", "particles", "bridges", "agglomerates",
                "agglomerates_10", "largest_agglomerate_share", "mean_agglomerate_size"):
        check("%s: column %s" % (v, col), col in d and len(d[col]) > 10, len(d.get(col, [])))
    check("%s: no particle lost" % v, np.all(d["particles"] == N), d["particles"][-1])
    check("%s: VTK particle files" % v, len(glob.glob(os.path.join(run, "DEM", "post", "*.vtk"))) >= 2)
    check("%s: OpenFOAM fields written" % v,
          all(os.path.exists(os.path.join(run, "%g" % t_gas, f)) for f in ("U", "p", "voidfraction", "Ksl", "Us")))
    # dP after the first 0.15 s of gas (the start-up slug), over about one slug cycle
    sel = d["t"] >= t_settle + 0.15
    dp = float(np.nanmean(d["dp_bed"][sel]))
    if v == "dry":
        # a fluidized bed carries its buoyant weight: <dP> = W/A
        check("dry: <dP> = %.1f Pa within 5 %% of W/A = %.1f Pa" % (dp, W_A), abs(dp / W_A - 1) <= 0.05,
              "(%+.1f %%)" % (100 * (dp / W_A - 1)))
    else:
        # the wet default (phi = 1e-3, no capillary force while surfaces overlap): the bed
        # fluidizes as agglomerates - it moves (not held at rest by its bridges, as the
        # printed formula does) and expands well above its settled height
        ke_dry = float(np.mean(series["dry"]["mean_ke"][series["dry"]["t"] > t_settle]))
        ke_wet = float(np.mean(d["mean_ke"][d["t"] > t_settle]))
        check("wet: the bed moves, mean KE %.2e J > 0.1 x dry %.2e J" % (ke_wet, ke_dry), ke_wet > 0.1 * ke_dry)
        h0 = float(d["bed_height"][0])
        h = float(np.nanmean(d["bed_height"][d["t"] >= t_settle + t_gas / 2]))
        check("wet: fluidized, mean bed height %.1f mm over the second half > 2 x settled %.1f mm" % (1e3 * h, 1e3 * h0),
              h > 2 * h0, "(%.2f x)" % (h / h0))
        n_agg = d["agglomerates"][-1]
        share = d["largest_agglomerate_share"][-1]
        check("wet: more than one agglomerate at the end (%d), the largest not the whole bed (%.2f)" % (n_agg, share),
              n_agg > 1 and share < 1)
    check("%s: every Lacey value finite" % v, np.all(np.isfinite(d["lacey"])))

if "wet" in series:
    b = series["wet"]["bridges"]
    check("wet: live liquid bridges counted", np.all(np.isfinite(b)) and b.max() > N, "max %d" % b.max())
if "dry" in series:
    check("dry: no bridges (nan)", np.all(np.isnan(series["dry"]["bridges"])))
    check("dry: no agglomerates (empty)", np.all(np.isnan(series["dry"]["agglomerates"])))
for f in ("time-series.png", "snapshots-dry.png", "snapshots-wet.png", "agglomerates-wet.png", "agglomerates.png",
          "summary.json"):
    check("results/%s" % f, os.path.exists(os.path.join(case, "results", f)))

if len(series) == 2:
    # mixing over the same simulated time: the Lacey index reached in the last quarter of
    # the gas period (both start from the same settled bed, the same M)
    m = {v: float(np.mean(series[v]["lacey"][series[v]["t"] > t_settle + 0.75 * t_gas])) for v in series}
    check("dry mixes faster than wet: M at the end, dry %.3f > wet %.3f" % (m["dry"], m["wet"]),
          m["dry"] > m["wet"])
print("%d failed" % len(failures))
sys.exit(1 if failures else 0)
