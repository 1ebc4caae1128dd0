#!/usr/bin/python3
"""Figures of the single-sphere cases against their references; exit 1 on a failure."""
import math
import os
import sys
sys.path.insert(0, os.path.join(os.environ.get("CFDDEM_ROOT") or os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", ".."), "tools"))
from cfddem.case import casekit as ck

here = os.path.dirname(os.path.abspath(__file__))
R = 0.0005
m = ck.RHO_P * 4 / 3 * math.pi * R ** 3
chk = ck.Checks()


def ref(case):
    return {k: float(v) for k, v in (l.split() for l in open(f"{here}/{case}/reference.txt"))}


def history(case, dt):
    rows = ck.read_table(f"{here}/{case}/DEM/particle.dat", by_step=True)
    return [(r[0] * dt, r[1], r[2]) for r in rows]


# (a) hover: mean acceleration, overall and as the slope after the first 10 %
r = ref("hover")
h = history("hover", r["dt"])
T = h[-1][0]
a_all = h[-1][2] / T                       # released at rest at t = 0
late = [p for p in h if p[0] >= 0.1 * T]
n = len(late)
tm = sum(p[0] for p in late) / n
vm = sum(p[2] for p in late) / n
a_fit = sum((p[0] - tm) * (p[2] - vm) for p in late) / sum((p[0] - tm) ** 2 for p in late)
print(f"hover: slip velocity {r['u_slip']:.4f} m/s at eps {r['eps_c']:.6f} (5.99 m/s at eps = 1), "
      f"inlet {r['U_in']:.4f} m/s, {T:.3f} s simulated, drift {h[-1][1] - h[0][1]:.2e} m")
chk.below("hover: |mean acceleration| over the run / g", abs(a_all) / ck.G, 0.01)
chk.below("hover: |acceleration| (slope of v after 10 % of the run) / g", abs(a_fit) / ck.G, 0.01)

# (b) settling from rest in still gas, one-way: RK4 of m dv/dt = -m g + f(eps, |v|) (-v/|v|)
r = ref("settle")
h = history("settle", r["dt"])
eps = r["eps_c"]


def acc(v):
    return -ck.G + (ck.difelice_force(eps, abs(v), R) / m if v != 0 else 0) * (-math.copysign(1, v))


def ode(tend, dt=1e-5):
    v, t = 0.0, 0.0
    while t < tend - 1e-15:
        s = min(dt, tend - t)
        k1 = acc(v); k2 = acc(v + 0.5 * s * k1); k3 = acc(v + 0.5 * s * k2); k4 = acc(v + s * k3)
        v += s * (k1 + 2 * k2 + 2 * k3 + k4) / 6
        t += s
    return v


worst, at = 0.0, 0.0
samples = [p for p in h if p[0] >= 0.05]
for t, z, v in samples[:: max(1, len(samples) // 20)] + [samples[-1]]:
    e = abs(v - ode(t)) / abs(ode(t))
    if e > worst:
        worst, at = e, t
t_end, v_end = samples[-1][0], samples[-1][2]
v_ode = ode(t_end)
print(f"settle: v({t_end:.3f} s) = {v_end:.5f} m/s, ODE {v_ode:.5f} m/s, free fall {-ck.G * t_end:.5f} m/s "
      f"(eps of the cell {eps:.6f}, one-way: gasFeedback false)")
chk.rel("settle: particle velocity at the end against the ODE", v_end, v_ode, 0.01)
chk.below(f"settle: worst |v - v_ODE|/|v_ODE| over t >= 0.05 s (at t = {at:.3f} s)", worst, 0.01)
chk.true("settle: drag matters (ODE differs from free fall by > 5 %)",
         abs(v_ode + ck.G * t_end) / (ck.G * t_end) > 0.05,
         f"({abs(v_ode + ck.G * t_end) / (ck.G * t_end):.3f})")
chk.done()
