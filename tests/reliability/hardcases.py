#!/usr/bin/python3
"""Hard cases: each must either run stably (exit 0, every written field finite, particles
accounted for) or be stopped by the coupling guard with the right message (step, particle
or cell, quantity) after writing its last state - never a crash (signal), a hang (timeout)
or a silent NaN.

Usage: hardcases.py <case>     case: tight | dt5x | outlet | wet005 | angle40 | nangas
"""
import math
import os
import re
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from rcase import ck, chk, column, lattice, solve, time_dirs, fields_finite, outcome, atoms_in_log

RHO_P_MASS = 2500 * math.pi * 0.001 ** 3 / 6     # mass of a 1 mm glass sphere [kg]

which = sys.argv[1]
case = ck.work_dir("hard-" + which)
print(f"[hard case {which}]")

if which == "tight":
    # simple cubic lattice of 1 mm spheres at 0.8 mm spacing: every neighbour pair overlaps
    # by 2R - a = 0.2 mm = 0.4 R; the guard's limit is 0.3 R -> stop at the first check
    a = 0.0008
    column(case, 0.008, 0.008, 0.016, 0.004, 1e-6, 100, 2e-3, 0.0,
           lattice(a, (0.0005, 0.0005, 0.0005), (0.0075, 0.0075, 0.006)), guard=dict(maxOverlapFraction=0.3))
    rc, out, sec = solve(case)
    g = outcome(case, rc, out, sec, r"overlap", must_stop=True)
    ref = (0.001 - a) / 0.0005
    m = re.search(r"overlap / smaller radius = ([0-9.e+-]+)", out)
    if m:
        chk.rel("overlap/R reported vs lattice geometry (2R - a)/R", float(m.group(1)), ref, 1e-6)
    else:
        chk.true("overlap value reported", False)
    chk.true("stopped at the first check (DEM step 0), before any step", g is not None and g[1] == "0")

elif which == "dt5x":
    # k = 800 N/m, m = 1.31e-6 kg: collision time t_c = pi sqrt(m_eff/k) = 9.0e-5 s; a usual
    # limit is dt <= t_c/5; dt = 5 x t_c/5 = t_c: omega dt = pi > 2, the explicit contact
    # integration is unstable. A loose lattice falls onto the floor under gas at 0.5 m/s.
    m_eff = 2500 * math.pi * 1e-9 / 6 / 2
    tc = math.pi * math.sqrt(m_eff / 800)
    dt = round(tc, 7)
    print(f"t_c = {tc:.4e} s, DEM dt = {dt:.3e} s (t_c/5 x 5)")
    column(case, 0.008, 0.008, 0.032, 0.004, dt, 2, 400 * dt * 2, 0.5,
           lattice(0.0012, (0.0005, 0.0005, 0.0005), (0.0075, 0.0075, 0.012)))
    rc, out, sec = solve(case)
    # unstable by construction: it must not run on; the overlaps grow step by step until the
    # guard's limit (0.3 R) is passed
    outcome(case, rc, out, sec, r"overlap / smaller radius = \S+ above the limit 0.3", must_stop=True)

elif which == "outlet":
    # 0.5 mm glass spheres, gas 5 m/s: terminal velocity (Di Felice at eps = 1) below 5 m/s,
    # so they are carried up and leave through the outlet (the DEM box ends there): each one
    # must be counted once, the run must go on cleanly.
    d = 0.0005
    mg = 2500 * math.pi * d ** 3 / 6 * 9.81 * (1 - ck.RHO_F / 2500)
    vt = ck.bisect(lambda v: ck.difelice_force(1.0, v, d / 2) - mg, 1e-3, 50)
    print(f"terminal velocity of a 0.5 mm sphere (Di Felice, eps = 1): {vt:.3f} m/s < 5 m/s")
    chk.true("terminal velocity below the gas velocity", vt < 5.0, f"({vt:.3f} m/s)")
    # the bed starts 9 mm below the outlet: carried up at about g, out within 0.08 s
    column(case, 0.005, 0.005, 0.04, 0.0025, 2e-6, 50, 0.08, 5.0,
           lattice(0.001, (0.0003, 0.0003, 0.025), (0.0047, 0.0047, 0.031)), d=d, writeInterval=0.005)
    rc, out, sec = solve(case)
    outcome(case, rc, out, sec, must_run=True)    # leaving particles are no reason to stop
    n0, n1 = atoms_in_log(case)
    left = re.findall(r"(\d+) left in total", out)
    nleft = int(left[-1]) if left else 0
    print(f"particles: {n0} at start, {n1} in LIGGGHTS at the end, {nleft} counted leaving by the coupling")
    chk.true("particles left through the outlet", n1 < n0, f"({n0 - n1})")
    chk.true("every particle that left is counted once: start - end = counted", n0 - n1 == nleft, f"({n0 - n1} vs {nleft})")
    # every progress line: particles in the mesh + counted so far = start
    tally, bad, lines = 0, [], 0
    for line in out.splitlines():
        g = re.search(r"(\d+) left in total", line)
        if g:
            tally = int(g.group(1))
        g = re.search(r"cfdDem: t = (\S+) s,.* particles (\d+) \((\d+) outside the mesh\)", line)
        if g:
            lines += 1
            if int(g.group(2)) + int(g.group(3)) + tally != n0:
                bad.append((g.group(1), g.group(2), tally))
    # (a progress line whose format changed would leave nothing to check)
    chk.true("at every write: particles in the mesh + outside + counted leavers = start",
             lines > 0 and not bad, f"({lines} progress lines; {bad[:3]})")

elif which == "wet005":
    # wet bed at the top of the regression's range, V^ = phi V_p/(pi R^3) = 4/3 phi = 0.05
    # (phi = 0.0375, contact angle 0), against the same bed dry: 1155 spheres of 1 mm in a
    # 16 x 8 mm column (lattice 1.05 mm, displaced at random by up to 0.02 mm), settled
    # without gas for 0.06 s, then the paper's 1.6 m/s (about 3 U_mf) for 0.12 s.  The dry
    # bed fluidizes: it expands (in this narrow column as a slug) and its particles move.
    # The wet one is defluidized: one agglomerate held by its bridges (and those to the
    # walls) against a gas pressure drop above its weight - it does not expand, hardly moves.
    T0, T1, TS = 0.06, 0.18, 0.02                   # gas from T0 to T1; TS: start-up left out
    DT, N = 1e-6, 100
    lat = lattice(0.00105, (0.0005, 0.0005, 0.0005), (0.0155, 0.0075, 0.012)) \
        + "displace_atoms all random 2e-5 2e-5 2e-5 15485863 units box\n"
    every = round(0.01 / DT)
    runs = {}
    for name, wet in (("wet", (0.0375, 0.0)), ("dry", None)):
        c = os.path.join(case, name)
        column(c, 0.016, 0.008, 0.048, 0.004, DT, N, T1, 1.6, lat, wet=wet, writeInterval=T0, thermo=10000)
        u = open(f"{c}/0/U").read().replace("internalField uniform (0 0 1.6);", "internalField uniform (0 0 0);").replace(
            "inlet  { type fixedValue; value uniform (0 0 1.6); }",
            f"inlet  {{ type uniformFixedValue; uniformValue table ((0 (0 0 0)) ({T0} (0 0 0)) ({T0 + 1e-9} (0 0 1.6)) (1 (0 0 1.6))); value uniform (0 0 0); }}")
        open(f"{c}/0/U", "w").write(u)
        with open(f"{c}/system/controlDict", "a") as f:     # inlet and outlet pressure every step
            f.write("functions\n{\n" + "".join(
                f"    p{side.capitalize()} {{ type surfaceFieldValue; libs (\"libfieldFunctionObjects.so\"); regionType patch;"
                f" name {side}; operation areaAverage; fields (p); writeFields false; log false; }}\n"
                for side in ("inlet", "outlet")) + "}\n")
        extra = f"dump st all custom {every} state.*.txt id x y z vx vy vz" + (" f_liquidBridges[1]" if wet else "") + "\n"
        if wet:
            # the live bridges at the end, pair by pair (touching pairs and bridged gaps)
            extra += (f"compute pairs all pair/gran/local id\n"
                      f"dump pl all local {round(T1 / DT)} pairs.*.txt c_pairs[1] c_pairs[2]\n")
        with open(f"{c}/in.liggghts", "a") as f:
            f.write(extra)
        rc, out, sec = solve(c, timeout=360)
        print(f"-- {name} bed")
        outcome(c, rc, out, sec, must_run=True, timeout=360)
        runs[name] = c

    def state(c, step):
        rows = [l.split() for l in open(f"{c}/state.{step}.txt").read().split("ITEM: ATOMS")[1].splitlines()[1:] if l.strip()]
        return {int(r[0]): [float(w) for w in r[1:]] for r in rows}

    def dp(c):
        """(time, inlet - outlet pressure [Pa]) every CFD step"""
        pin = {round(r[0], 9): r[1] for r in ck.read_table(f"{c}/postProcessing/pInlet/0/surfaceFieldValue.dat")}
        pout = {round(r[0], 9): r[1] for r in ck.read_table(f"{c}/postProcessing/pOutlet/0/surfaceFieldValue.dat")}
        return [(t, ck.RHO_F * (pin[t] - pout[t])) for t in sorted(pin) if t in pout]

    # the bed's buoyant weight per base area, W/A
    fig = {}
    for name, c in runs.items():
        s0 = state(c, round(T0 / DT))
        n = len(s0)
        WA = n * RHO_P_MASS * 9.81 * (1 - ck.RHO_F / 2500) / (0.016 * 0.008)
        z0 = sum(p[2] for p in s0.values()) / n
        zs, vs = [], []
        for k in range(round((T0 + TS) / DT), round(T1 / DT) + 1, every):
            st = state(c, k)
            zs.append(sum(p[2] for p in st.values()) / len(st))
            vs.append(math.sqrt(sum(p[3] ** 2 + p[4] ** 2 + p[5] ** 2 for p in st.values()) / len(st)))
        d = [v for t, v in dp(c) if t > T0 + TS + 1e-9]
        fig[name] = dict(n=n, z0=z0, zmax=max(zs) / z0, zmin=min(zs) / z0, v=sum(vs) / len(vs),
                         dp=sum(d) / len(d) / WA, dpmin=min(d) / WA, dpmax=max(d) / WA)
        f = fig[name]
        print(f"{name}: {n} particles, mean height {z0 * 1e3:.3f} mm at gas onset; from {T0 + TS:g} to {T1:g} s: mean height "
              f"{f['zmin']:.4f} ... {f['zmax']:.4f} x that, rms particle speed {f['v']:.2e} m/s, "
              f"pressure drop {f['dp']:.3f} W/A (range {f['dpmin']:.3f} ... {f['dpmax']:.3f}; W/A = {WA:.1f} Pa)")
    wet, dry = fig["wet"], fig["dry"]
    chk.true("dry bed fluidizes: its mean height rises by more than 20 % (the bed expands)", dry["zmax"] > 1.2, f"({dry['zmax']:.3f})")
    chk.true("wet bed does not expand: its mean height stays within 1 % (0.05 mm)",
             0.99 < wet["zmin"] and wet["zmax"] < 1.01, f"({wet['zmin']:.4f} ... {wet['zmax']:.4f})")
    chk.true("wet bed hardly moves: rms particle speed below 5 % of the dry bed's", wet["v"] < 0.05 * dry["v"],
             f"({wet['v']:.2e} vs {dry['v']:.2e} m/s)")
    chk.true("wet bed held against a gas pressure drop above its weight (dP > W/A at every step)", wet["dpmin"] > 1.0,
             f"({wet['dpmin']:.3f} W/A)")
    # agglomerates: connected groups of the live-bridge network (union-find over the pairs)
    end = state(runs["wet"], round(T1 / DT))
    nb = [p[6] for p in end.values()]
    mean = sum(nb) / len(nb)
    pl = open(f"{runs['wet']}/pairs.{round(T1 / DT)}.txt").read().split("ITEM: ENTRIES")[1].splitlines()[1:]
    pairs = [(int(float(l.split()[0])), int(float(l.split()[1]))) for l in pl if l.strip()]
    root = {i: i for i in end}

    def find(i):
        while root[i] != i:
            root[i] = root[root[i]]
            i = root[i]
        return i
    for i, j in pairs:
        root[find(i)] = find(j)
    sizes = {}
    for i in end:
        sizes[find(i)] = sizes.get(find(i), 0) + 1
    big = sorted(sizes.values(), reverse=True)
    print(f"wet bed at {T1:g} s: {mean:.2f} live particle-particle bridges per particle (f_liquidBridges), "
          f"{len(pairs)} bridged pairs (pair/gran/local: 2 x pairs / particles = {2 * len(pairs) / len(end):.2f}); "
          f"agglomerates {len(big)}, the largest {big[:3]} particles")
    chk.true("the two counts of live bridges agree (per-particle counter = 2 x bridged pairs)",
             abs(sum(nb) - 2 * len(pairs)) < 0.5, f"({sum(nb):.0f} vs {2 * len(pairs)})")
    chk.true("wet bed bridged: >= 3 live bridges per particle", mean >= 3, f"({mean:.2f})")
    chk.true("wet bed is one agglomerate: the largest bridged group holds >= 99 % of the particles",
             big[0] >= 0.99 * len(end), f"({big[0]} of {len(end)})")
    log = open(f"{runs['wet']}/log.liggghts").read()
    chk.true("V^ = 0.05 is inside the regression's range: no range warning", "outside 1e-5 ... 0.05" not in log)

elif which == "angle40":
    # wet bed with a 40 degree contact angle at phi = 1e-2; gas 1.6 m/s (the paper's), 0.03 s
    column(case, 0.008, 0.008, 0.04, 0.004, 1e-6, 100, 0.03, 1.6,
           lattice(0.00105, (0.0005, 0.0005, 0.0005), (0.0075, 0.0075, 0.012)), wet=(1e-2, 40.0),
           writeInterval=0.01)
    steps = round(0.03 / 1e-6)
    with open(f"{case}/in.liggghts", "a") as f:
        f.write(f"dump br all custom {steps} bridges.*.txt id z f_liquidBridges[1]\n")
    rc, out, sec = solve(case)
    outcome(case, rc, out, sec)
    # liquid bridges at the end (each counted by both partners): the wet bed is held together
    rows = [l.split() for l in open(f"{case}/bridges.{steps}.txt").read().split("ITEM: ATOMS")[1].splitlines()[1:] if l.strip()]
    nb = [float(r[2]) for r in rows]
    mean = sum(nb) / len(nb)
    print(f"live particle-particle bridges per particle at 0.03 s: {mean:.2f} ({sum(1 for b in nb if b > 0)} of {len(nb)} particles bridged)")
    chk.true("liquid bridges hold the wet bed: >= 1 live bridge per particle on average", mean >= 1.0, f"({mean:.2f})")
    log = open(f"{case}/log.liggghts").read()
    chk.true("contact angle 40 degrees accepted with the plugin's theta > 0 warning",
             re.search(r"WARNING: .*contactAngle > 0 \(up to 40 deg\)", log) is not None)

elif which == "nangas":
    # a corrupt gas state must be stopped before a NaN travels: U = 300 m/s in 0/U (below
    # the speed of sound, so read; CFL 300 x 1e-4 / 0.004 = 7.5) by the guard at the first
    # coupling; U = 1e300 m/s (which overflowed the pressure solver) when 0/U is read
    column(case, 0.008, 0.008, 0.016, 0.004, 1e-6, 100, 2e-3, 0.0,
           lattice(0.002, (0.0005, 0.0005, 0.0005), (0.0075, 0.0075, 0.006)))
    u0 = open(f"{case}/0/U").read()
    for speed, rx in (("300", r"cfdDem guard: fluid CFL = (7\.5|7\.4999\d*) above the limit 1 at DEM step 0 \(t = 0 s\): cell \d+"),
                      ("1e300", r"0/U: cell 0 has \(0 0 1e\+300\): a gas velocity above the speed of sound")):
        open(f"{case}/0/U", "w").write(re.sub(r"internalField uniform \([^)]*\);", f"internalField uniform (0 0 {speed});", u0))
        rc, out, sec = solve(case)
        flat = re.sub(r"\s+", " ", out)
        chk.true(f"U = {speed} m/s: stopped (non-zero exit) within the time limit", rc not in (0, "timeout"), f"(exit {rc}, {sec:.1f} s)")
        chk.true(f"U = {speed} m/s: no crash by signal", rc in (1,), f"(exit {rc})")
        m = re.search(rx, flat)
        chk.true(f"U = {speed} m/s: the message names the cell and the quantity", m is not None,
                 f"('{m.group(0)[:160] if m else flat[-600:]}')")
        chk.true(f"U = {speed} m/s: no NaN written to a time folder", all(not fields_finite(case, t) for t in time_dirs(case)))
else:
    raise SystemExit(f"unknown hard case {which}")
chk.done()
