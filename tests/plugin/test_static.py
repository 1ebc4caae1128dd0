"""Two spheres (pp) or a sphere and a primitive plane wall (pw) at rest a given
gap apart, no gravity: the acceleration after a few steps, times the mass, must
equal the paper's bridge force (mikami_reference.py) to 1e-6 relative; beyond
the rupture distance there is no force; with hysteresis on a pair that never
touched gets no force, with hysteresis off it does.

usage: test_static.py pp|pw
"""
import math
import sys

import liggghts_run as L
import mikami_reference as M

DT = 1e-9      # small enough that the spheres move < 1e-15 m in the 3 steps
NSTEP = 3
R = M.R


def simulated_force(geometry, gap, phi=(1e-3,), radii=(R, R), types=(1, 1), scaling="seed",
                    hysteresis="off", model="hooke/stiffness", tangential="history", rolling=None,
                    name="static", theta_deg=0.0):
    """m dv/dt of atom 1 (and atom 2 for pp), from the velocity after NSTEP steps"""
    kw = "mikami_volume_scaling %s mikami_hysteresis %s" % (scaling, hysteresis)
    ntypes = max(max(types), len(phi))
    lines = L.header(ntypes=ntypes, phi=phi, theta=(theta_deg,) * ntypes, keywords=kw, dt=DT, model=model,
                     tangential=tangential, rolling=rolling, wall="primitive" if geometry == "pw" else None)
    if geometry == "pp":
        r1, r2 = radii
        pos = [(-(r1 + gap / 2), 0, 0), (r2 + gap / 2, 0, 0)]
        lines += L.atoms(pos, radii=list(radii), types=list(types))
    else:
        lines += L.atoms([(0, 0, radii[0] + gap)], radii=[radii[0]], types=[types[0]])
    lines += ["fix integr all nve/sphere"]
    natoms = 2 if geometry == "pp" else 1
    lines += L.monitor(natoms, every=NSTEP)
    lines += ["run %d" % NSTEP]
    runs, _ = L.run(lines, name)
    last = runs[0][-1]
    m1 = M.mass(radii[0])
    if geometry == "pp":
        m2 = M.mass(radii[1])
        # attraction: +x on atom 1 (at -x), -x on atom 2
        return m1 * last["vx1"] / (NSTEP * DT), -m2 * last["vx2"] / (NSTEP * DT), last["nb"]
    return -m1 * last["vz1"] / (NSTEP * DT), None, last["nw"]


def reference(geometry, gap, phi_i, phi_j=None, Ri=R, Rj=R, scaling="seed", theta=0.0):
    if geometry == "pp":
        V = M.pair_volume(phi_i, Ri, phi_j, Rj)
        Reff = 2 * Ri * Rj / (Ri + Rj)
    else:
        V = phi_i * M.sphere_volume(Ri)
        Reff = Ri
    return (M.force(gap, V, Reff, theta=theta, geometry=geometry, scaling=scaling),
            M.rupture_distance(V, Reff, theta=theta, geometry=geometry, scaling=scaling))


def main(geometry):
    c = L.Checks()
    n = 0
    for scaling in ("seed", "original"):
        for phi in (1e-3, 1e-2):
            _, hc = reference(geometry, 0.0, phi, phi, scaling=scaling)
            for frac in (0.01, 0.3, 0.6, 0.95, 1.05):
                gap = frac * hc
                F_ref, _ = reference(geometry, gap, phi, phi, scaling=scaling)
                n += 1
                F1, F2, nb = simulated_force(geometry, gap, phi=(phi,), scaling=scaling, name="s%d" % n)
                what = "%s %s phi=%g h=%.2f h_c: m a [N]" % (geometry, scaling, phi, frac)
                if F_ref > 0:
                    c.close(what, F1, F_ref, 1e-6)
                    if F2 is not None:
                        c.close("  reaction on the partner [N]", F2, F_ref, 1e-6)
                else:
                    c.close(what + " (beyond h_c)", F1, 0.0, 0.0, atol=1e-20)
                c.true("  live bridge count", nb == (0 if F_ref == 0 else (2 if geometry == "pp" else 1)),
                       "%g" % nb)

    # hysteresis on: a pair that never touched gets no force inside h_c either
    _, hc = reference(geometry, 0.0, 1e-3, 1e-3)
    for frac in (0.3, 1.05):
        F1, _, nb = simulated_force(geometry, frac * hc, hysteresis="on", name="hys%g" % frac)
        c.close("%s hysteresis on, never touched, h=%.2f h_c: m a [N]" % (geometry, frac), F1, 0.0, 0.0, atol=1e-20)

    # a contact angle of 40 degrees (fix property/global contactAngle, read in degrees):
    # eqs. (15)/(19) and (17)/(21) with theta in radians, inside and beyond the longer h_c
    theta = math.radians(40.0)
    _, hc = reference(geometry, 0.0, 1e-3, 1e-3, theta=theta)
    for frac in (0.3, 1.05):
        F_ref, _ = reference(geometry, frac * hc, 1e-3, 1e-3, theta=theta)
        F1, _, _ = simulated_force(geometry, frac * hc, theta_deg=40.0, name="theta40-%g" % frac)
        if F_ref > 0:
            c.close("%s contactAngle 40 deg, h=%.2f h_c(40 deg): m a [N]" % (geometry, frac), F1, F_ref, 1e-6)
        else:
            c.close("%s contactAngle 40 deg, h=%.2f h_c(40 deg): m a [N]" % (geometry, frac), F1, 0.0, 0.0, atol=1e-20)
    c.true("%s: h_c at 40 deg is longer than at 0 deg (eq. %s)" % (geometry, "15" if geometry == "pp" else "19"),
           hc > reference(geometry, 0.0, 1e-3, 1e-3)[1])

    # while overlapping the force is the h = 0 value (+ the linear spring, k = 800 N/m)
    delta = 1e-7
    F1, _, _ = simulated_force(geometry, -delta, hysteresis="on", name="overlap")
    F_ref = reference(geometry, 0.0, 1e-3, 1e-3)[0] - L.KN * delta
    c.close("%s overlap 1e-7 m: m a = f(0) - k delta [N]" % geometry, F1, F_ref, 1e-6)

    if geometry == "pp":
        # unequal radii: effective radius 2 Ri Rj/(Ri+Rj), volume (phi_i V_i + phi_j V_j)/2
        Ri, Rj, pi, pj = R, 0.3e-3, 1e-2, 4e-3
        _, hc = reference("pp", 0.0, pi, pj, Ri, Rj)
        F_ref, _ = reference("pp", 0.3 * hc, pi, pj, Ri, Rj)
        F1, F2, _ = simulated_force("pp", 0.3 * hc, phi=(pi, pj), radii=(Ri, Rj), types=(1, 2), name="unequal")
        c.close("pp unequal radii 0.5/0.3 mm, h=0.3 h_c: m1 a1 [N]", F1, F_ref, 1e-6)
        c.close("pp unequal radii: m2 a2 = m1 a1 (Newton 3)", F2, F_ref, 1e-6)
        # a dry and a wet type in one bed: wet-dry pairs share half the liquid, dry-dry none
        gap = 0.3 * reference("pp", 0.0, 1e-3, 0.0)[1]
        F_ref, _ = reference("pp", gap, 1e-3, 0.0)
        F1, _, _ = simulated_force("pp", gap, phi=(1e-3, 0.0), types=(1, 2), name="wetdry")
        c.close("pp wet-dry pair, V = phi Vp/2: m a [N]", F1, F_ref, 1e-6)
        F1, _, nb = simulated_force("pp", 1e-6, phi=(0.0, 1e-3), types=(1, 1), name="drydry")
        c.close("pp dry-dry pair at 1 um: m a [N]", F1, 0.0, 0.0, atol=1e-20)
        # model hooke (Hertz-free linear spring from material data) gives the same bridge
        gap = 0.3 * reference("pp", 0.0, 1e-3, 1e-3)[1]
        F1, _, _ = simulated_force("pp", gap, model="hooke", tangential="no_history", name="hooke")
        c.close("pp model hooke tangential no_history, h=0.3 h_c [N]", F1,
                reference("pp", gap, 1e-3, 1e-3)[0], 1e-6)
    c.finish()


if __name__ == "__main__":
    main(sys.argv[1])
