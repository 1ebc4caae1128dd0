"""Rupture: two wet spheres (pp), or a sphere and a primitive plane wall (pw),
pulled apart at constant speed (fix move) from a small overlap.  The work done
against the bridge from h = 0 to rupture must equal the integral of f_cap from 0
to h_c of the paper's equations (mikami_reference.py) to 1 %; the bridge must
break exactly when the gap passes h_c, and must not re-form when the surfaces
come back within h_c without touching (hysteresis), only at contact.

usage: test_rupture.py pp|pw
"""
import sys

import liggghts_run as L
import mikami_reference as M

R = M.R
PHI = 1e-3
SPEED = 0.02         # m/s, rate of change of the gap
DT = 1e-6
DELTA0 = 1e-6        # initial overlap [m]


def main(geometry):
    c = L.Checks()
    if geometry == "pp":
        V, Reff, wall = M.pair_volume(PHI, R, PHI, R), R, None
    else:
        V, Reff, wall = PHI * M.sphere_volume(R), R, "primitive"
    hc = M.rupture_distance(V, Reff, geometry=geometry)
    E_ref = M.rupture_energy(V, Reff, geometry=geometry)
    n_out = int((DELTA0 + 1.3 * hc) / (SPEED * DT))
    n_back = int(0.8 * hc / (SPEED * DT))               # back to gap 0.5 h_c
    n_touch = int((0.5 * hc + DELTA0) / (SPEED * DT))   # and on to contact

    lines = L.header(phi=(PHI,), dt=DT, wall=wall, keywords="mikami_hysteresis on")
    if geometry == "pp":
        lines += L.atoms([(-(R - DELTA0 / 2), 0, 0), (R - DELTA0 / 2, 0, 0)])
        out = ["fix mv1 a1 move linear %r 0 0" % (-SPEED / 2), "fix mv2 a2 move linear %r 0 0" % (SPEED / 2)]
        back = ["unfix mv1", "unfix mv2", "fix mv1 a1 move linear %r 0 0" % (SPEED / 2),
                "fix mv2 a2 move linear %r 0 0" % (-SPEED / 2)]
        lines += L.monitor(2)
    else:
        lines += L.atoms([(0, 0, R - DELTA0)])
        out = ["fix mv1 a1 move linear 0 0 %r" % SPEED]
        back = ["unfix mv1", "fix mv1 a1 move linear 0 0 %r" % -SPEED]
        lines += L.monitor(1)
    lines += out + ["run %d" % n_out] + back + ["run %d" % (n_back + n_touch)]
    runs, _ = L.run(lines, "rupture_" + geometry)

    def gap_force_count(row):
        if geometry == "pp":
            return row["x2"] - row["x1"] - 2 * R, row["fx1"], row["nb"] / 2.0
        return row["z1"] - R, -row["fz1"], row["nw"]

    samples = [gap_force_count(r) for r in runs[0][1:]]
    live = [(h, f) for h, f, n in samples if 0.0 < h and n > 0]
    # trapezoidal work over the live samples, plus the end pieces at the sampled forces
    W = sum(0.5 * (f0 + f1) * (h1 - h0) for (h0, f0), (h1, f1) in zip(live[:-1], live[1:]))
    W += live[0][1] * live[0][0] + live[-1][1] * (hc - live[-1][0])
    c.close("%s rupture energy: work against the bridge, 0 < h < h_c [J]" % geometry, W, E_ref, 0.01)
    c.close("%s force at first separated step vs f_cap(h) [N]" % geometry, live[0][1],
            M.force(live[0][0], V, Reff, geometry=geometry), 1e-9)

    h_last_live = max(h for h, f, n in samples if n > 0)
    h_first_dead = min(h for h, f, n in samples if n == 0 and h > 0)
    c.true("%s bridge live up to h_c: last live gap / h_c" % geometry, h_last_live < hc, "%.6f" % (h_last_live / hc))
    c.true("%s bridge cleared at h_c: first broken gap / h_c" % geometry,
           hc <= h_first_dead < hc + 1.5 * SPEED * DT, "%.6f" % (h_first_dead / hc))
    c.true("%s no force once broken" % geometry,
           all(f == 0.0 for h, f, n in samples if h >= hc), "")

    back = [gap_force_count(r) for r in runs[1][1:]]
    inside = [(h, f, n) for h, f, n in back if 0.0 < h < hc]
    c.true("%s coming back inside h_c without contact: no bridge (%d steps)" % (geometry, len(inside)),
           len(inside) > 100 and all(f == 0.0 and n == 0 for h, f, n in inside), "")
    touched = [(h, f, n) for h, f, n in back if h < -1e-12]   # clear of round-off in the gap
    c.true("%s bridge re-forms at contact" % geometry, len(touched) > 0 and touched[0][2] == 1, "")
    c.finish()


if __name__ == "__main__":
    main(sys.argv[1])
