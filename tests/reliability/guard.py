#!/usr/bin/python3
"""The coupling guard's checks that need a run which goes wrong on purpose, each asserting
the stop message (quantity, DEM step, particle) and the last state written, and that the
last state of a finite stop is a checkpoint a run continues from.

Usage: guard.py <check>
  kejump : every particle gets a legitimate kick (LIGGGHTS fix addforce, one DEM step)
           of dv = 10 m/s inside a coupling interval; the guard must stop at the next
           exchange on the kinetic-energy jump, E_now / max(E_before, E(all at 0.1 m/s))
           = (dv / 0.1 m/s)^2 = 1e4 > 1e3.  Control: the same kick under
           maxKineticEnergyJump 2e4 runs on.  The guard's checkpoint is continued.
  nan    : one particle's velocity made NaN at the last DEM step of an interval by fix
           addforce with a LIGGGHTS variable, (1 + (step == 2100))^v_nan - 1, v_nan a string
           variable "nan" (a quiet NaN: no floating-point trap; pow(1, NaN) = 1 at the
           other steps): the guard must name the particle id and the quantity before the
           NaN is located or enters the drag, also with guard { active false; }, and write
           no non-finite time folder
  restart: the inlet gas velocity steps from 0.5 to 4 m/s: the guard stops on the fluid
           CFL (interstitial, as the solver's Courant number, which it must equal) and
           writes a checkpoint at the particles' time; continued from it with a quarter of
           the CFD time step (couplingInterval 500 -> 125) the run goes on to the end
"""
import math
import os
import re
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from rcase import (ck, chk, column, lattice, solve, time_dirs, outcome, thermo, continue_case,
                   set_end)

which = sys.argv[1]
work = ck.work_dir("guard-" + which)
print(f"[guard check {which}]")

# a settling bed: 392 spheres of 1 mm (7 x 7 x 8 lattice, 1.05 mm), 8 x 8 x 24 mm, 4 mm cells,
# DEM dt 1e-6 s, couplingInterval 100 (CFD dt 1e-4 s), gas 0.5 m/s
D, RHO, DT, N = 0.001, 2500.0, 1e-6, 100
BED = lattice(0.00105, (0.0005, 0.0005, 0.0005), (0.0075, 0.0075, 0.0082))
MP = RHO * math.pi * D ** 3 / 6                      # particle mass [kg]


def bed(case, endTime, extra="", guard=None, U_in=0.5, cell=0.004, n=N, H=0.024, writeInterval=None):
    column(case, 0.008, 0.008, H, cell, DT, n, endTime, U_in, BED, d=D, rho=RHO,
           extra=extra, guard=guard, thermo=n, writeInterval=writeInterval, restartable=True)


def first_time_step(out):
    m = re.search(r"^Time = (\S+)", out, re.M)
    return float(m.group(1)) if m else None


if which == "kejump":
    DV, KICK = 10.0, 2050                            # dv [m/s] in the z direction at DEM step 2050
    F = MP * DV / DT                                 # one step of F gives dv = F dt / m
    kick = (f'variable fkick equal "(step=={KICK})*{F!r}"\n'
            "fix kick all addforce 0 0 v_fkick\n")
    stop_step = (KICK // N + 1) * N                  # the next exchange
    ref = (DV / 0.1) ** 2                            # E_now / E_floor with every particle at ~dv
    print(f"kick: F = {F:.4g} N on every particle for one DEM step {KICK} -> dv = {DV} m/s; "
          f"expected stop at the exchange of DEM step {stop_step}, E jump ~ (dv/0.1)^2 = {ref:g}")
    case = os.path.join(work, "kick")
    bed(case, 0.004, kick)
    rc, out, sec = solve(case)
    g = outcome(case, rc, out, sec, r"^kinetic energy jump", must_stop=True)
    tck = None
    if g:
        quantity, step, t, where, state = g
        chk.true(f"stopped at the exchange right after the kick: DEM step {stop_step}", int(step) == stop_step, f"(step {step})")
        chk.true(f"time of the stop = DEM step x dt = {stop_step * DT:g} s", abs(float(t) - stop_step * DT) < 1e-12, f"(t = {t})")
        value = float(re.search(r"= ([0-9.e+-]+) above the limit 1000", quantity).group(1))
        # independent: LIGGGHTS' own kinetic energy (compute ke) at the two exchanges
        th = thermo(case)
        n0 = th[0][0]
        Efloor = 0.5 * MP * n0 * 0.1 ** 2
        Ebefore, Enow = th[stop_step - N][1], th[stop_step][1]
        print(f"LIGGGHTS ke: {Ebefore:.6g} J at step {stop_step - N}, {Enow:.6g} J at step {stop_step}; "
              f"E(all at 0.1 m/s) = {Efloor:.6g} J ({n0} particles)")
        chk.rel("guard's E jump vs LIGGGHTS' ke(now) / max(ke(before), E floor)", value, Enow / max(Ebefore, Efloor), 1e-9)
        chk.rel("guard's E jump vs (dv / 0.1 m/s)^2 (every particle kicked by dv)", value, ref, 0.02)
        tck = t if state.startswith(f"checkpoint {t}/") else None
    # control: the same kick, a limit above the jump: runs on to the end
    ctrl = os.path.join(work, "kick-limit-2e4")
    bed(ctrl, 0.0025, kick, guard=dict(maxKineticEnergyJump=2e4))
    rc2, out2, sec2 = solve(ctrl)
    print("control: the same kick under maxKineticEnergyJump 2e4")
    outcome(ctrl, rc2, out2, sec2, must_run=True)
    # the guard's checkpoint continues: the same limits, the kick is in the past (finite
    # fields at the stop: its last state must be a checkpoint)
    chk.true("the guard's last state is a checkpoint to continue from", tck is not None)
    if g and tck:
        c = continue_case(case, "continued", lambda c: set_end(c, 0.0025))
        rc3, out3, sec3 = solve(c)
        print(f"continued from the guard's checkpoint {tck}/ to 0.0025 s")
        outcome(c, rc3, out3, sec3, must_run=True)
        chk.true(f"continued run reports the checkpoint it starts from ({tck}/liggghts.restart)",
                 re.search(rf"restart from checkpoint \S*/{re.escape(tck)}/liggghts.restart", out3) is not None)
        t1 = first_time_step(out3)
        chk.true(f"its first time step is {tck} + dt", t1 is not None and abs(t1 - (float(tck) + DT * N)) < 1e-12, f"({t1})")
        th3 = thermo(c)
        chk.true(f"LIGGGHTS continues from DEM step {stop_step}", min(th3) == stop_step, f"(first step {min(th3)})")
        # the continued run skips the gas solution of the stop's step (the guard stopped
        # before it): its particles must follow the uninterrupted control run closely
        thc = thermo(ctrl)
        end = max(th3)
        print(f"kinetic energy at step {end}: continued {th3[end][1]:.8g} J, uninterrupted control {thc[end][1]:.8g} J")
        chk.rel("continued run's kinetic energy at 0.0025 s vs the uninterrupted control run", th3[end][1], thc[end][1], 1e-3)

elif which == "nan":
    PID, STEP = 137, 2100                            # particle id, DEM step (last of an interval)
    nan = ("group victim id 137\n"
           "variable nan string nan\n"
           f'variable fnan equal "(1+(step=={STEP}))^v_nan-1"\n'
           "fix nan victim addforce v_fnan 0 0\n")
    for label, guard in (("guard on", None), ("guard { active false; }", dict(active="false"))):
        case = os.path.join(work, "active" if guard is None else "inactive")
        bed(case, 0.004, nan, guard=guard)
        rc, out, sec = solve(case)
        print(f"-- {label}")
        g = outcome(case, rc, out, sec, r"^NaN/Inf particle velocity$", must_stop=True)
        if not g:
            continue
        quantity, step, t, where, state = g
        chk.true(f"names the particle: 'particle {PID}'", re.fullmatch(rf"\s*particle {PID}\s*", where) is not None, f"('{where.strip()}')")
        chk.true(f"at the exchange of DEM step {STEP} (t = {STEP * DT:g} s)", int(step) == STEP and abs(float(t) - STEP * DT) < 1e-12, f"(step {step}, t {t})")
        chk.true("before the NaN was located or entered the drag (no 'non-finite drag' stop)", "non-finite drag" not in out)
        rows = [l.split() for l in open(f"{case}/guard-{STEP}.dump").read().split("ITEM: ATOMS")[1].splitlines()[1:] if l.strip()]
        bad = sorted(int(r[0]) for r in rows if any(not math.isfinite(float(w)) for w in r[2:]))
        chk.true(f"dump guard-{STEP}.dump: particle {PID} alone non-finite, its vx NaN",
                 bad == [PID] and any(int(r[0]) == PID and math.isnan(float(r[5])) for r in rows), f"(non-finite: {bad})")
        chk.true("no time folder written after the start", time_dirs(case) == [], f"({time_dirs(case)})")

elif which == "restart":
    # 2 mm cells, couplingInterval 500: CFD dt 5e-4 s; fluid CFL ~ (U/eps) dt / dx
    N1, N2, TJ, TEND = 500, 125, 0.004, 0.008
    case = os.path.join(work, "step")
    bed(case, TEND, cell=0.002, n=N1, U_in=0.5, writeInterval=0.002)
    u = open(f"{case}/0/U").read().replace(
        "inlet  { type fixedValue; value uniform (0 0 0.5); }",
        f"inlet  {{ type uniformFixedValue; uniformValue table ((0 (0 0 0.5)) ({TJ} (0 0 0.5)) ({TJ + 1e-9} (0 0 4)) (1 (0 0 4))); value uniform (0 0 0.5); }}")
    open(f"{case}/0/U", "w").write(u)
    print(f"inlet 0.5 m/s, 4 m/s from t = {TJ} s; CFD dt {N1 * DT:g} s on 2 mm cells: fluid CFL 4 m/s x dt / 2 mm = 1 in the freeboard, more in the bed")
    rc, out, sec = solve(case)
    g = outcome(case, rc, out, sec, r"^fluid CFL", must_stop=True)
    tck = None
    if g:
        quantity, step, t, where, state = g
        co = float(re.search(r"= ([0-9.e+-]+) above", quantity).group(1))
        # the solver's own Courant number of the last gas solution, printed before the step
        head = out[:out.index("cfdDem guard:")]
        cos = re.findall(r"Courant Number mean: \S+ max: (\S+)", head)
        chk.rel("guard's fluid CFL vs the solver's Courant number (max) of the same gas state", co, float(cos[-1]), 1e-9)
        chk.true(f"stopped on the first gas state after the step to 4 m/s (t = {TJ} s + dt): DEM step = t / dt",
                 abs(float(t) - (TJ + N1 * DT)) < 1e-12 and int(step) == round(float(t) / DT), f"(t = {t}, step {step})")
        chk.true("names the cell", re.search(r"cell \d+", where) is not None, f"('{where.strip()}')")
        tck = t if state.startswith(f"checkpoint {t}/") else None
    chk.true("the guard's last state is a checkpoint to continue from", tck is not None)

    if tck:
        def gentler(c):
            cd = open(f"{c}/system/controlDict").read().replace(f"deltaT {N1 * DT}", f"deltaT {N2 * DT}")
            open(f"{c}/system/controlDict", "w").write(cd)
            for f, a, b in (("constant/couplingProperties", f"couplingInterval {N1};", f"couplingInterval {N2};"),
                            ("in.liggghts", f"couple_every {N1} ", f"couple_every {N2} "),
                            ("in.liggghts", f"thermo {N1}\n", f"thermo {N2}\n")):
                txt = open(f"{c}/{f}").read()
                assert a in txt, (f, a)
                open(f"{c}/{f}", "w").write(txt.replace(a, b))
        c = continue_case(case, "gentler", gentler)
        rc2, out2, sec2 = solve(c)
        print(f"continued from the guard's checkpoint {tck}/ with couplingInterval {N2} (CFD dt {N2 * DT:g} s)")
        outcome(c, rc2, out2, sec2, must_run=True)
        chk.true(f"continued run reports the checkpoint it starts from ({tck}/liggghts.restart)",
                 re.search(rf"restart from checkpoint \S*/{re.escape(tck)}/liggghts.restart", out2) is not None)
        chk.true("with the checkpoint's coupling forces", "coupling forces restored from the checkpoint" in out2)
        t1 = first_time_step(out2)
        chk.true(f"its first time step is {tck} + {N2 * DT:g} s", t1 is not None and abs(t1 - (float(tck) + N2 * DT)) < 1e-12, f"({t1})")
        th = thermo(c)
        chk.true(f"LIGGGHTS continues from DEM step {round(float(tck) / DT)}", th and min(th) == round(float(tck) / DT), f"({min(th) if th else None})")
        last = re.findall(r"^Time = (\S+)", out2, re.M)
        chk.true(f"reaches the end time {TEND} s (last time step; LIGGGHTS at step {round(TEND / DT)})",
                 last and abs(float(last[-1]) - TEND) < 1e-12 and th and max(th) == round(TEND / DT),
                 f"({last[-1] if last else None}, step {max(th) if th else None})")
        if th:
            n0, n1 = th[min(th)][0], th[max(th)][0]
            chk.true("every particle still there", n0 == n1 == 392, f"({n0} -> {n1})")
        cos = [float(x) for x in re.findall(r"Courant Number mean: \S+ max: (\S+)", out2)]
        chk.true("continued run: its Courant numbers are in the log", bool(cos))
        if cos:
            print(f"fluid CFL (OpenFOAM's Courant number) of the continued run: max {max(cos):.3g}")
            chk.below("continued run: largest fluid CFL (limit 1)", max(cos), 1.0)
else:
    raise SystemExit(f"unknown guard check {which}")
chk.done()
