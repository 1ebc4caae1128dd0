#!/usr/bin/python3
"""Hard cases: each must either run stably (exit 0, every written field finite, particles
accounted for) or be stopped by the coupling guard with the right message (step, particle
or cell, quantity) after writing its last state - never a crash (signal), a hang (timeout)
or a silent NaN.

Usage: hardcases.py <case>     case: tight | dt5x | outlet | wet005 | angle40 | nangas
"""
import glob
import math
import os
import re
import subprocess
import sys
import time

sys.path.insert(0, os.path.join(os.environ["CFDDEM_ROOT"], "coupling", "tools"))
import casekit as ck

chk = ck.Checks()
TIMEOUT = 150


def column(case, Lx, Ly, Lz, cell, dt, N, endTime, U_in, atoms, d=0.001, rho=2500,
           kn=800.0, wet=None, force="couple/cfd/force/implicit", guard=None, extra="", writeInterval=None):
    """A box column, DEM box = mesh, particles of diameter d from `atoms` (LIGGGHTS lines)."""
    n = (max(1, round(Lx / cell)), max(1, round(Ly / cell)), round(Lz / cell))
    props = dict(demScript="in.liggghts", couplingInterval=N, voidage="divided", modelType="B")
    ck.box_case(case, (0, 0, 0), (Lx, Ly, Lz), n, U_in=(0, 0, U_in), deltaT=dt * N,
                endTime=endTime, writeInterval=writeInterval, coupling=props)
    if guard:
        with open(f"{case}/constant/couplingProperties", "a") as f:
            f.write("guard { " + " ".join(f"{k} {v};" for k, v in guard.items()) + " }\n")
    m_eff = rho * math.pi * d ** 3 / 6 / 2
    gn = 2 * 0.033518 * math.sqrt(kn / m_eff)          # restitution 0.9 (materials.liggghts)
    s = ck.dem_header((0, 0, 0), (Lx, Ly, Lz), dt, N, force=force)
    s = s.replace("kn peratomtypepair 1 800", f"kn peratomtypepair 1 {kn}")
    s = s.replace("kt peratomtypepair 1 228.6", f"kt peratomtypepair 1 {kn * 2 / 7}")
    s = s.replace("gamman peratomtypepair 1 2343.7", f"gamman peratomtypepair 1 {gn}")
    s = s.replace("gammat peratomtypepair 1 2343.7", f"gammat peratomtypepair 1 {gn}")
    coh = ""
    if wet:
        phi, theta = wet
        s = s.replace("pair_style gran model hooke/stiffness tangential history\n",
                      f"fix st all property/global surfaceTension scalar 0.073\n"
                      f"fix ca all property/global contactAngle peratomtype {theta}\n"
                      f"fix lc all property/global liquidContent peratomtype {phi}\n"
                      "pair_style gran model hooke/stiffness tangential history cohesion mikami\n")
        coh = " cohesion mikami"
    walls = "".join(f"fix w{i} all wall/gran model hooke/stiffness tangential history{coh} primitive type 1 {p}\n"
                    for i, p in enumerate(["xplane 0", f"xplane {Lx}", "yplane 0", f"yplane {Ly}", "zplane 0"]))
    s = s.replace("fix integr all nve/sphere\n", walls + "fix integr all nve/sphere\n")
    s += atoms + f"set group all diameter {d} density {rho}\n" + extra
    s += "thermo_style custom step atoms ke\nthermo 1000\n"
    ck.write(f"{case}/in.liggghts", s)
    ck.run(["blockMesh"], case, "log.blockMesh")


def lattice(spacing, lo, hi):
    return (f"lattice sc {spacing} origin 0.5 0.5 0.5\n"
            f"region pts block {lo[0]} {hi[0]} {lo[1]} {hi[1]} {lo[2]} {hi[2]} units box\n"
            "create_atoms 1 region pts units box\n")


def solve(case):
    t0 = time.time()
    try:
        p = subprocess.run([ck.build_bin("cfdDemFoam")], cwd=case, stdout=subprocess.PIPE,
                           stderr=subprocess.STDOUT, universal_newlines=True,
                           env=dict(os.environ, PWD=case), timeout=TIMEOUT)
        rc, out = p.returncode, p.stdout
    except subprocess.TimeoutExpired:
        rc, out = "timeout", ""
    open(f"{case}/log.cfdDemFoam", "w").write(out)
    return rc, out, time.time() - t0


def time_dirs(case):
    return sorted((d for d in os.listdir(case) if re.fullmatch(r"[0-9.e+-]+", d) and d != "0"), key=float)


def fields_finite(case, tdir):
    bad = []
    for f in ("U", "p", "voidfraction", "Ksl", "Us"):
        p = f"{case}/{tdir}/{f}"
        if os.path.exists(p) and re.search(r"\b(nan|inf)\b", open(p).read(), re.I):
            bad.append(f)
    return bad


def outcome(case, rc, out, sec, guard_rx=None, must_stop=False):
    """Common verdict: no crash/hang/silent NaN; stable or stopped by the guard."""
    chk.true(f"no hang: finished within {TIMEOUT} s", rc != "timeout", f"({sec:.1f} s)")
    chk.true("no crash: exit status is 0 or 1 (not a signal, not an uncaught abort)", rc in (0, 1), f"(exit {rc})")
    flat = re.sub(r"\s+", " ", out)
    g = re.search(r"cfdDem guard: (.*?) at DEM step (\d+) \(t = ([0-9.e+-]+) s\):(.*?) limits:", flat)
    if rc == 0:
        chk.true("stable run: not expected to be stopped", not must_stop)
        last = time_dirs(case)[-1]
        bad = fields_finite(case, last)
        chk.true(f"stable run: fields of the last time {last} finite", not bad, f"(non-finite: {bad})")
        return None
    if rc == 1:
        chk.true("stopped by the guard with step, place and quantity", g is not None,
                 f"('{g.group(0)[:200] if g else flat[-800:]}')")
        if g and guard_rx:
            chk.true(f"guard quantity matches /{guard_rx}/", re.search(guard_rx, g.group(1)) is not None, f"('{g.group(1)}')")
        if g and "not restartable" not in flat:
            t = g.group(3)
            chk.true(f"last state written: time folder {t} with finite fields and the LIGGGHTS restart",
                     os.path.isdir(f"{case}/{t}") and not fields_finite(case, t)
                     and os.path.exists(f"{case}/guard-{g.group(2)}.restart"))
        elif g:
            chk.true("non-finite state: particle dump written for inspection",
                     os.path.exists(f"{case}/guard-{g.group(2)}.dump"))
        return g
    return None


def atoms_in_log(case):
    """(first, last) atom count from LIGGGHTS' thermo output (log.liggghts)."""
    counts = [int(m.group(1)) for m in re.finditer(r"^\s+\d+\s+(\d+)\s+\S+\s*$", open(f"{case}/log.liggghts").read(), re.M)]
    return counts[0], counts[-1]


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
    chk.true("stopped at the first check (DEM step 0), before any step", g is not None and g.group(2) == "0")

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
    outcome(case, rc, out, sec, r"overlap|kinetic energy|CFL|NaN")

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
    outcome(case, rc, out, sec)
    n0, n1 = atoms_in_log(case)
    left = re.findall(r"(\d+) left in total", out)
    nleft = int(left[-1]) if left else 0
    print(f"particles: {n0} at start, {n1} in LIGGGHTS at the end, {nleft} counted leaving by the coupling")
    chk.true("particles left through the outlet", n1 < n0, f"({n0 - n1})")
    chk.true("every particle that left is counted once: start - end = counted", n0 - n1 == nleft, f"({n0 - n1} vs {nleft})")
    # every progress line: particles in the mesh + counted so far = start
    tally, bad = 0, []
    for line in out.splitlines():
        g = re.search(r"(\d+) left in total", line)
        if g:
            tally = int(g.group(1))
        g = re.search(r"cfdDem: t = (\S+) s,.* particles (\d+) \((\d+) outside the mesh\)", line)
        if g and int(g.group(2)) + int(g.group(3)) + tally != n0:
            bad.append((g.group(1), g.group(2), tally))
    chk.true("at every write: particles in the mesh + outside + counted leavers = start", not bad, f"({bad[:3]})")

elif which in ("wet005", "angle40"):
    # wet bed at the top of the regression's range, V^ = phi V_p/(pi R^3) = 4/3 phi = 0.05
    # (phi = 0.0375), or a 40 degree contact angle at phi = 1e-2; gas 1.6 m/s (the paper's)
    phi, theta = (0.0375, 0.0) if which == "wet005" else (1e-2, 40.0)
    column(case, 0.008, 0.008, 0.04, 0.004, 1e-6, 100, 0.03, 1.6,
           lattice(0.00105, (0.0005, 0.0005, 0.0005), (0.0075, 0.0075, 0.012)), wet=(phi, theta),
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
    if which == "wet005":
        chk.true("V^ = 0.05 is inside the regression's range: no range warning", "outside 1e-5 ... 0.05" not in log)
    else:
        chk.true("contact angle 40 degrees accepted with the plugin's theta > 0 warning",
                 re.search(r"WARNING: .*contactAngle > 0 \(up to 40 deg\)", log) is not None)

elif which == "nangas":
    # a corrupt gas state (U = 1e300 m/s in 0/U) must be stopped before a NaN travels
    column(case, 0.008, 0.008, 0.016, 0.004, 1e-6, 100, 2e-3, 0.0,
           lattice(0.002, (0.0005, 0.0005, 0.0005), (0.0075, 0.0075, 0.006)))
    s = re.sub(r"internalField uniform \([^)]*\);", "internalField uniform (0 0 1e300);", open(f"{case}/0/U").read())
    open(f"{case}/0/U", "w").write(s)
    rc, out, sec = solve(case)
    flat = re.sub(r"\s+", " ", out)
    chk.true("stopped (non-zero exit) within the time limit", rc not in (0, "timeout"), f"(exit {rc}, {sec:.1f} s)")
    chk.true("no crash by signal", rc in (1,), f"(exit {rc})")
    m = re.search(r"(non-finite drag for particle \d+[^:]*|cfdDem guard: [^:]*NaN/Inf[^:]*|cfdDem guard: fluid CFL = [0-9.e+]+ above the limit 1[^:]*)", flat)
    chk.true("message names the particle or cell and the quantity", m is not None, f"('{m.group(0)[:160] if m else flat[-600:]}')")
    chk.true("no NaN written to a time folder", all(not fields_finite(case, t) for t in time_dirs(case)))
else:
    raise SystemExit(f"unknown hard case {which}")
chk.done()
