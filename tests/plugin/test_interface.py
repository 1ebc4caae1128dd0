"""The user interface of cohesion mikami.

- every supported combination (model hooke|hooke/stiffness x tangential
  history|no_history x rolling_friction off|cdt|epsd2), pair and primitive wall:
  a wet elastic head-on collision returns impact energy minus rupture energy
  (to 1 %; no rotation, so the tangential and rolling models stay passive);
- an unsupported combination stops with a message listing the supported ones;
- the stock liggghts with LD_PRELOAD of the plugin gives the launcher's result;
- contactAngle > 0 warns; missing or bad properties and a primitive-wall skin
  below the rupture distance stop with a message naming the entry;
- a wet wall under a dry pair style bridges the wall only (pp elastic, pw loses the
  rupture energy); a wet wall defined before the pair style gives the same run;
- a keyword without its value, or with a value it does not take, stops naming it.
"""
import math
import re

import liggghts_run as L
import mikami_reference as M

R = M.R
PHI = 1e-3
GAP0 = 2e-6


def collision_script(model="hooke/stiffness", tangential="history", rolling=None, **kw):
    m = M.mass()
    E_pp = M.rupture_energy(M.pair_volume(PHI, R, PHI, R), R)
    E_pw = M.rupture_energy(PHI * M.sphere_volume(R), R, geometry="pw")
    v_pp, v_pw = 1.5 * math.sqrt(2 * E_pp / (m / 2)), 1.5 * math.sqrt(2 * E_pw / m)
    kw.setdefault("phi", (PHI,))
    lines = L.header(dt=2e-7, wall="primitive", model=model, tangential=tangential,
                     rolling=rolling, keywords="mikami_hysteresis on", **kw)
    lines += L.atoms([(-(R + GAP0 / 2), 0, 2e-3), (R + GAP0 / 2, 0, 2e-3), (0, 2e-3, R + GAP0)])
    lines += ["velocity a1 set %r 0 0" % (v_pp / 2), "velocity a2 set %r 0 0" % (-v_pp / 2),
              "velocity a3 set 0 0 %r" % -v_pw]
    lines += L.monitor(3, every=500) + ["fix integr all nve/sphere", "run 6000"]
    expected = (0.25 * m * v_pp ** 2 - E_pp, 0.5 * m * v_pw ** 2 - E_pw)
    return lines, expected


def energies(row):
    m = M.mass()
    return 0.5 * m * (row["vx1"] ** 2 + row["vx2"] ** 2), 0.5 * m * row["vz3"] ** 2


def main():
    c = L.Checks()
    n = 0
    for model in ("hooke/stiffness", "hooke"):
        for tangential in ("history", "no_history"):
            for rolling in (None, "cdt", "epsd2"):
                n += 1
                lines, (E_pp, E_pw) = collision_script(model, tangential, rolling)
                runs, _ = L.run(lines, "combo%d" % n)
                end = runs[0][-1]
                ke_pp, ke_pw = energies(end)
                label = "%s %s %s" % (model, tangential, rolling or "off")
                c.close("%-34s pp rebound energy [J]" % label, ke_pp, E_pp, 0.01)
                c.close("%-34s pw rebound energy [J]" % label, ke_pw, E_pw, 0.01)
                c.true("  bridges ruptured at the end", end["nb"] == 0 and end["nw"] == 0)

    # the stock binary with the plugin preloaded
    lines, _ = collision_script()
    a, _ = L.run(lines, "launcher")
    b, _ = L.run(lines, "preload", preload=True)
    c.true("stock liggghts + LD_PRELOAD = launcher (bitwise)", a == b and len(a[0]) > 5)

    # unsupported combinations stop with the supported list
    for what, kw in (("pair", dict(model="hertz")), ("pair", dict(tangential="tan_luding"))):
        lines, _ = collision_script(**kw)
        _, log = L.run(lines, "unsupported", expect_error=True)
        c.true("%s %s: stops listing the supported combinations" % (what, kw),
               "cohesion mikami is not compiled for model" in log
               and "Supported: model hooke|hooke/stiffness" in log)
    lines, _ = collision_script()
    lines = [l.replace("primitive type 1", "primitive type 1") if not l.startswith("fix wall") else
             l.replace("model hooke/stiffness", "model hertz") for l in lines]
    _, log = L.run(lines, "unsupported_wall", expect_error=True)
    c.true("wall model hertz: stops listing the supported combinations",
           "cohesion mikami is not compiled for model hertz" in log)

    # contact angle > 0 warns: as printed, eq. (17)'s theta^2 term makes the force grow with the angle
    lines, _ = collision_script(theta=(20.0,))
    _, log = L.run(lines, "theta")
    c.true("contactAngle 20 deg: warning about eq. (17)", "WARNING" in log and "contactAngle > 0" in log)

    # bad input: clear message naming the entry
    lines, _ = collision_script()
    _, log = L.run([l for l in lines if "liquidContent" not in l], "noliquid", expect_error=True)
    c.true("missing liquidContent: error names it", "ERROR" in log and "liquidContent" in log)
    lines, _ = collision_script(phi=(-0.1,))
    _, log = L.run(lines, "negliquid", expect_error=True)
    c.true("liquidContent -0.1: error names file entry and type",
           "ERROR" in log and "liquidContent, atom type 1" in log)
    lines, _ = collision_script(gamma=-1.0)
    _, log = L.run(lines, "neggamma", expect_error=True)
    # the plugin's own message (the log echoes every input line, so the word alone proves nothing)
    c.true("surfaceTension -1: the plugin's error names the property, its value and the bound",
           "ERROR" in log and "surfaceTension is -1, need >= 0" in log)
    lines, _ = collision_script(skin=1e-5)
    _, log = L.run(lines, "skin", expect_error=True)
    c.true("skin 1e-5 m < pw rupture distance: error asks for a larger skin",
           "ERROR" in log and re.search(r"finds particles only within the neighbor skin \(1e-05\) of its surface, "
                                        r"less than the largest rupture distance \([0-9.e+-]+\): use neighbor", log) is not None)

    # a wet wall under a dry pair style (the walls' bridges only): the pair collision is
    # elastic and dry (its rebound keeps the impact energy), the wall's loses the rupture
    # energy; the walls then count no bridges, as the warning says
    lines, (E_pp, E_pw) = collision_script()
    impact_pp = E_pp + M.rupture_energy(M.pair_volume(PHI, R, PHI, R), R)
    dry = []
    for l in lines:
        if l.startswith("pair_style"):
            l = l.replace(" cohesion mikami mikami_hysteresis on", "")
        elif l.startswith("compute n"):
            continue
        elif l.startswith("thermo_style"):
            l = l.replace(" c_nb c_nw", "")
        dry.append(l)
    assert not any("cohesion mikami" in l for l in dry if l.startswith("pair_style"))
    runs, log = L.run(dry, "drypair_wetwall")
    ke_pp, ke_pw = energies(runs[0][-1])
    c.close("dry pair style, wet wall: pp rebound energy = impact energy [J]", ke_pp, impact_pp, 0.01)
    c.close("dry pair style, wet wall: pw rebound energy [J]", ke_pw, E_pw, 0.01)
    c.true("  ... warns that walls count bridges only with the mikami pair style",
           "walls count live bridges (f_liquidBridges[2]) only together with" in log)
    # the wet wall defined before the pair style: the same run, bit for bit
    lines, _ = collision_script()
    k = next(i for i, l in enumerate(lines) if l.startswith("pair_style"))
    w = next(i for i, l in enumerate(lines) if l.startswith("fix wall"))
    swapped = lines[:k] + [lines[w]] + lines[k:w] + lines[w + 1:]
    a, _ = L.run(lines, "order_pair_wall")
    b, _ = L.run(swapped, "order_wall_pair")
    c.true("wet wall defined before the pair style: the same run (bitwise)", a == b and len(a[0]) > 5)

    # values far from any liquid's warn (SI units): no force, mN/m, radians, other units
    for what, kw, edit, warning in (
            ("surfaceTension 0", dict(gamma=0.0), None, "surfaceTension 0: the bridges form and rupture but carry no force"),
            ("surfaceTension 73 (mN/m)", dict(gamma=73.0), None, "surfaceTension 73 N/m is above that of any liquid"),
            ("contactAngle 0.5236 (radians)", dict(theta=(0.5236,)), None, "the angle is read in degrees (a value in radians?)"),
            ("units cgs", {}, ("units si", "units cgs"), "units cgs: surfaceTension is read in N/m")):
        lines, _ = collision_script(**kw)
        if edit:
            lines = [l.replace(*edit) for l in lines]
        _, log = L.run(lines, "warn-" + what.split()[0] + str(len(what)))
        c.true("%s: warns" % what, "WARNING" in log and warning in log)
    lines, _ = collision_script()
    _, log = L.run(lines, "nowarn")
    c.true("the paper's values (0.073 N/m, 0 degrees, si): no warning", "WARNING" not in log)

    # keywords: a value missing at the end, a value not among those the keyword takes
    lines, _ = collision_script()
    bad = [("pair: mikami_gap without a value", "pair_style", " mikami_gap",
            "pair_style gran: cohesion mikami keyword mikami_gap needs a value"),
           ("wall: mikami_wall without a value", "fix wall", " mikami_wall",
            "fix wall/gran: cohesion mikami keyword mikami_wall needs a value"),
           ("pair: mikami_partners_every without a value", "pair_style", " mikami_partners on mikami_partners_every",
            "keyword mikami_partners_every needs a value"),
           ("pair: mikami_gap quarter", "pair_style", " mikami_gap quarter",
            "mikami_gap 'quarter': use full or half"),
           ("pair: mikami_hysteresis yes", "pair_style", " mikami_hysteresis yes",
            "mikami_hysteresis 'yes': use on or off"),
           ("wall: mikami_wall bound", "fix wall", " mikami_wall bound",
            "mikami_wall 'bound': use seed or bounded"),
           ("pair: mikami_partners_every abc", "pair_style", " mikami_partners on mikami_partners_every abc",
            "mikami_partners_every 'abc': not a number"),
           ("wall: mikami_partners on", "fix wall", " mikami_partners on",
            "mikami_partners and mikami_partners_every belong to the pair style")]
    for i, (what, start, extra, message) in enumerate(bad):
        script = [l + extra if l.startswith(start) else l for l in lines]
        _, log = L.run(script, "keyword%d" % i, expect_error=True)
        c.true("%s: refused, naming it" % what, "ERROR" in log and message in log)
    c.finish()


if __name__ == "__main__":
    main()
