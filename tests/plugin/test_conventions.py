"""The conventions of cohesion mikami against hand values of the formula
(mikami_reference.py), pair (pp) or sphere and primitive plane wall (pw):

  mikami_gap half      h^ = h/(2R): force at a gap, no force beyond 2 h^_c R,
                       pulled apart: the bridge breaks at 2 h^_c R
  mikami_overlap none  no capillary force while the surfaces overlap (only the
                       spring), the bridge lives: f(0+) at the first separated step
  mikami_overlap ramp  f(0) (1 - delta/D) while overlapping by delta < D, none
                       beyond; without a depth D > 0, or a depth without the
                       ramp: refused
  mikami_wall bounded  eq. (21) with -0.012 ln V^: force at contact
                       pi R gamma (exp(-0.012 ln V^ + 1.2) + C), at a gap, h_c;
                       the pair force is unchanged
  liquidWeightFraction + liquidDensity: V = (m_i w_i + m_j w_j)/(2 rho_l) (pw
                       m_i w_i/rho_l) gives the force of liquidContent
                       w rho_p/rho_l (1e-12); unequal pairs vs the hand volume;
                       both properties defined, bad values: errors naming them

usage: test_conventions.py pp|pw
"""
import math
import sys

import liggghts_run as L
import mikami_reference as M

R = M.R
DT = 1e-9
NSTEP = 3
PHI = 1e-3
RHO_L = 1000.0
W = 1e-3                        # liquid mass / particle mass: phi = W RHO/RHO_L = 2.5e-3


def liquid_lines(lines, weight=None, density=RHO_L, both=False):
    """replace liquidContent by liquidWeightFraction (+ liquidDensity unless None) if weight is
    given; both: keep liquidContent as well"""
    if weight is None:
        return lines
    out = [l for l in lines if both or "liquidContent" not in l]
    k = max(i for i, l in enumerate(out) if l.startswith("fix m13")) + 1
    extra = ["fix m15 all property/global liquidWeightFraction peratomtype %s" % " ".join(repr(v) for v in weight)]
    if density is not None:
        extra.append("fix m16 all property/global liquidDensity scalar %r" % density)
    return out[:k] + extra + out[k:]


def static_force(geometry, gap, keywords="", phi=(PHI,), weight=None, radii=(R, R), types=(1, 1),
                 densities=(M.RHO, M.RHO), name="conv", expect_error=False, density=RHO_L, both=False):
    """m dv/dt of atom 1 after NSTEP steps at rest (attractive > 0) and the live bridge count"""
    ntypes = max(max(types), len(phi), len(weight) if weight else 1)
    lines = L.header(ntypes=ntypes, phi=phi, theta=(0.0,) * ntypes, keywords=keywords, dt=DT,
                     wall="primitive" if geometry == "pw" else None)
    lines = liquid_lines(lines, weight, density, both)
    if geometry == "pp":
        r1, r2 = radii
        lines += L.atoms([(-(r1 + gap / 2), 0, 0), (r2 + gap / 2, 0, 0)], radii=list(radii), types=list(types))
        lines += ["set atom 2 density %r" % densities[1]]
    else:
        lines += L.atoms([(0, 0, radii[0] + gap)], radii=[radii[0]], types=[types[0]])
    lines += ["set atom 1 density %r" % densities[0], "fix integr all nve/sphere"]
    lines += L.monitor(2 if geometry == "pp" else 1, every=NSTEP) + ["run %d" % NSTEP]
    runs, log = L.run(lines, name, expect_error=expect_error)
    if expect_error:
        return log
    last = runs[0][-1]
    m1 = densities[0] * M.sphere_volume(radii[0])
    if geometry == "pp":
        return m1 * last["vx1"] / (NSTEP * DT), last["nb"]
    return -m1 * last["vz1"] / (NSTEP * DT), last["nw"]


def pull(geometry, keywords, speed=0.02, dt=1e-6, delta0=1e-6, hc=None, name="pull"):
    """pulled apart from an overlap delta0 at constant speed up to 1.3 hc: (gap, force on 1, live count) per step"""
    n_out = int((delta0 + 1.3 * hc) / (speed * dt))
    lines = L.header(phi=(PHI,), dt=dt, keywords=keywords, wall="primitive" if geometry == "pw" else None)
    if geometry == "pp":
        lines += L.atoms([(-(R - delta0 / 2), 0, 0), (R - delta0 / 2, 0, 0)])
        lines += ["fix mv1 a1 move linear %r 0 0" % (-speed / 2), "fix mv2 a2 move linear %r 0 0" % (speed / 2)]
        lines += L.monitor(2)
    else:
        lines += L.atoms([(0, 0, R - delta0)])
        lines += ["fix mv1 a1 move linear 0 0 %r" % speed]
        lines += L.monitor(1)
    lines += ["run %d" % n_out]
    runs, _ = L.run(lines, name)
    out = []
    for r in runs[0][1:]:
        if geometry == "pp":
            out.append((r["x2"] - r["x1"] - 2 * R, r["fx1"], r["nb"] / 2.0))
        else:
            out.append((r["z1"] - R, -r["fz1"], r["nw"]))
    return out


def volume(geometry, phi=PHI):
    return M.pair_volume(phi, R, phi, R) if geometry == "pp" else phi * M.sphere_volume(R)


def check_gap(c, g):
    V = volume(g)
    live = 2 if g == "pp" else 1
    hc_half = M.rupture_distance(V, R, geometry=g, gap="half")
    hc_full = M.rupture_distance(V, R, geometry=g)
    c.close("%s mikami_gap half: rupture distance = 2 x full" % g, hc_half, 2 * hc_full, 1e-15)
    for frac in (0.3, 0.95, 1.05):
        gap = frac * hc_half
        ref = M.force(gap, V, R, geometry=g, gap="half")
        F, nb = static_force(g, gap, "mikami_gap half mikami_hysteresis off", name="gap%g" % frac)
        if ref > 0:
            c.close("%s mikami_gap half, h = %.2f x 2 h^_c R: m a [N]" % (g, frac), F, ref, 1e-6)
        else:
            c.close("%s mikami_gap half, h = %.2f x 2 h^_c R (beyond): m a [N]" % (g, frac), F, 0.0, 0.0, atol=1e-20)
        c.true("  live bridges", nb == (live if ref > 0 else 0), "%g" % nb)
    # the same gap with the full gap: f^(h/R) (here beyond h_c: 0.95 x 2 h_c^ R > h_c^ R)
    gap = 0.3 * hc_half
    F_full, _ = static_force(g, gap, "mikami_gap full mikami_hysteresis off", name="gapfull")
    c.close("%s mikami_gap full, same gap: m a [N]" % g, F_full, M.force(gap, V, R, geometry=g), 1e-6)
    print("  %s force at h = %.3g m: half %.4g N, full %.4g N" % (g, gap, M.force(gap, V, R, geometry=g, gap="half"),
                                                               F_full))
    # pulled apart: the bridge formed at contact breaks at 2 h^_c R
    samples = pull(g, "mikami_gap half mikami_hysteresis on", hc=hc_half, name="pullhalf")
    h_live = max(h for h, f, n in samples if n > 0)
    h_dead = min(h for h, f, n in samples if n == 0 and h > 0)
    c.true("%s mikami_gap half pulled: last live gap < 2 h^_c R" % g, h_live < hc_half, "%.6f" % (h_live / hc_half))
    c.true("%s mikami_gap half pulled: broken at the first step past 2 h^_c R" % g,
           hc_half <= h_dead < hc_half + 1.5 * 0.02 * 1e-6, "%.6f" % (h_dead / hc_half))
    first = min((s for s in samples if s[0] > 0), key=lambda s: s[0])
    c.close("%s mikami_gap half pulled: force at the first separated step [N]" % g, first[1],
            M.force(first[0], V, R, geometry=g, gap="half"), 1e-9)


def check_overlap(c, g):
    V = volume(g)
    live = 2 if g == "pp" else 1
    delta = 1e-7
    F, nb = static_force(g, -delta, "mikami_overlap none mikami_hysteresis on", name="ovnone")
    c.close("%s mikami_overlap none, overlap 1e-7 m: m a = -k delta [N]" % g, F, -L.KN * delta, 1e-6)
    c.true("  the bridge lives while overlapping", nb == live, "%g" % nb)
    F, _ = static_force(g, -delta, "mikami_overlap hold mikami_hysteresis on", name="ovhold")
    c.close("%s mikami_overlap hold: m a = f(0) - k delta [N]" % g, F, M.force(0.0, V, R, geometry=g) - L.KN * delta,
            1e-6)
    # the ramp: f(0) (1 - delta/D) down to zero at the depth D, the spring beside it
    depth = 2e-7
    for d in (1e-7, 3e-7):
        F, nb = static_force(g, -d, "mikami_overlap ramp mikami_overlap_depth %g" % depth, name="ovramp")
        c.close("%s mikami_overlap ramp, depth 2e-7 m, overlap %g m: m a = f(0) (1 - delta/D)+ - k delta [N]" % (g, d),
                F, M.force(-d, V, R, geometry=g, overlap="ramp", depth=depth) - L.KN * d, 1e-6)
        c.true("  the bridge lives while overlapping", nb == live, "%g" % nb)
    for keywords, message in (("mikami_overlap ramp", "mikami_overlap ramp needs mikami_overlap_depth D > 0"),
                              ("mikami_overlap ramp mikami_overlap_depth -1e-7", "got -1e-07"),
                              ("mikami_overlap none mikami_overlap_depth 2e-7",
                               "mikami_overlap_depth belongs to mikami_overlap ramp")):
        log = static_force(g, -delta, keywords, name="ovrampbad", expect_error=True)
        c.true("%s %s: refused, naming it" % (g, keywords), "ERROR" in log and message in log)
    hc = M.rupture_distance(V, R, geometry=g)
    samples = pull(g, "mikami_overlap none mikami_hysteresis on", hc=hc, name="pullnone")
    over = [(h, f) for h, f, n in samples if h < -1e-12]
    worst = max(abs(f - (-L.KN * -h)) / (L.KN * -h) for h, f in over)
    c.true("%s mikami_overlap none pulled: while overlapping only the spring (%d steps)" % (g, len(over)),
           len(over) > 20 and worst < 1e-6, "max rel. dev. %.1e" % worst)
    first = min((s for s in samples if s[0] > 0), key=lambda s: s[0])
    c.close("%s mikami_overlap none pulled: f(0+) at the first separated step, h = %.2g m [N]" % (g, first[0]),
            first[1], M.force(first[0], V, R, geometry=g), 1e-9)
    c.true("  live there", first[2] == 1, "%g" % first[2])
    h_dead = min(h for h, f, n in samples if n == 0 and h > 0)
    c.true("%s mikami_overlap none pulled: broken at h_c" % g, hc <= h_dead < hc + 1.5 * 0.02 * 1e-6,
           "%.6f" % (h_dead / hc))


def check_wall_bounded(c, g):
    V = volume(g)
    Vh = M.vhat(V, R)
    ln = math.log(Vh)
    if g == "pp":
        gap = 0.3 * M.rupture_distance(V, R)
        F, _ = static_force("pp", gap, "mikami_wall bounded mikami_hysteresis off", name="wbpp")
        c.close("pp with mikami_wall bounded: the pair force is unchanged [N]", F, M.force(gap, V, R), 1e-6)
        return
    f0 = math.pi * R * M.GAMMA * (math.exp(-0.012 * ln + 1.2) + 0.013 * ln + 0.18)
    delta = 1e-7
    F, _ = static_force("pw", -delta, "mikami_wall bounded mikami_hysteresis on", name="wb0")
    c.close("pw mikami_wall bounded at contact: f(0) = pi R gamma (exp(-0.012 lnV^ + 1.2) + C) [N]",
            F + L.KN * delta, f0, 1e-6)
    print("  f(0) bounded / (4 pi R gamma) = %.4f (seed %.4f)" % (f0 / (4 * math.pi * R * M.GAMMA),
                                                               M.force(0.0, V, R, geometry="pw") /
                                                               (4 * math.pi * R * M.GAMMA)))
    hc = M.rupture_distance(V, R, geometry="pw")
    for frac in (0.3, 0.95, 1.05):
        ref = M.force(frac * hc, V, R, geometry="pw", wall="bounded")
        F, nb = static_force("pw", frac * hc, "mikami_wall bounded mikami_hysteresis off", name="wb%g" % frac)
        c.close("pw mikami_wall bounded, h = %.2f h_c: m a [N]" % frac, F, ref, 1e-6, atol=1e-20)
        c.true("  live bridges", nb == (1 if ref > 0 else 0), "%g" % nb)


def check_weight(c, g):
    phi = W * M.RHO / RHO_L
    V = M.weight_pair_volume(M.mass(), W, M.mass(), W, RHO_L) if g == "pp" else M.weight_wall_volume(M.mass(), W, RHO_L)
    c.close("%s weight fraction: V = m w/rho_l equals phi V_p with phi = w rho_p/rho_l" % g, V, volume(g, phi), 1e-14)
    hc = M.rupture_distance(V, R, geometry=g)
    for frac in (0.3, 0.95):
        F_w, nb = static_force(g, frac * hc, "mikami_hysteresis off", weight=(W,), name="w%g" % frac)
        F_phi, _ = static_force(g, frac * hc, "mikami_hysteresis off", phi=(phi,), name="phi%g" % frac)
        c.close("%s liquidWeightFraction %g, h = %.2f h_c: = liquidContent %g [N]" % (g, W, frac, phi), F_w, F_phi, 1e-12)
        c.close("  vs the hand volume m w/rho_l [N]", F_w, M.force(frac * hc, V, R, geometry=g), 1e-6)
        c.true("  live bridges", nb == (2 if g == "pp" else 1), "%g" % nb)
    if g == "pp":
        # unequal pair: radii 0.5/0.3 mm, densities 2500/1500, w 1e-3/4e-3
        Ri, Rj, rj, wi, wj = R, 0.3e-3, 1500.0, 1e-3, 4e-3
        mi, mj = M.RHO * M.sphere_volume(Ri), rj * M.sphere_volume(Rj)
        V = M.weight_pair_volume(mi, wi, mj, wj, RHO_L)
        Reff = 2 * Ri * Rj / (Ri + Rj)
        gap = 0.3 * M.rupture_distance(V, Reff)
        F, _ = static_force("pp", gap, "mikami_hysteresis off", weight=(wi, wj), radii=(Ri, Rj), types=(1, 2),
                            densities=(M.RHO, rj), name="wunequal")
        c.close("pp weight fraction, unequal radii/densities/w: V = (m_i w_i + m_j w_j)/(2 rho_l) [N]", F,
                M.force(gap, V, Reff), 1e-6)
        # a wet and a dry type: half the liquid of the wet one
        V = M.weight_pair_volume(M.mass(), W, M.mass(), 0.0, RHO_L)
        gap = 0.3 * M.rupture_distance(V, R)
        F, _ = static_force("pp", gap, "mikami_hysteresis off", weight=(W, 0.0), types=(1, 2), name="wwetdry")
        c.close("pp weight fraction wet-dry: V = m w/(2 rho_l) [N]", F, M.force(gap, V, R), 1e-6)
    # errors
    log = static_force(g, 1e-6, weight=(W,), both=True, name="both", expect_error=True)
    c.true("%s liquidContent and liquidWeightFraction both defined: error names both" % g,
           "ERROR" in log and "liquidContent" in log and "liquidWeightFraction" in log and "one or the other" in log)
    log = static_force(g, 1e-6, weight=(1.2,), name="wbad", expect_error=True)
    c.true("%s liquidWeightFraction 1.2: error names the property and type" % g,
           "ERROR" in log and "liquidWeightFraction, atom type 1" in log)
    log = static_force(g, 1e-6, weight=(W,), density=0.0, name="rhobad", expect_error=True)
    c.true("%s liquidDensity 0: error names it" % g, "ERROR" in log and "liquidDensity is 0" in log)
    log = static_force(g, 1e-6, weight=(W,), density=None, name="rhomissing", expect_error=True)
    c.true("%s liquidWeightFraction without liquidDensity: error names liquidDensity" % g,
           "ERROR" in log and "liquidDensity" in log)
    lines = [l for l in L.header(wall="primitive" if g == "pw" else None) if "liquidContent" not in l]
    lines += L.atoms([(0, 0, 2 * R)]) + ["run 1"]
    _, log = L.run(lines, "neither", expect_error=True)
    c.true("%s neither property: the error names liquidContent" % g, "ERROR" in log and "liquidContent" in log)


def main(geometry):
    c = L.Checks()
    check_gap(c, geometry)
    check_overlap(c, geometry)
    check_wall_bounded(c, geometry)
    check_weight(c, geometry)
    c.finish()


if __name__ == "__main__":
    main(sys.argv[1])
