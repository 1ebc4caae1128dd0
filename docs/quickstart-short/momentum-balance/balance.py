#!/usr/bin/python3
"""The dry short run's momentum balance from the files in this folder (see README.md):
writes ../momentum-balance-dry.csv, every term per base area [Pa]."""
import csv
import math
import os
import sys
import numpy as np

here = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(here, "..", "..", "..", "tools"))
from cfddem.post import monitor  # noqa: E402

dt, t_settle = 2e-6, 0.15                      # DEM step; the gas starts at t = 0.15 s
N, d, rho_p, rho_g, g = 4000, 1e-3, 2500.0, 1.205, 9.81
A, Lz = 0.032 * 0.008, 0.2
W_A = N * rho_p * math.pi / 6 * d**3 * g / A   # the particles' weight per base area
column = Lz - N * math.pi / 6 * d**3 / A       # gas column whose weight dP_bed leaves out
walls = np.loadtxt(os.path.join(here, "wallforce.txt"))   # step, mean z-force of x0 x1 y0 y1 z0 [N]
pz = {int(s): p for s, p in np.loadtxt(os.path.join(here, "momentum.txt"))}   # step, m vcm_z
# the monitor's dP_bed from the solver's inletPressure output (as the run kept it here)
t, dp_bed = np.array(monitor.read_pressure_drop(here, rho_g, column, t_offset=t_settle)).T
rows = []
for t0, t1 in [(0.15, 0.3), (0.3, 0.55), (0.15, 0.55)]:
    s0, s1 = round(t0 / dt), round(t1 / dt)
    F = walls[(walls[:, 0] > s0) & (walls[:, 0] <= s1), 1:].mean(axis=0) / A
    dp = dp_bed[(t > t0 + 1e-9) & (t <= t1 + 1e-9)].mean()
    inertia = (pz[s1] - pz[s0]) / (t1 - t0) / A
    rows.append([t0, t1, W_A, dp, F[4], F[:4].sum(), inertia, dp + F.sum() - W_A - inertia])
with open(os.path.join(here, "..", "momentum-balance-dry.csv"), "w", newline="") as f:
    w = csv.writer(f)
    w.writerow(["t0_s", "t1_s", "weight_per_area_Pa", "dp_bed_mean_Pa", "bottom_wall_Pa", "side_walls_Pa",
                "momentum_change_Pa", "residual_Pa"])
    w.writerows([["%g" % r[0], "%g" % r[1]] + ["%.2f" % x for x in r[2:]] for r in rows])
