"""Parallel runs and restart with live bridges.

Scene (box split at x = 0 by `processors 2 1 1`):
  pair A  wet spheres on either side of x = 0 colliding at 1.5 v_c while drifting
          in +x, so one atom changes rank during the run with its bridge live;
  pair B  wet spheres across x = 0 colliding at 0.9 v_c: they stick;
  sphere C hits the primitive wall z = 0 at 1.5 v_c(pw).
Checks:
  - mpirun -np 2 (launcher, and stock liggghts with LD_PRELOAD of the plugin)
    reproduces the serial trajectories to round-off;
  - write_restart at a step where all three bridges are live and stretched
    (gap > 0, so a lost bridge state would drop their force: hysteresis on),
    then read_restart and continue: same trajectories as the uninterrupted run.
"""
import math

import liggghts_run as L
import mikami_reference as M

R = M.R
PHI = 1e-3
DT = 1e-6
N_FIRST, N_SECOND = 400, 1600
GAP0 = 2e-6
DRIFT = 0.4           # m/s, pair A moves across the processor boundary


def scene():
    m = M.mass()
    E_pp = M.rupture_energy(M.pair_volume(PHI, R, PHI, R), R)
    E_pw = M.rupture_energy(PHI * M.sphere_volume(R), R, geometry="pw")
    vc_pp, vc_pw = math.sqrt(2 * E_pp / (m / 2)), math.sqrt(2 * E_pw / m)
    pos = [(-(R + GAP0 / 2), 0.0, 2e-3), (R + GAP0 / 2, 0.0, 2e-3),          # A
           (-(R + GAP0 / 2), -2e-3, 2e-3), (R + GAP0 / 2, -2e-3, 2e-3),      # B
           (-1.5e-3, 2e-3, R + GAP0)]                                         # C
    vel = [(DRIFT + 0.75 * vc_pp, 0, 0), (DRIFT - 0.75 * vc_pp, 0, 0),
           (0.45 * vc_pp, 0, 0), (-0.45 * vc_pp, 0, 0),
           (0, 0, -1.5 * vc_pw)]
    return pos, vel


def script(procs=None, restart_from=None):
    pos, vel = scene()
    lines = L.header(phi=(PHI,), dt=DT, wall="primitive", keywords="mikami_hysteresis on",
                     procs=procs, read_restart=restart_from)
    if not restart_from:
        lines += L.atoms(pos)
        lines += ["velocity a%d set %r %r %r" % ((k + 1,) + v) for k, v in enumerate(vel)]
    lines += L.monitor(5, every=100)
    lines += ["fix integr all nve/sphere"]
    if restart_from:
        lines += ["run %d" % N_SECOND]
    else:
        lines += ["run %d" % N_FIRST, "write_restart %s/live.restart" % L.WORK, "run %d" % N_SECOND]
    return lines


def states(runs, first_step=0):
    """{step: [x, z, vx, vz of each atom]}"""
    out = {}
    for rows in runs:
        for r in rows:
            if r["Step"] >= first_step:
                out[int(r["Step"])] = [r["%s%d" % (q, k)] for k in range(1, 6) for q in ("x", "z", "vx", "vz")]
    return out


def max_difference(a, b):
    """largest |dx|, |dv| over the steps of both; infinite unless both hold the same steps
    (an empty or cut-short run would otherwise compare nothing)"""
    if not a or sorted(a) != sorted(b):
        return float("inf"), float("inf")
    dx = dv = 0.0
    for step in a:
        for k, (p, q) in enumerate(zip(a[step], b[step])):
            if k % 4 < 2:
                dx = max(dx, abs(p - q))
            else:
                dv = max(dv, abs(p - q))
    return dx, dv


def main():
    c = L.Checks()
    serial_runs, _ = L.run(script(), "serial")
    serial = states(serial_runs)
    at_restart = serial_runs[0][-1]
    gapA = at_restart["x2"] - at_restart["x1"] - 2 * R
    gapB = at_restart["x4"] - at_restart["x3"] - 2 * R
    gapC = at_restart["z5"] - R
    c.true("at the restart step all bridges live (pp counts 4, pw 1)",
           at_restart["nb"] == 4 and at_restart["nw"] == 1, "%g %g" % (at_restart["nb"], at_restart["nw"]))
    c.true("  and stretched: gaps A, B, C > 0", gapA > 0 and gapB > 0 and gapC > 0,
           "%.3g %.3g %.3g m" % (gapA, gapB, gapC))
    end = serial_runs[1][-1]
    c.true("pair A ruptured and atom 1 crossed x = 0 by the end", end["nb"] == 2 and end["x1"] > 0.0,
           "nb %g, x1 %.3g m" % (end["nb"], end["x1"]))

    # tolerances: round-off of 2000 steps (positions ~1e-3 m, velocities ~0.1 m/s)
    for label, kw in (("launcher", dict()), ("stock liggghts + LD_PRELOAD", dict(preload=True))):
        runs, log = L.run(script(procs="2 1 1"), "np2_%s" % ("pre" if kw else "launcher"), np=2, **kw)
        c.true("np 2 (%s): 2 by 1 by 1 processor grid" % label, "2 by 1 by 1 MPI processor grid" in log)
        dx, dv = max_difference(serial, states(runs))
        c.close("np 2 (%s) vs serial: max |dx| [m]" % label, dx, 0.0, 0.0, atol=1e-15)
        c.close("np 2 (%s) vs serial: max |dv| [m/s]" % label, dv, 0.0, 0.0, atol=1e-12)

    runs, _ = L.run(script(restart_from="%s/live.restart" % L.WORK), "restarted")
    dx, dv = max_difference(states(runs, N_FIRST), {s: v for s, v in serial.items() if s >= N_FIRST})
    c.close("read_restart + run vs uninterrupted: max |dx| [m]", dx, 0.0, 0.0, atol=1e-15)
    c.close("read_restart + run vs uninterrupted: max |dv| [m/s]", dv, 0.0, 0.0, atol=1e-12)
    c.finish()


if __name__ == "__main__":
    main()
