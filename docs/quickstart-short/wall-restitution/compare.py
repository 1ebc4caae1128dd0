"""The quickstart short dry run with the walls' restitution 0.86 (shipped) and 0.93, two
settled beds each: usage compare.py <folder of base, abs, base2, abs2> [out.csv]"""
import csv
import math
import os
import sys
import numpy as np
sys.path.insert(0, os.path.join(os.environ["CFDDEM_ROOT"], "tools"))
from cfddem.post import monitor
from cfddem.post.plots import read_csv
dt, N, d, rho, A, Lz = 2e-6, 4000, 1e-3, 2500.0, 0.032 * 0.008, 0.2
W_A = N * rho * math.pi / 6 * d**3 * 9.81 / A
col = Lz - N * math.pi / 6 * d**3 / A
root = sys.argv[1]
out = []
for name, wall_e, seed in [("base", 0.86, 1), ("abs", 0.93, 1), ("base2", 0.86, 2), ("abs2", 0.93, 2)]:
    run = f"{root}/{name}/run/dry"
    try:
        pc = read_csv(run + "/postProcessing/particles.csv")
    except Exception as e:
        print(name, "missing", e); continue
    t = np.array(pc["t"]); H = np.array(pc["bed_height"]); M = np.array(pc["lacey"])
    series = monitor.read_pressure_drop(run, 1.205, col, t_offset=0.15)
    dp = np.mean([v for tt, v in series if 0.3 + 1e-9 < tt <= 0.55 + 1e-9])
    wf = np.loadtxt(run + "/DEM/post/wallforce.txt")
    sel = (wf[:, 0] > round(0.3 / dt)) & (wf[:, 0] <= round(0.55 / dt))
    F = wf[sel, 1:].mean(axis=0) / A
    h2 = H[t >= 0.35 - 1e-9].mean()
    mend = M[t >= 0.45 - 1e-9].mean()
    out.append(dict(run=name, wall_restitution=wall_e, realisation=seed, dp_bed_mean_Pa=round(dp, 2),
                    dp_over_WA=round(dp / W_A, 4), bed_height_mean_mm=round(1e3 * h2, 2), lacey_last_0p1s=round(mend, 3),
                    bottom_wall_Pa=round(F[4], 2), side_walls_Pa=round(F[:4].sum(), 2)))
    print(out[-1])
if len(sys.argv) > 2:
    with open(sys.argv[2], "w", newline="") as f:
        w = csv.DictWriter(f, list(out[0])); w.writeheader(); w.writerows(out)
