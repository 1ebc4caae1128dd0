"""The user interface of cohesion mikami.

- every supported combination (model hooke|hooke/stiffness x tangential
  history|no_history x rolling_friction off|cdt|epsd2), pair and primitive wall:
  a wet elastic head-on collision returns impact energy minus rupture energy
  (to 1 %; no rotation, so the tangential and rolling models stay passive);
- an unsupported combination stops with a message listing the supported ones;
- the stock liggghts with LD_PRELOAD of the plugin gives the launcher's result;
- contactAngle > 0 warns; missing or bad properties and a primitive-wall skin
  below the rupture distance stop with a message naming the entry.
"""
import math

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
    c.true("surfaceTension -1: error names it", "ERROR" in log and "surfaceTension" in log)
    lines, _ = collision_script(skin=1e-5)
    _, log = L.run(lines, "skin", expect_error=True)
    c.true("skin 1e-5 m < pw rupture distance: error asks for a larger skin",
           "ERROR" in log and "neighbor" in log and "rupture distance" in log)
    c.finish()


if __name__ == "__main__":
    main()
