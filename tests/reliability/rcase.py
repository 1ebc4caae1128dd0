"""Small coupled cases and verdicts shared by the reliability tests (hardcases.py, guard.py):
a box column whose DEM box is the mesh, run by cfdDemFoam, and the guard's message parsed."""
import math
import os
import re
import subprocess
import sys
import time

sys.path.insert(0, os.path.join(os.environ["CFDDEM_ROOT"], "tools"))
from cfddem.case import casekit as ck

chk = ck.Checks()
# wall-clock limit of one solver run [s]; CFDDEM_TIMEOUT_SCALE stretches every limit on a
# machine busy with other work (the ctest TIMEOUT then needs --timeout too)
SCALE = float(os.environ.get("CFDDEM_TIMEOUT_SCALE", "1"))
TIMEOUT = 150

# the guard's stop message, whitespace flattened: quantity, DEM step, time, where, last state
GUARD_RX = re.compile(r"cfdDem guard: (.*?) at DEM step (\d+) \(t = ([0-9.e+-]+) s\):(.*?) limits:.*?last state: (.*?)(?: From function | --> | FOAM exiting|$)")


def column(case, Lx, Ly, Lz, cell, dt, N, endTime, U_in, atoms, d=0.001, rho=2500,
           kn=800.0, wet=None, force="couple/cfd/force/implicit", guard=None, extra="", writeInterval=None,
           thermo=1000, restartable=False):
    """A box column, DEM box = mesh, particles of diameter d from `atoms` (LIGGGHTS lines).
    restartable: the script reads the LIGGGHTS restart of a checkpoint when the coupling
    gives it one (cfdDemRestart 1), else creates the box and the particles."""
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
    create = atoms + f"set group all diameter {d} density {rho}\n"
    if restartable:
        s = s.replace("create_box 1 domain\n",
                      'if "${cfdDemRestart} == 1" then "read_restart ${cfdDemRestartFile}" else "create_box 1 domain"\n')
        create = 'if "${cfdDemRestart} == 0" then ' + " ".join(f'"{l}"' for l in create.splitlines()) + "\n"
    s += create + extra
    s += f"compute kin all ke\nthermo_style custom step atoms c_kin\nthermo_modify format float %.17g\nthermo {thermo}\n"
    ck.write(f"{case}/in.liggghts", s)
    ck.run(["blockMesh"], case, "log.blockMesh")


def lattice(spacing, lo, hi):
    return (f"lattice sc {spacing} origin 0.5 0.5 0.5\n"
            f"region pts block {lo[0]} {hi[0]} {lo[1]} {hi[1]} {lo[2]} {hi[2]} units box\n"
            "create_atoms 1 region pts units box\n")


def cpu_seconds():
    """CPU time [s] of the finished child processes so far (user + system)"""
    import resource
    r = resource.getrusage(resource.RUSAGE_CHILDREN)
    return r.ru_utime + r.ru_stime


def solve(case, log="log.cfdDemFoam", timeout=TIMEOUT):
    t0, c0 = time.time(), cpu_seconds()
    timeout *= SCALE
    try:
        p = subprocess.run([ck.build_bin("cfdDemFoam")], cwd=case, stdout=subprocess.PIPE,
                           stderr=subprocess.STDOUT, universal_newlines=True,
                           env=dict(os.environ, PWD=case), timeout=timeout)
        rc, out = p.returncode, p.stdout
    except subprocess.TimeoutExpired:
        rc, out = "timeout", ""
    open(f"{case}/{log}", "w").write(out)
    print(f"cfdDemFoam in {os.path.basename(case)}: {time.time() - t0:.1f} s wall, {cpu_seconds() - c0:.1f} s CPU")
    return rc, out, time.time() - t0


def time_dirs(case):
    return sorted((d for d in os.listdir(case) if re.fullmatch(r"[0-9.e+-]+", d) and d != "0"), key=float)


def fields_finite(case, tdir):
    """the fields of case/tdir with NaN or Inf (empty: all finite)"""
    bad = []
    for f in ("U", "p", "voidfraction", "Ksl", "Us"):
        p = f"{case}/{tdir}/{f}"
        if os.path.exists(p) and re.search(r"\b(nan|inf)\b", open(p).read(), re.I):
            bad.append(f)
    return bad


def guard_message(out):
    """(quantity, DEM step, time name, where, last state) of the guard's stop, or None"""
    g = GUARD_RX.search(re.sub(r"\s+", " ", out))
    return g.groups() if g else None


def outcome(case, rc, out, sec, guard_rx=None, must_stop=False, must_run=False, timeout=TIMEOUT):
    """Common verdict: no crash/hang/silent NaN; stable or stopped by the guard after
    writing its last state (a checkpoint when finite, a particle dump when not)."""
    chk.true(f"no hang: finished within {timeout * SCALE:g} s", rc != "timeout", f"({sec:.1f} s)")
    chk.true("no crash: exit status is 0 or 1 (not a signal, not an uncaught abort)", rc in (0, 1), f"(exit {rc})")
    g = guard_message(out)
    if rc == 0:
        chk.true("stable run: not expected to be stopped", not must_stop)
        last = time_dirs(case)[-1]
        bad = fields_finite(case, last)
        chk.true(f"stable run: fields of the last time {last} finite", not bad, f"(non-finite: {bad})")
        return None
    if rc == 1:
        if must_run:
            chk.true("expected to run on, not to be stopped", False, f"('{g[0] if g else ''}')")
        flat = re.sub(r"\s+", " ", out)
        chk.true("stopped by the guard with step, place and quantity", g is not None,
                 f"('{' | '.join(g)[:240] if g else flat[-800:]}')")
        if g and guard_rx:
            chk.true(f"guard quantity matches /{guard_rx}/", re.search(guard_rx, g[0]) is not None, f"('{g[0]}')")
        if g:
            check_last_state(case, g)
        return g
    return None


def check_last_state(case, g):
    """the guard's last state as its message says: a checkpoint <t>/ (finite fields and
    liggghts.restart), a particle dump when non-finite or when nothing had run"""
    quantity, step, t, where, state = g
    if "not restartable" in state or state.startswith("none new"):
        chk.true(f"particle dump guard-{step}.dump written for inspection", os.path.exists(f"{case}/guard-{step}.dump"))
        chk.true("no time folder with non-finite fields", all(not fields_finite(case, d) for d in time_dirs(case)))
        return None
    m = re.match(r"checkpoint (\S+)/", state)
    ok = m is not None and m.group(1) == t
    chk.true(f"last state: checkpoint {t}/ named in the message, at the time of the stop", ok, f"('{state[:120]}')")
    if ok:
        chk.true(f"checkpoint {t}/ holds finite gas fields and liggghts.restart (complete, no .tmp)",
                 os.path.isdir(f"{case}/{t}") and not fields_finite(case, t)
                 and os.path.exists(f"{case}/{t}/liggghts.restart")
                 and not os.path.exists(f"{case}/{t}/liggghts.restart.tmp"))
    return t if ok else None


def atoms_in_log(case):
    """(first, last) atom count from LIGGGHTS' thermo output (log.liggghts)."""
    counts = [int(m.group(1)) for m in re.finditer(r"^\s+\d+\s+(\d+)\s+\S+\s*$", open(f"{case}/log.liggghts").read(), re.M)]
    return counts[0], counts[-1]


def thermo(case, log="log.liggghts"):
    """{step: (atoms, kinetic energy [J])} from LIGGGHTS' thermo lines (step atoms c_kin)"""
    rows = {}
    for m in re.finditer(r"^\s+(\d+)\s+(\d+)\s+(\S+)\s*$", open(f"{case}/{log}").read(), re.M):
        rows[int(m.group(1))] = (int(m.group(2)), float(m.group(3)))
    return rows


def set_end(case, endTime):
    """endTime and writeInterval of case/system/controlDict"""
    cd = open(f"{case}/system/controlDict").read()
    cd = re.sub(r"endTime [^;]+;", f"endTime {endTime};", cd)
    cd = re.sub(r"writeInterval [^;]+;", f"writeInterval {endTime};", cd)
    open(f"{case}/system/controlDict", "w").write(cd)


def continue_case(src, name, edit=None):
    """a copy of case src continued from its latest time folder (startFrom latestTime);
    edit(case) may change settings before the run"""
    import shutil
    c = os.path.join(os.path.dirname(src), name)
    shutil.rmtree(c, ignore_errors=True)
    shutil.copytree(src, c, ignore=shutil.ignore_patterns("log.*", "guard-*", "dump.*", "bridges.*"))
    cd = open(f"{c}/system/controlDict").read().replace("startFrom startTime", "startFrom latestTime")
    open(f"{c}/system/controlDict", "w").write(cd)
    if edit:
        edit(c)
    return c
