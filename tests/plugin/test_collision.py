"""A wet elastic head-on collision (restitution 1: linear spring k = 800 N/m, no
damping, no friction), pp or sphere-plane (pw, primitive and mesh wall): the
rebound kinetic energy must equal the impact energy minus the rupture energy
(integral of f_cap from 0 to h_c of the paper's equations) to 1 %; below the
critical velocity v_c = sqrt(2 E_rup / m_eff) the pair sticks.

usage: test_collision.py pp|pw
"""
import math
import sys

import liggghts_run as L
import mikami_reference as M

R = M.R
PHI = 1e-3
GAP0 = 2e-6


def collide(geometry, v_rel, dt, steps, wall="primitive", name="coll"):
    """rows of a collision at relative speed v_rel"""
    lines = L.header(phi=(PHI,), dt=dt, wall=None if geometry == "pp" else wall, keywords="mikami_hysteresis on")
    if geometry == "pp":
        lines += L.atoms([(-(R + GAP0 / 2), 0, 0), (R + GAP0 / 2, 0, 0)])
        lines += ["velocity a1 set %r 0 0" % (v_rel / 2), "velocity a2 set %r 0 0" % (-v_rel / 2)]
        lines += L.monitor(2, every=10)
    else:
        lines += L.atoms([(0, 0, R + GAP0)])
        lines += ["velocity a1 set 0 0 %r" % -v_rel]
        lines += L.monitor(1, every=10)
    lines += ["fix integr all nve/sphere", "run %d" % steps]
    runs, _ = L.run(lines, name)
    return runs[0]


def gap_ke_count(geometry, row):
    m = M.mass()
    if geometry == "pp":
        return (row["x2"] - row["x1"] - 2 * R, 0.5 * m * (row["vx1"] ** 2 + row["vx2"] ** 2), row["nb"] / 2.0)
    return row["z1"] - R, 0.5 * m * row["vz1"] ** 2, row["nw"]


def main(geometry):
    c = L.Checks()
    m = M.mass()
    if geometry == "pp":
        V, meff = M.pair_volume(PHI, R, PHI, R), m / 2
    else:
        V, meff = PHI * M.sphere_volume(R), m
    hc = M.rupture_distance(V, R, geometry=geometry)
    E_rup = M.rupture_energy(V, R, geometry=geometry)
    v_c = math.sqrt(2 * E_rup / meff)
    print("%s: h_c = %.4g m, rupture energy %.4g J, critical relative velocity %.4g m/s" % (geometry, hc, E_rup, v_c))

    walls = ["primitive", "mesh"] if geometry == "pw" else ["primitive"]
    for wall in walls:
        label = geometry if geometry == "pp" else "pw %s wall" % wall
        v_rel = 1.5 * v_c
        E_in = 0.5 * meff * v_rel ** 2
        # contact lasts about pi sqrt(meff/k); then the bridge stretches to h_c
        t = math.pi * math.sqrt(meff / L.KN) + GAP0 / v_rel + 2.0 * hc / v_c
        dt = 1e-7
        rows = collide(geometry, v_rel, dt, int(t / dt), wall=wall, name="coll_%s_%s" % (geometry, wall))
        h_end, ke_end, n_end = gap_ke_count(geometry, rows[-1])
        c.true("%s v = 1.5 v_c: separated beyond h_c at the end" % label, h_end > hc and n_end == 0,
               "h/h_c = %.3f" % (h_end / hc))
        c.close("%s v = 1.5 v_c: rebound kinetic energy [J]" % label, ke_end, E_in - E_rup, 0.01)
        touched = any(gap_ke_count(geometry, r)[0] < 0 for r in rows)
        c.true("%s v = 1.5 v_c: the surfaces touched" % label, touched)

    # sticking below v_c, separation just above (hysteresis on: bridge from contact)
    for frac, sticks in ((0.9, True), (1.1, False)):
        v_rel = frac * v_c
        dt = 1e-6
        t = math.pi * math.sqrt(meff / L.KN) + GAP0 / v_rel + 10.0 * hc / v_c
        rows = collide(geometry, v_rel, dt, int(t / dt), name="stick_%s_%g" % (geometry, frac))
        gaps = [gap_ke_count(geometry, r)[0] for r in rows]
        h_max = max(gaps[len(gaps) // 4:])
        if sticks:
            c.true("%s v = %.1f v_c: sticks, largest gap after contact < h_c" % (geometry, frac),
                   h_max < hc and gap_ke_count(geometry, rows[-1])[2] == 1, "h_max/h_c = %.3f" % (h_max / hc))
        else:
            c.true("%s v = %.1f v_c: separates, final gap > h_c" % (geometry, frac),
                   gaps[-1] > hc and gap_ke_count(geometry, rows[-1])[2] == 0, "h/h_c = %.3f" % (gaps[-1] / hc))
    c.finish()


if __name__ == "__main__":
    main(sys.argv[1])
