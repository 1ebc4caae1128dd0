#!/usr/bin/python3
"""The paper's bed: wall time per simulated second (issue 15), measured against the build
before the speed work in the same invocation, on the same developed bed.

    paper_speed.py [--repeats 3] [--base <commit>] [--levers] [--only name,...]

1. A developed bed: the paper's dry case (cases/fluidized-bed-dry) at the chosen setting,
   run from its settled bed through 0.3 s of gas; its LIGGGHTS checkpoint at 0.3 s is the
   restart every measurement starts from (build/paper-speed/developed.restart, kept).
2. The build before this issue: the repository at --base (default: the commit recorded in
   BASE below), checked out and built in build/paper-speed/base-<commit>/ (kept).
3. Each measurement is a run folder made by that build's own case scripts (Allrun
   --prepare; a token settling of 1e-4 s, then the particles replaced by the developed
   bed), run for WARMUP + window s of gas; the wall time between the log's "Time =" lines
   at WARMUP and at the end, over the simulated time between them. Best of --repeats,
   the repeats of all runs interleaved (the machine is shared: ratios within one round).
   The gas starts from rest on the developed particles: WARMUP (5 ms, 50 CFD steps at
   1e-4 s) lets it settle into the bed's pressure field before the window.
4. --levers: the DEM levers one by one (neighbour skin, neighbour checks, atom sorting,
   walls, dumps), each against the case's DEM script in the same round; --variant wet
   measures them on the paper's wet bed (phi 1e-3) on the same particles.
5. --contention: what a second busy core costs one run: serial alone, two serial copies at
   once, np 2 (paper-contention.json).
6. --wet-split: the dry and the wet bed, serial and np 2: how much of the wet/dry ratio is
   the wet bed's work and how much np 2 loses on it (paper-wet-split.json, .png).
7. --gas-profile: the dry bed serial and at np 2 with OpenFOAM's profiling switched on: each
   part of the solver's step (the particles, the gas's momentum, its pressure correctors and
   their pressure solves) on every rank, and how well each scales (paper-gas-profile.json).
   With --half-cells also a serial run on 8 mm cells (16 x 2 x 100, the 3,200 cells of one
   rank at np 2): what of np 2's loss is work that does not halve with the cells and what is
   the parallel run's own (paper-gas-profile-half-cells.json).
8. --against COMMIT: a code lever: this build against the build of COMMIT (built as the
   base is), serial and np 2 at the chosen setting, interleaved rounds, each build on its
   own run folder of the same restart; the last round's output files compared byte for
   byte (paper-against-COMMIT.json, .png).
9. --developed-beds RUN@T ...: the beds of finished runs of the paper's cases (a run folder
   and its checkpoint T s of gas), each from its run's own LIGGGHTS restart with its contact
   and bridge histories, at the run's liquid content and bridge reading, serial and np 2, in
   the same rounds as the headline's dry bed and its wet bed (phi 1e-3 switched on on its
   particles as the window starts); the touching pairs counted by LIGGGHTS (compute
   contact/atom) over the window of one more, untimed serial run of each bed
   (paper-developed-beds.json, .png). A run of another setting or bed is refused.
10. --levers --bed RUN@T: the levers on such a bed instead of the headline's.

Writes tests/benchmarks/results/paper-speed.json, paper-speed.png and paper-speed.log (what
it printed: every round's times); with --levers paper-levers.json (or --levers-file), its
figure (each lever's ratio to the case) and its log.
--plot FILE.json ... redraws the figure of result files this script wrote, running nothing.
"""
import argparse
import filecmp
import glob
import json
import os
import re
import shutil
import statistics
import subprocess
import sys
import time

ROOT = os.environ.get("CFDDEM_ROOT") or os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))
sys.path.insert(0, os.path.join(ROOT, "tools"))
from cfddem.case.foamdict import DictError, numbers, read as read_dict, time_folders   # noqa: E402
from cfddem.case.parameters import contact      # noqa: E402
from cfddem.post import profiling               # noqa: E402
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from speed_vs_error import P_DICTIONARY, p_dictionary, set_entry, with_p_entries, with_piso_correctors, with_pressure_tolerance   # noqa: E402

BASE = "47bcd51"            # main before issue 15 (the many-to-many exchange, the averages, smoothing)
WARMUP = 0.005              # [s] of gas before the measured window
DEVELOPED_T = 0.3           # [s] of gas of the developed bed


def measured_build():
    """the commit this checkout's build was measured at, the files its tree had changed, and when"""
    def git(*args):
        r = subprocess.run(["git", "-C", ROOT] + list(args), capture_output=True, text=True)
        return r.stdout if r.returncode == 0 else None
    status = git("status", "--porcelain", "--untracked-files=no")
    commit = git("rev-parse", "--short", "HEAD")
    return {"commit": commit.strip() if commit else None,
            "uncommitted_changes": [l[3:] for l in status.splitlines()] if status is not None else None,
            "date": time.strftime("%Y-%m-%d", time.gmtime())}


LOG = []    # what this invocation printed: kept beside its result file (every round's times)


def log(msg):
    LOG.append("[paper-speed] " + msg)
    print(LOG[-1], flush=True)


def sh(cmd, cwd, build_root, build, logfile=None, check=True):
    """cmd in bash with the package of build_root (its etc/cfddem.sh, binaries of build)"""
    full = f"export CFDDEM_BUILD={build}; . {build_root}/etc/cfddem.sh; {cmd}"
    out = open(logfile, "w") if logfile else subprocess.DEVNULL
    r = subprocess.run(["bash", "-c", full], cwd=cwd, stdout=out, stderr=subprocess.STDOUT)
    if logfile:
        out.close()
    if check and r.returncode != 0:
        raise SystemExit(f"paper_speed: '{cmd}' in {cwd} failed (exit {r.returncode})"
                         + (f", see {logfile}" if logfile else ""))
    return r.returncode


def damping(kn):
    """gamma_n [1/s] of the paper's spheres (restitution 0.9) with stiffness kn"""
    return contact({"particleDiameter": 1e-3, "particleDensity": 2500.0, "normalStiffness": kn})[1]


class Setting:
    """a DEM dt, couplingInterval, normal stiffness [N/m] (None: the case's), variant, ranks,
    decomposition, CFD cells (None: the case's)"""

    def __init__(self, name, dt, ci, kn=None, variant="dry", np=2, decomposition=(2, 1, 1), cells=None,
                 liquid=None, convention=None, restart=None):
        self.name, self.dt, self.ci, self.kn, self.variant = name, dt, ci, kn, variant
        self.np, self.decomposition, self.cells = np, decomposition, cells
        # a wet bed's liquidContent ("1e-5 1e-5") and bridgeConvention (None: the case's), and
        # its own LIGGGHTS restart (None: the study's shared bed of particles alone)
        self.liquid, self.convention, self.restart = liquid, convention, restart

    def window(self):
        """the measured simulated time: >= 3000 DEM steps and >= 20 CFD steps"""
        return max(3000 * self.dt, 20 * self.dt * self.ci)


def prepare(src_root, build, work, name, s, restart, edit_dem=None):
    """a run folder of setting s made by the case scripts of src_root, with the particles of
    `restart` (or s.restart); edit_dem changes it (a lever): a function text -> text of its
    DEM/in.fluidize, a (file, function) pair, or a list of those and ("decomposition", n)"""
    case = os.path.join(work, name, "case")
    shutil.rmtree(os.path.join(work, name), ignore_errors=True)
    shutil.copytree(os.path.join(src_root, "cases", "fluidized-bed-" + s.variant), case,
                    ignore=shutil.ignore_patterns("run", "results", "settled"))
    cfd = s.dt * s.ci
    tgas = round((WARMUP + s.window()) / cfd) * cfd
    cp = os.path.join(case, "caseParameters")
    set_entry(cp, "gasTime", "%.6g" % tgas)
    set_entry(cp, "writeInterval", "%.6g" % tgas)
    # a token settling (the particles are replaced by the developed bed below)
    set_entry(cp, "settleTime", "1e-4")
    if s.cells:
        set_entry(cp, "cells", "(%d %d %d)" % s.cells)
    if s.liquid:
        set_entry(cp, "liquidContent", "(%s)" % s.liquid)
    if s.convention:
        set_entry(cp, "bridgeConvention", s.convention)
    restart = s.restart or restart
    for k in ("dumpInterval", "vtkInterval"):
        set_entry(cp, k, "%.6g" % tgas)
    sh(f"BED_SETTLED_ROOT={work}/settled ./Allrun --prepare --dt {s.dt:g} --ci {s.ci}", case, src_root, build,
       os.path.join(work, name, "prepare.log"))
    runs = [os.path.join(case, "run", d) for d in sorted(os.listdir(os.path.join(case, "run")))]
    run = runs[0]
    par = os.path.join(run, "DEM", "run-parameters.liggghts")
    text = re.sub(r"(?m)^variable restart .*$", f"variable restart          string {restart}", open(par).read())
    if s.kn:
        # k_n, its damping (restitution 0.9) and the friction: the values of the lines the
        # case's Allrun wrote are replaced ('index' variables keep their first definition, so
        # a line appended after them would be ignored; the build before wrote k_n 800)
        for var, val in (("kn", "%g" % s.kn), ("gn", "%.6g" % damping(s.kn)), ("mu", "0.3")):
            text, n = re.subn(r"(?m)^(variable %s\s+index )\S+$" % var, r"\g<1>%s" % val, text)
            if n == 0:
                text += "variable %-17s index %s\n" % (var, val)
    open(par, "w").write(text)
    decomposition = s.decomposition
    if edit_dem:
        # a lever: a function of DEM/in.fluidize's text, or (file in the run folder, function),
        # or a list of those; ("decomposition", (nx, ny, nz)) sets the gas's cut at np > 1
        edits = edit_dem if isinstance(edit_dem, list) else [edit_dem]
        for edit in edits:
            if isinstance(edit, tuple) and edit[0] == "decomposition":
                if s.np == 1:
                    raise SystemExit("paper_speed: a lever of the ranks' cut measures nothing serially: add --np 2")
                decomposition = edit[1]
                continue
            file, fun = edit if isinstance(edit, tuple) else ("DEM/in.fluidize", edit)
            p = os.path.join(run, file)
            edited = fun(open(p).read())
            if edited == open(p).read():
                raise SystemExit(f"paper_speed: the lever changed nothing in {p}")
            open(p, "w").write(edited)
    if s.np > 1:
        dp = os.path.join(run, "system", "decomposeParDict")
        set_entry(dp, "numberOfSubdomains", str(s.np))
        set_entry(dp, "n", "(%d %d %d)" % decomposition)
        sh("decomposePar -force", run, src_root, build, os.path.join(run, "log.decomposePar"))
    return run


def written_time_folders(run):
    """the time folders a run of the folder writes: those after 0, in it and in its processors"""
    dirs = [run] + [os.path.join(run, p) for p in sorted(os.listdir(run)) if p.startswith("processor")]
    return [os.path.join(d, t) for d in dirs for t in time_folders(d) if t != "0"]


def reset(run):
    """a prepared run folder as before its run: the time folders, processor times, outputs removed"""
    for t in written_time_folders(run):
        shutil.rmtree(t)
    for f in ("log.cfdDemFoam", "log.liggghts"):
        if os.path.exists(os.path.join(run, f)):
            os.remove(os.path.join(run, f))
    for f in ("postProcessing", "DEM/post"):
        shutil.rmtree(os.path.join(run, f), ignore_errors=True)
    os.makedirs(os.path.join(run, "DEM/post"))


def timed_run(run, np, src_root, build):
    """run cfdDemFoam in `run`; (wall s per simulated s over the window, phase times)"""
    reset(run)
    logf = os.path.join(run, "log.cfdDemFoam")
    solver = "cfdDemFoam" if np == 1 else f"mpirun --oversubscribe -np {np} cfdDemFoam -parallel"
    full = f"export CFDDEM_BUILD={build}; . {src_root}/etc/cfddem.sh; exec {solver} > {logf} 2>&1"
    env = dict(os.environ, OMPI_ALLOW_RUN_AS_ROOT="1", OMPI_ALLOW_RUN_AS_ROOT_CONFIRM="1")
    t_end = float(re.search(r"(?m)^endTime\s+([^;]+);", open(os.path.join(run, "system/controlDict")).read()).group(1))
    p = subprocess.Popen(["bash", "-c", full], cwd=run, env=env)
    marks, pos, buf = {}, 0, ""
    while True:
        done = p.poll() is not None
        if os.path.exists(logf):
            with open(logf) as f:
                f.seek(pos)
                chunk = f.read()
                pos = f.tell()
            buf += chunk
            now = time.time()
            lines = buf.split("\n")
            buf = lines.pop()
            for line in lines:
                m = re.match(r"Time = ([0-9.eE+-]+)$", line)
                if m:
                    t = float(m.group(1))
                    if "t0" not in marks and t >= WARMUP - 1e-12:
                        marks["t0"], marks["w0"] = t, now
                    if t >= t_end - 1e-12:
                        marks["t1"], marks["w1"] = t, now
        if done:
            break
        time.sleep(0.05)
    if p.returncode != 0 or "w1" not in marks:
        raise SystemExit(f"paper_speed: cfdDemFoam failed in {run} (see {logf})")
    phases, t, cpu, its = {}, None, [], []
    for line in open(logf):
        m = re.match(r"Time = ([0-9.eE+-]+)$", line)
        if m:
            t = float(m.group(1))
            its.append([])
        m = re.search(r"Solving for p, .* No Iterations (\d+)", line)
        if m and t is not None and t >= WARMUP - 1e-12:
            its[-1].append(int(m.group(1)))
        m = re.match(r"ExecutionTime = ([0-9.eE+-]+) s", line)
        if m and t is not None and t >= WARMUP - 1e-12:
            cpu.append((t, float(m.group(1))))
        if line.startswith("cfdDem timing"):
            v = line.split(":", 1)[1].split()
            phases = {v[i]: float(v[i + 1]) for i in range(0, len(v) - 1, 2)}
    # the CPU time of (the first rank's) process over the window: on a shared machine it
    # moves less than the wall time with the other load
    phases["cpu_s_per_simulated_s"] = (cpu[-1][1] - cpu[0][1]) / (cpu[-1][0] - cpu[0][0])
    # the pressure solver's iterations (V-cycles for GAMG) per CFD step over the window, all
    # correctors: a count, free of the machine's noise
    steps = [n for n in its if n]
    if steps:
        phases["p_iterations_per_cfd_step"] = sum(map(sum, steps)) / len(steps)
    return (marks["w1"] - marks["w0"]) / (marks["t1"] - marks["t0"]), phases


def build_base(commit, work):
    """the repository at `commit`, built in work/base-<commit> (kept between invocations)"""
    src = os.path.join(work, "base-" + commit)
    build = os.path.join(src, "build")
    if os.path.exists(os.path.join(build, "bin", "cfdDemFoam")):
        return src, build
    shutil.rmtree(src, ignore_errors=True)
    os.makedirs(src)
    subprocess.run(f"git -C {ROOT} archive {commit} | tar -x -C {src}", shell=True, check=True)
    cache = os.path.join(os.environ.get("CFDDEM_BUILD", os.path.join(ROOT, "build")), "CMakeCache.txt")
    ofsrc = re.search(r"(?m)^OPENFOAM_SRC:PATH=(.*)$", open(cache).read()).group(1)
    log(f"building the base {commit} in {build} (once)")
    r = subprocess.run(f"cmake -S {src} -B {build} -DCMAKE_BUILD_TYPE=Release -DOPENFOAM_SRC={ofsrc} "
                       f"&& cmake --build {build} -j2", shell=True,
                       stdout=open(src + ".build.log", "w"), stderr=subprocess.STDOUT)
    if r.returncode != 0:
        raise SystemExit(f"paper_speed: building {commit} failed, see {src}.build.log")
    return src, build


def particles_only(src, out, build):
    """a LIGGGHTS restart of the particles alone (no fix or contact history): the dry and
    the wet scripts define their walls with different per-particle histories, and both
    must start from the same particles"""
    script = out + ".in"
    open(script, "w").write(f"atom_modify map array\nnewton off\ncommunicate single vel yes\n"
                            f"read_restart {src}\npair_style none\nwrite_restart {out}\n")
    sh(f"liggghts-mikami -in {script} -log none -echo none", os.path.dirname(out), ROOT, build, out + ".log")
    return out


def developed_bed(work, build, s):
    """the developed bed's LIGGGHTS restart (the paper's dry case at setting s, 0.3 s of gas)"""
    out = os.path.join(work, "developed.restart")
    if os.path.exists(out):
        return out
    case = os.path.join(work, "developed")
    shutil.rmtree(case, ignore_errors=True)
    shutil.copytree(os.path.join(ROOT, "cases", "fluidized-bed-dry"), case,
                    ignore=shutil.ignore_patterns("run", "results", "settled"))
    cp = os.path.join(case, "caseParameters")
    set_entry(cp, "gasTime", str(DEVELOPED_T))
    log(f"the developed bed: {DEVELOPED_T} s of gas in {case} (once)")
    sh(f"./Allrun --prepare --dt {s.dt:g} --ci {s.ci}", case, ROOT, build, os.path.join(case, "prepare.log"))
    run = os.path.join(case, "run", "dry")
    sh("mpirun --oversubscribe -np 1 cfdDemFoam > log.cfdDemFoam 2>&1", run, ROOT, build)
    return particles_only(os.path.join(run, "%g" % DEVELOPED_T, "liggghts.restart"), out, build)


HOLD = None     # --hold CMD: run "CMD STOP" before the timed runs and "CMD CONT" after


def hold(on):
    """other work on the machine paused while the timed runs go (--hold)"""
    if HOLD:
        subprocess.run([HOLD, "STOP" if on else "CONT"], stdout=subprocess.DEVNULL)


# --- the DEM levers (edits of the run folder's DEM/in.fluidize), each measured against the
# unedited script in the same round
def _skin(m):
    return lambda t: re.sub(r"(?m)^neighbor\s+\S+\s+bin", "neighbor        %g bin" % m, t)


def _skin_variable(m):
    return lambda t: re.sub(r"(?m)^(variable\s+neighbourSkin\s+index)\s+\S+", r"\g<1> %g" % m, t)


def _sort(every):
    # after read_restart (the box exists)
    return lambda t: re.sub(r"(?m)^(neighbor\s.*)$", r"\1\natom_modify     sort %d 0.0" % every, t)


def _p_entries(text, where="system/fvSolution"):
    """the entries of the case's pressure dictionary `p` in fvSolution's text, in order,
    {keyword: value} (its comments left out; a sub-dictionary is not expected there)"""
    body = re.sub(r"//[^\n]*", "", p_dictionary(text, "paper_speed: " + where).group(2))
    entries = dict(re.findall(r"(\w+)\s+([^;]+);", body))
    for key in ("solver", "tolerance", "relTol"):
        if key not in entries:
            raise SystemExit(f"paper_speed: {where}: the p dictionary has no '{key}' entry")
    return entries


def _p_text(entries, indent=8):
    """a dictionary's entries as fvSolution text (a value in braces is a sub-dictionary)"""
    return "".join("\n" + " " * indent + ("%-15s %s" % (k, v) if v.startswith("{") else "%-15s %s;" % (k, v))
                   for k, v in entries.items())


def _p_solver(make):
    """system/fvSolution: the pressure's dictionary `p` replaced by make(the case's
    entries) -> entries (pFinal is $p with relTol 0: the final tolerance stays 1e-8)"""
    def edit(t):
        return P_DICTIONARY.sub(lambda m: m.group(1) + _p_text(make(_p_entries(t))) + m.group(3), t, count=1)
    return ("system/fvSolution", edit)


def _p_pcg_dic():
    """_p_solver with PCG and the DIC preconditioner, at the case's tolerances"""
    return _p_solver(lambda case: {"solver": "PCG", "preconditioner": "DIC",
                                   "tolerance": case["tolerance"], "relTol": case["relTol"]})


def _case_gamg(case):
    """the case's pressure entries, which a GAMG lever edits: its solver must be GAMG"""
    if case["solver"] != "GAMG":
        raise SystemExit("paper_speed: system/fvSolution: the case's pressure solver is "
                         f"{case['solver']}; the GAMG levers edit a GAMG")
    return case


def _p_gamg(smoother=None, drop=(), **entries):
    """system/fvSolution with the case's GAMG edited in place (its agglomeration, gathered
    coarsest level, mergeLevels and tolerances kept): `smoother` instead of the case's, the
    entries of `drop` removed (OpenFOAM's defaults then) and `entries` set"""
    if smoother:
        entries["smoother"] = smoother
    return ("system/fvSolution",
            lambda t: with_p_entries(t, "paper_speed: system/fvSolution", solver="GAMG", drop=drop, **entries))


def _p_pcg_gamg(v_cycles):
    """_p_solver with PCG preconditioned by the case's GAMG (its smoother, agglomeration,
    gathered coarsest level and mergeLevels), `v_cycles` per iteration, at the case's
    tolerances (the preconditioner's own are OpenFOAM's defaults: its V-cycles are counted)"""
    def make(case):
        gamg = {k: v for k, v in _case_gamg(case).items() if k not in ("solver", "tolerance", "relTol")}
        pre = dict(preconditioner="GAMG", **gamg, nVcycles=str(v_cycles))
        return {"solver": "PCG", "preconditioner": "{" + _p_text(pre, 12) + "\n        }",
                "tolerance": case["tolerance"], "relTol": case["relTol"]}
    return _p_solver(make)


def _p_tolerance(tol):
    return ("system/fvSolution", lambda t: with_pressure_tolerance(t, "%g" % tol))


def _no_bridge_partners(t):
    """DEM/contact-wet.liggghts without the bridge partners: mikami_partners off (no
    bridgePartners and wallBridges, 24 columns per particle cleared and written on every
    step they are recorded) and the dumps' bridge columns the counts alone: what the
    partners cost a wet scene that needs no agglomerates"""
    t = re.sub(r"(?m)^(pair_style\s.*)mikami_partners on( mikami_partners_every \S+)?", r"\1mikami_partners off", t)
    return re.sub(r'(?m)^(variable\s+bridgeColumns\s+string\s+)".*"$', r'\1"f_liquidBridges[1] f_liquidBridges[2]"', t)


def _optimisation_switch(name, value):
    """system/controlDict with one of OpenFOAM's OptimisationSwitches set for this case
    (Time reads the case's OptimisationSwitches over those of OpenFOAM's etc/controlDict)"""
    def edit(t):
        if re.search(r"(?m)^OptimisationSwitches\b", t):
            raise SystemExit("paper_speed: the case's controlDict already has OptimisationSwitches")
        return t + "\nOptimisationSwitches\n{\n    %s %s;\n}\n" % (name, value)
    return ("system/controlDict", edit)


LEVERS = {
    "skin 0.3 mm": _skin(0.0003),
    "skin 0.4 mm": _skin(0.0004),
    "skin 0.5 mm": _skin(0.0005),
    # the case's skin variable (in.fluidize's neighbourSkin), so the bins follow it (d + skin)
    # and a wet contact file still widens it to its rupture distance: the lever for the wet
    # bed (--variant wet), whose particles move together in agglomerates
    "neighbourSkin 0.2 mm": _skin_variable(0.0002),
    "neighbourSkin 0.3 mm": _skin_variable(0.0003),
    "neighbourSkin 0.5 mm": _skin_variable(0.0005),
    "neighbourSkin 0.6 mm": _skin_variable(0.0006),
    "sort off": _sort(0),
    # more frequent sorting: neighbours closer in memory, less traffic to the shared cache
    # and memory that np 2's two busy cores contend for
    "sort every 100 steps": _sort(100),
    "sort every 250 steps": _sort(250),
    "no particle dumps": lambda t: re.sub(r"(?m)^dump(_modify)?\s.*$", "", t),
    # neighbour bins: in.fluidize sets them to the cut-off for a dry bed (d + skin = 1.4 mm: a
    # 3^3 stencil), measured against LIGGGHTS' default of half the cut-off (a 5^3 stencil of
    # mostly empty bins; paper-levers-bins.json, made before the default changed) and 1 mm.
    # The wet contact files ask for half the cut-off (paper-levers-wet-bins*.json, made before
    # they did): their lever is "bins of the cut-off"
    "bins half the cut-off": lambda t: re.sub(r"(?m)^neigh_modify\s+binsize .*$", "", t),
    "bins 1.0 mm": lambda t: re.sub(r"(?m)^(neigh_modify\s+binsize) .*$", r"\1 0.001", t),
    # a third of the cut-off (1.4 mm / 3): a 7^3 stencil, finer than the wet bed's half
    "bins 0.47 mm": lambda t: re.sub(r"(?m)^(neigh_modify\s+binsize) .*$", r"\1 0.000467", t),
    # the gas: the pressure solver (the same tolerances), its final tolerance
    "p PCG DIC": _p_pcg_dic(),
    "p GAMG GaussSeidel": _p_gamg("GaussSeidel"),
    "p GAMG coarsest 200": _p_gamg(nCellsInCoarsestLevel="200"),
    "p tolerance 1e-6": _p_tolerance(1e-6),
    # the cases gather the coarsest GAMG level of all ranks on the first (OpenFOAM's
    # masterCoarsest processor agglomeration): its solve then needs no halo swap per
    # iteration. This lever is the setting before, every rank's coarsest level solved by one
    # PCG across the ranks; the same tolerances, so the same answer to them. Before it became
    # the default, masterCoarsest was measured against it as the lever "p GAMG masterCoarsest"
    # (and "p GAMG masterCoarsest direct")
    "p GAMG coarsest on every rank": _p_gamg(drop=("processorAgglomerator",)),
    # the gathered coarsest level solved directly on the first rank instead of by its PCG
    "p GAMG coarsest direct": _p_gamg(directSolveCoarsest="yes"),
    # the ranks' levels gathered onto one rank as soon as a rank holds fewer than N cells
    # (OpenFOAM's procFaces processor agglomeration), not only the coarsest: the coarse levels
    # below it then need no halo swaps, at the price of one rank smoothing them alone. At np 2
    # 1.015 and 0.991 of the case's wall time (paper-levers-np2-gather.json): not the gas's loss
    "p GAMG ranks gathered below 1000 cells": _p_gamg(processorAgglomerator="procFaces", nAgglomeratingCells="1000"),
    "p GAMG ranks gathered below 250 cells": _p_gamg(processorAgglomerator="procFaces", nAgglomeratingCells="250"),
    # the coarsest GAMG level solved only to 5 % of its residual (OpenFOAM's coarsestLevelCorr):
    # by default its PCG takes the pressure's own tolerance and relTol, i.e. for pFinal it is
    # converged to 1e-8 in every V-cycle, with two reductions per iteration across the ranks;
    # the V-cycles still stop at the same final tolerance
    "p GAMG coarsest relTol 0.05": _p_gamg(coarsestLevelCorr="{ solver PCG; preconditioner DIC; "
                                                             "tolerance 1e-8; relTol 0.05; }"),
    # cells agglomerated by the matrix's coefficients instead of the faces' areas: the
    # pressure's coefficient (eps_f/A of the drag-laden momentum equation) jumps by orders of
    # magnitude at the bed's surface and around every bubble, which agglomeration by geometry
    # does not see
    "p GAMG algebraicPair": _p_gamg(agglomerator="algebraicPair"),
    "p GAMG DICGaussSeidel": _p_gamg("DICGaussSeidel"),
    # conjugate gradients preconditioned by the case's GAMG (its smoother, agglomeration,
    # gathered coarsest level and mergeLevels, read from the case), 1 or 2 V-cycles per
    # iteration (OpenFOAM's nVcycles, default 2). The GAMG alone keeps about 0.41 of its
    # residual per V-cycle; with CG it needs more V-cycles, not fewer (17.5 and 19.8 against
    # 16.7, paper-levers-p-pcg.json, measured when the case coarsened one level at a time):
    # OpenFOAM's V-cycle is not symmetric. Its p iterations are CG iterations: the V-cycles
    # are nVcycles times them
    "p PCG GAMG 1 V-cycle": _p_pcg_gamg(1),
    "p PCG GAMG 2 V-cycles": _p_pcg_gamg(2),
    # the V-cycle's sweeps (OpenFOAM's defaults: none before the coarse correction, 2 after,
    # 2 on the finest level). More smoothing per cycle leaves the cycles at 16.0-16.7
    # (paper-levers-p-sweeps.json): the coarse correction sets their count
    "p GAMG nPreSweeps 1": _p_gamg(nPreSweeps="1"),
    "p GAMG nFinestSweeps 4": _p_gamg(nFinestSweeps="4"),
    "p GAMG nPostSweeps 4": _p_gamg(nPostSweeps="4"),
    "p GAMG symGaussSeidel": _p_gamg("symGaussSeidel"),
    # the V-cycle's own synchronisations: at np 2 three quarters of the gas's loss are halo
    # swaps and the waits at them (paper-gas-profile-half-cells.json). Each level's correction
    # is scaled by an energy-minimising factor (OpenFOAM's scaleCorrection, on for a symmetric
    # matrix: a matrix product and two sums over the ranks per level and cycle); mergeLevels 2
    # coarsens two levels at once (half the levels: fewer swaps and less work per cycle);
    # interpolateCorrection smooths the prolonged correction (more work per level). Measured
    # (paper-levers-np2-gamg-sync.json, paper-levers-p-merge-serial.json): without the scaling
    # 94.9 V-cycles per CFD step instead of 16.5; mergeLevels 2 19.6 cheaper ones, the gas 0.86
    # at np 2 and 0.89 serially (the work, not the swaps: paper-gas-profile-half-cells-mergeLevels2.json),
    # mergeLevels 3 no gain; interpolateCorrection stops with a
    # floating-point exception in OpenFOAM v1912's GAMGSolver::interpolate on this case
    "p GAMG scaleCorrection off": _p_gamg(scaleCorrection="no"),
    # mergeLevels 2 is the cases' setting since it was measured as the lever "p GAMG
    # mergeLevels 2"; this lever is the setting before
    "p GAMG mergeLevels 1": _p_gamg(mergeLevels="1"),
    "p GAMG mergeLevels 3": _p_gamg(mergeLevels="3"),
    "p GAMG interpolateCorrection": _p_gamg(interpolateCorrection="yes"),
    # how OpenFOAM's processor boundaries swap their halos (its commsType, default
    # nonBlocking: every patch's sends and receives posted at once, the interior computed
    # while they travel): blocking sends and receives each patch in turn, scheduled follows
    # a precomputed schedule of pairwise exchanges. Three quarters of the gas's np 2 loss are
    # halo swaps and the waits at them (paper-gas-profile-half-cells.json)
    "commsType blocking": _optimisation_switch("commsType", "blocking"),
    "commsType scheduled": _optimisation_switch("commsType", "scheduled"),
    # np 2 cut across the bed's depth (y, 8 mm) instead of its width (x, 64 mm), the particles'
    # ranks (LIGGGHTS' processors) and the gas's (decomposeParDict) alike: a bubbling bed's mass
    # swings between its left and right halves (the dry bed at 2 s of gas: 13,364 against
    # 11,636 particles, 4,925 against 1,725 touching pairs), not between its front and back; the
    # price is a cut of 64 mm instead of 8 mm, with 8 x the ghost particles and halo faces
    "cut in depth (1 2 1)": [lambda t: re.sub(r"(?m)^processors\s+\* 1 1 map xyz$", "processors      1 * 1 map xyz", t),
                             ("decomposition", (1, 2, 1))],
    # PISO's pressure corrections per CFD step (the case: 2): one drops the first pressure
    # solve (relTol 0.01) and its fluxes and U, but its single solve to the final tolerance
    # takes as many V-cycles as the two (paper-levers-np2-piso.json); the accuracy it costs
    # over a whole run is the setting ncorr1 of speed_vs_error_whole.py
    "PISO 1 corrector": ("system/fvSolution", lambda t: with_piso_correctors(t, 1)),
    "PISO 3 correctors": ("system/fvSolution", lambda t: with_piso_correctors(t, 3)),
    # the wet bed only (--variant wet): its contact file without the bridge partners
    "no bridge partners": ("DEM/contact-wet.liggghts", _no_bridge_partners),
    # the wet bed only: in.fluidize's bins of the cut-off instead of the wet file's half
    "bins of the cut-off": ("DEM/contact-wet.liggghts",
                            lambda t: re.sub(r"(?m)^(variable\s+neighbourBins\s+index)\s+half$", r"\1 cutoff", t)),
}
NP2_ONLY = ("cut in depth (1 2 1)",)    # levers of the ranks' cut, which a serial run does not have
WET_ONLY = ("no bridge partners", "bins of the cut-off")   # levers of the wet contact file, which a dry run does not read
# levers of a line the wet contact file overrides (the neighbour skin, the bins): on the wet bed
# they would change nothing it runs
DRY_ONLY = tuple(n for n in LEVERS if n.startswith("skin ")) + ("bins half the cut-off",)


def lever_study(work, build, restart, s, repeats, only):
    """wall s per simulated s and the DEM and gas phases of each lever against the case's
    script, at s.np ranks, best of `repeats` (each round: the case's script first, then every
    lever); serial runs are ranked by CPU time, parallel ones by wall time"""
    names = ["case"] + [n for n in LEVERS if not only or n in only]
    best = {n: None for n in names}
    rounds = {n: [] for n in names}         # every round's times, for the figure
    gas_per_dem = {n: {} for n in names}    # {round: the gas phase over the DEM phase}
    runs = {n: prepare(ROOT, build, work, "lever-" + re.sub(r"\W+", "_", n), s, restart,
                       None if n == "case" else LEVERS[n]) for n in names}
    hold(True)
    for r in range(repeats):
        for n in names:
            run = runs[n]
            try:
                w, ph = timed_run(run, s.np, ROOT, build)
            except SystemExit as e:
                log(f"lever '{n}' failed: {e}")
                best[n] = {"failed": str(e)}
                continue
            c = ph["cpu_s_per_simulated_s"]
            log(f"  round {r + 1} {n:20s} {w:7.1f} wall s, {c:7.1f} CPU s per simulated s, DEM {ph.get('dem', 0):.1f} s"
                f", gas {ph.get('cfd', 0):.2f} s, p iterations per CFD step {ph.get('p_iterations_per_cfd_step', 0):.2f}")
            rounds[n].append({"round": r + 1, "cpu_s_per_simulated_s": c, "wall_s_per_simulated_s": w,
                              "dem_s": ph.get("dem"), "cfd_s": ph.get("cfd")})
            if ph.get("cfd") and ph.get("dem"):
                gas_per_dem[n][r] = ph["cfd"] / ph["dem"]
            key = "cpu_s_per_simulated_s" if s.np == 1 else "wall_s_per_simulated_s"
            if best[n] is None or "failed" not in best[n] and (c if s.np == 1 else w) < best[n][key]:
                best[n] = {"cpu_s_per_simulated_s": c, "wall_s_per_simulated_s": w, "dem_s": ph.get("dem"),
                           "cfd_s": ph.get("cfd"), "total_s": ph.get("total"),
                           "p_iterations_per_cfd_step": ph.get("p_iterations_per_cfd_step")}
    hold(False)
    for n in names:
        if best[n] and "failed" not in best[n]:
            best[n]["rounds"] = rounds[n]
            for k in ("cpu", "wall"):
                best[n][k + "_ratio_to_case"] = best[n][k + "_s_per_simulated_s"] / best["case"][k + "_s_per_simulated_s"]
            if best["case"].get("cfd_s") and best[n].get("cfd_s"):
                best[n]["gas_phase_ratio_to_case"] = best[n]["cfd_s"] / best["case"]["cfd_s"]
            # a gas lever's ratio that the machine's speed from run to run cancels out of: in
            # each round the lever's gas/DEM over the case's, the median over the rounds (the
            # DEM phase is the same work in both)
            pairs = [gas_per_dem[n][r] / gas_per_dem["case"][r] for r in sorted(gas_per_dem[n])
                     if r in gas_per_dem["case"]]
            if pairs:
                best[n]["gas_over_dem_ratio_to_case_median"] = statistics.median(pairs)
                best[n]["gas_over_dem_ratio_to_case_rounds"] = pairs
                # the same pairs for a DEM lever (the gas phase is then the same work in both)
                best[n]["dem_over_gas_ratio_to_case_median"] = statistics.median(1 / x for x in pairs)
    return best


PHASES = ("dem", "exchange", "locate", "voidage", "force", "cfd", "guard", "total")


def outputs_compared(a, b):
    """the output files of run folder a (its time folders after 0, in the folder and the
    processors') against b's, byte for byte: (files compared, the different ones)"""
    files, different = 0, []
    for tdir in written_time_folders(a):
        for root, _, names in os.walk(tdir):
            for f in sorted(names):
                pa = os.path.join(root, f)
                rel = os.path.relpath(pa, a)
                pb = os.path.join(b, rel)
                files += 1
                if not os.path.exists(pb) or not filecmp.cmp(pa, pb, shallow=False):
                    different.append(rel)
    return files, different


def against_study(work, build, restart, commit, repeats):
    """a code lever: this build against the build of `commit` (build_base) at the chosen
    setting, serially and at np 2; each round runs serial before, serial after, np 2
    before, np 2 after, each build on its own run folder of the same restart; best of
    `repeats` (serial by CPU time, np 2 by wall time); the last round's outputs compared"""
    builds = {"before": build_base(commit, work), "after": (ROOT, build)}
    runs = {(n, b): prepare(src, bld, work, f"against-{b}-np{n}", Setting("chosen", np=n, **CHOSEN), restart)
            for n in (1, 2) for b, (src, bld) in builds.items()}
    rounds = {f"np{n}_{b}": [] for n, b in runs}
    hold(True)
    for r in range(repeats):
        for n, b in runs:
            w, ph = timed_run(runs[(n, b)], n, *builds[b])
            rounds[f"np{n}_{b}"].append(dict({"wall_s_per_simulated_s": w,
                                               "cpu_s_per_simulated_s": ph["cpu_s_per_simulated_s"]},
                                              **{k + "_s": ph.get(k) for k in PHASES}))
            log(f"  round {r + 1} np {n} {b:6s} {w:7.1f} wall s, {ph['cpu_s_per_simulated_s']:7.1f} CPU s per simulated s, "
                + ", ".join(f"{k} {ph.get(k, 0):.3f}" for k in PHASES) + " s")
    hold(False)
    doc = {"what": f"this build against the build of {commit} on the paper's developed dry bed at the chosen setting, "
                   "serial and np 2, interleaved rounds; phases are `cfdDem timing` [s] over the run (the first rank)",
           "against_commit": commit, "setting": CHOSEN, "repeats": repeats, "rounds": rounds}
    for n in (1, 2):
        key = "cpu_s_per_simulated_s" if n == 1 else "wall_s_per_simulated_s"
        best = {b: min(rounds[f"np{n}_{b}"], key=lambda x: x[key]) for b in ("before", "after")}
        files, different = outputs_compared(runs[(n, "before")], runs[(n, "after")])
        doc[f"np{n}"] = {"ranked_by": key, "best_before": best["before"], "best_after": best["after"],
                         "ratio_best": best["after"][key] / best["before"][key],
                         "ratio_rounds": [a[key] / b[key] for a, b in zip(rounds[f"np{n}_after"], rounds[f"np{n}_before"])],
                         "phase_ratio_best": {k: best["after"][k + "_s"] / best["before"][k + "_s"] for k in PHASES
                                              if best["after"].get(k + "_s") and best["before"].get(k + "_s")},
                         "output_files_compared": files, "output_files_different": different}
        log(f"np {n}: after/before {doc[f'np{n}']['ratio_best']:.3f} ({key}, best of {repeats}); phases "
            + ", ".join("%s %.3f" % kv for kv in doc[f"np{n}"]["phase_ratio_best"].items())
            + f"; outputs: {files} files compared, {len(different)} different")
    return doc


# the setting the speed-versus-error study chose (tests/benchmarks/speed_vs_error.py,
# docs/performance.md), and the paper's own step
CHOSEN = dict(dt=1e-5, ci=20, kn=640.0)
REFERENCE = dict(dt=1e-6, ci=100, kn=800.0)


def contention_study(work, build, restart, repeats):
    """what the second core costs: the chosen setting run serially alone, two serial copies
    at once (independent processes sharing the machine's caches and memory), and at np 2
    (one run cut in two); the phases of each (`cfdDem timing`), best of `repeats`, every
    round in that order"""
    from concurrent.futures import ThreadPoolExecutor
    serial, np2 = Setting("chosen", np=1, **CHOSEN), Setting("chosen_np2", **CHOSEN)
    runs = {"alone": prepare(ROOT, build, work, "contention-alone", serial, restart),
            "pair_a": prepare(ROOT, build, work, "contention-pair-a", serial, restart),
            "pair_b": prepare(ROOT, build, work, "contention-pair-b", serial, restart),
            "np2": prepare(ROOT, build, work, "contention-np2", np2, restart)}
    best = {}

    def keep(name, w, ph):
        log(f"  {name:8s} {w:7.1f} wall s per simulated s, DEM {ph.get('dem', 0):.2f} s, gas {ph.get('cfd', 0):.2f} s")
        if name not in best or w < best[name]["wall_s_per_simulated_s"]:
            best[name] = {"wall_s_per_simulated_s": w, "phases": ph}

    hold(True)
    for r in range(repeats):
        log(f"round {r + 1}")
        keep("alone", *timed_run(runs["alone"], 1, ROOT, build))
        with ThreadPoolExecutor(max_workers=2) as pool:
            pair = list(pool.map(lambda n: timed_run(runs[n], 1, ROOT, build), ("pair_a", "pair_b")))
        # the slower of the two: the pair's throughput is set by both finishing
        keep("pair", *max(pair, key=lambda x: x[0]))
        keep("np2", *timed_run(runs["np2"], 2, ROOT, build))
    hold(False)
    phases = ("dem", "exchange", "locate", "voidage", "force", "cfd", "total")
    a, p, n = (best[k]["phases"] for k in ("alone", "pair", "np2"))
    return {
        "what": "the paper's developed dry bed at the chosen setting: serial alone, two serial runs at once, np 2; "
                "best of repeats by wall time; phases are `cfdDem timing` [s] over the run",
        "setting": CHOSEN, "repeats": repeats, "runs": best,
        # > 1: a serial run is slower when the other core is busy (shared caches, memory)
        "pair_over_alone": {k: p[k] / a[k] for k in phases if a.get(k)},
        # per phase, serial alone against two ranks: 1 = halved
        "np2_efficiency": {k: a[k] / (2 * n[k]) for k in phases if n.get(k)},
        # the same against a serial run that shares the machine: the decomposition's own loss
        "np2_efficiency_against_pair": {k: p[k] / (2 * n[k]) for k in phases if n.get(k)},
        "np2_efficiency_wall": best["alone"]["wall_s_per_simulated_s"] / (2 * best["np2"]["wall_s_per_simulated_s"]),
        "np2_efficiency_wall_against_pair":
            best["pair"]["wall_s_per_simulated_s"] / (2 * best["np2"]["wall_s_per_simulated_s"]),
    }


# the solver's profiling triggers (openfoam-solver/cfdDemFoam.C) and OpenFOAM's pressure solve
# nested in the pressure corrector; "pressure corrector without the p solve" is derived
STEP_PARTS = ("cfdDemFoam::coupling (DEM, exchange, voidage, drag)", "cfdDemFoam::momentum",
             "cfdDemFoam::pressureCorrector", "fvMatrix::solve.p", "cfdDemFoam::CourantNumber")
REST_OF_CORRECTOR = "pressure corrector without the p solve"


def _profiling_on(text):
    """system/controlDict with OpenFOAM's profiling active (times only)"""
    if re.search(r"(?m)^profiling\b", text):
        raise SystemExit("paper_speed: the case's controlDict already has a profiling entry")
    return text + "\nprofiling\n{\n    active true;\n    cpuInfo false;\n    memInfo false;\n    sysInfo false;\n}\n"


def read_profiling(path):
    """profiling.triggers of an OpenFOAM <time>/uniform/profiling file, which must hold the
    solver's own triggers"""
    try:
        out = profiling.triggers(path)
    except DictError as e:
        raise SystemExit(f"paper_speed: no profiling output: {e}")
    missing = [k for k in STEP_PARTS if k not in out]
    if missing:
        raise SystemExit(f"paper_speed: {path} has no trigger {missing} (a solver built before its profiling triggers?)")
    return out


def half_cells():
    """as many cells as one rank holds at np 2, as a serial mesh: the dry case's cells with half
    of them in height (16 x 2 x 100 for its 16 x 2 x 200, cut (2 1 1) at np 2)"""
    cp = os.path.join(ROOT, "cases", "fluidized-bed-dry", "caseParameters")
    try:
        entries = read_dict(cp)
    except DictError as e:
        raise SystemExit(f"paper_speed: {e}")
    try:
        nx, ny, nz = (int(n) for n in numbers(entries["cells"].value))
    except KeyError:
        raise SystemExit(f"paper_speed: {cp}: no entry 'cells' (nx ny nz), which --half-cells halves in height")
    except ValueError:
        raise SystemExit(f"paper_speed: {cp}: entry 'cells' is not three whole numbers (nx ny nz)")
    if nz % 2:
        raise SystemExit(f"paper_speed: {cp}: cells ({nx} {ny} {nz}): an odd count in height cannot be halved")
    return nx, ny, nz // 2


def gas_profile_study(work, build, restart, repeats, with_half_cells=False):
    """the dry bed at the chosen setting, serial and np 2, `repeats` interleaved rounds, OpenFOAM's
    profiling on: per part of the step, each rank's seconds over the run; the efficiency of a part
    is its serial time over twice the slower rank's at np 2 (best and median of the rounds).
    with_half_cells: also serially on half_cells(), as many cells as one rank holds at np 2"""
    meas = {"serial": Setting("gas_profile_serial", np=1, **CHOSEN), "np2": Setting("gas_profile_np2", **CHOSEN)}
    if with_half_cells:
        meas["serial_half_cells"] = Setting("gas_profile_serial_half_cells", np=1, cells=half_cells(), **CHOSEN)
    runs = {n: prepare(ROOT, build, work, "gas-profile-" + n.replace("_", "-"), s, restart,
                       ("system/controlDict", _profiling_on)) for n, s in meas.items()}
    rounds = {n: [] for n in meas}
    hold(True)
    for r in range(repeats):
        for n, s in meas.items():
            run = runs[n]
            w, ph = timed_run(run, s.np, ROOT, build)
            dirs = [run] if s.np == 1 else [os.path.join(run, "processor%d" % i) for i in range(s.np)]
            ranks = []
            for d in dirs:
                prof = read_profiling(os.path.join(d, time_folders(d)[-1], "uniform", "profiling"))
                parts = {k: prof[k][1] for k in STEP_PARTS}
                parts[REST_OF_CORRECTOR] = parts["cfdDemFoam::pressureCorrector"] - parts["fvMatrix::solve.p"]
                parts["calls"] = {k: prof[k][0] for k in STEP_PARTS}
                ranks.append(parts)
            rounds[n].append({"round": r + 1, "wall_s_per_simulated_s": w, "phases": ph, "ranks": ranks})
            log(f"  round {r + 1} {n:6s} {w:7.1f} wall s per simulated s, "
                f"{ph.get('p_iterations_per_cfd_step', 0):.1f} V-cycles per CFD step; " + ", ".join(
                "%s %.3f s" % (k.split("::")[-1].split(" (")[0], max(x[k] for x in ranks))
                for k in STEP_PARTS + (REST_OF_CORRECTOR,)))
    hold(False)
    parts = {}
    for k in STEP_PARTS + (REST_OF_CORRECTOR,):
        ser = [x["ranks"][0][k] for x in rounds["serial"]]
        par = [max(y[k] for y in x["ranks"]) for x in rounds["np2"]]
        parts[k] = {"serial_s_best": min(ser), "serial_s_median": statistics.median(ser),
                    "np2_slower_rank_s_best": min(par), "np2_slower_rank_s_median": statistics.median(par),
                    "np2_efficiency_best": min(ser) / (2 * min(par)),
                    "np2_efficiency_median": statistics.median(ser) / (2 * statistics.median(par))}
    doc = {"what": "the paper's developed dry bed at the chosen setting, serial and np 2, with OpenFOAM's profiling "
                   "(system/controlDict profiling { active true; }): each part's seconds over the whole run (start-up "
                   "included); np 2: the slower rank; efficiency: serial / (2 x np 2)",
           "setting": CHOSEN, "repeats": repeats, "gas_profile": parts, "rounds": rounds}
    if with_half_cells:
        doc["half_cells"] = half_cells_split(rounds, meas["serial_half_cells"].cells)
    return doc


def half_cells_split(rounds, cells):
    """the gas parts' np 2 loss split by the serial run on one rank's cells: with S serial on all
    cells, H serial on one rank's, P the slower rank at np 2 (medians), of np 2's excess over
    perfect halving, P - S/2, the part H - S/2 does not halve with the cells (each operation's
    set-up) and P - H is the parallel run's own (halo swaps, waiting for the other rank, the
    second busy core). The pressure solves are compared at np 2's V-cycles per CFD step (the
    coarser mesh converges in fewer): S and H scaled by its count over theirs"""
    cycles = {n: statistics.median(x["phases"]["p_iterations_per_cfd_step"] for x in rounds[n]) for n in rounds}
    med = {n: {k: statistics.median(x["ranks"][0][k] if n != "np2" else max(y[k] for y in x["ranks"])
                                    for x in rounds[n]) for k in STEP_PARTS + (REST_OF_CORRECTOR,)} for n in rounds}

    def at_np2_cycles(n, k):
        """part k of run n, its pressure solves scaled to np 2's V-cycles"""
        solve = med[n]["fvMatrix::solve.p"] * cycles["np2"] / cycles[n]
        return {"fvMatrix::solve.p": solve,
                "cfdDemFoam::pressureCorrector": med[n][REST_OF_CORRECTOR] + solve}.get(k, med[n][k])
    split = {}
    for k in STEP_PARTS[1:] + (REST_OF_CORRECTOR,):       # the gas's parts: the particles are not halved
        S, H, P = at_np2_cycles("serial", k), at_np2_cycles("serial_half_cells", k), med["np2"][k]
        split[k] = {"serial_s": S, "serial_half_cells_s": H, "np2_slower_rank_s": P, "excess_over_halving_s": P - S / 2,
                    "not_halving_with_cells_s": H - S / 2, "parallel_own_s": P - H}
    return {"cells": cells, "np2_cells_per_rank": cells[0] * cells[1] * cells[2],
            "what": "serial_half_cells: the same bed serially on the case's cells with half of them in height, as many "
                    "cells as one rank holds at np 2. Per gas part, medians of the rounds: excess_over_halving_s = np 2 - serial/2; of "
                    "it not_halving_with_cells_s = half cells - serial/2 (work that does not halve with the cells), "
                    "parallel_own_s = np 2 - half cells (halo swaps, waiting, the second busy core). The pressure "
                    "solves (and the correctors that hold them) at np 2's V-cycles per CFD step: the serial runs' "
                    "solve times scaled by np 2's count over theirs",
            "p_iterations_per_cfd_step_median": cycles, "split": split}


def plot_gas_profile(doc, path):
    """each part's serial time against twice its np 2 time (perfect scaling: equal bars)"""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    label = {"cfdDemFoam::coupling (DEM, exchange, voidage, drag)": "particles: DEM, exchange,\nvoidage, drag",
             "cfdDemFoam::momentum": "gas: momentum matrix", "cfdDemFoam::pressureCorrector": "gas: pressure correctors",
             "fvMatrix::solve.p": "correctors: p solves", REST_OF_CORRECTOR: "correctors: the rest",
             "cfdDemFoam::CourantNumber": "gas: Courant number"}
    names = [k for k in label if k in doc["gas_profile"]]
    fig, axs = plt.subplots(1, 2, figsize=(11, 4), dpi=120, gridspec_kw={"width_ratios": (1, 2.2)})
    for ax, sel in ((axs[0], names[:1]), (axs[1], names[1:])):
        y = range(len(sel))
        g = doc["gas_profile"]
        # three bars with the run on one rank's cells (--half-cells), else two
        split = doc.get("half_cells", {}).get("split", {})
        half = sel[0] in split
        h = 0.27 if half else 0.38
        off = h if half else 0.2
        ax.barh([i + off for i in y], [g[k]["serial_s_median"] for k in sel], height=h, label="serial", color="C0")
        if half:
            ax.barh(list(y), [2 * split[k]["serial_half_cells_s"] for k in sel], height=h, color="C2",
                    label="serial on one rank's cells (8 mm), p solves at np 2's V-cycles: 2 x")
        ax.barh([i - off for i in y], [2 * g[k]["np2_slower_rank_s_median"] for k in sel], height=h,
                label="np 2: 2 x the slower rank", color="C1")
        for i, k in zip(y, sel):
            ax.text(max(g[k]["serial_s_median"], 2 * g[k]["np2_slower_rank_s_median"],
                        2 * split.get(k, {}).get("serial_half_cells_s", 0.0)) * 1.02, i,
                    "%.2f" % g[k]["np2_efficiency_median"], va="center", fontsize=8)
        ax.set_yticks(list(y))
        ax.set_yticklabels([label.get(k, k) for k in sel], fontsize=8)
        ax.invert_yaxis()
        ax.set_xlabel("s over the run (median of the rounds)")
        ax.set_xlim(0, ax.get_xlim()[1] * 1.12)
    if "half_cells" in doc:     # three bars: the legend below the gas's parts
        axs[1].legend(fontsize=8, loc="upper center", bbox_to_anchor=(0.45, -0.16), ncol=2)
    else:
        axs[1].legend(fontsize=8, loc="lower right")
    fig.suptitle("the paper's developed dry bed, OpenFOAM's profiling, %d rounds; number: np 2 efficiency "
                 "(serial / 2 x np 2)" % doc["repeats"], fontsize=9)
    fig.tight_layout()
    fig.savefig(path)


def wet_split_study(work, build, restart, repeats):
    """the wet/dry cost ratio split into the work (serial wet over serial dry) and what np 2
    loses on each bed: the dry and the wet bed (phi 1e-3, bridges live) of the chosen setting,
    serial and np 2, best of `repeats` by wall time, every round in that order"""
    meas = {"dry_serial": Setting("dry_serial", np=1, **CHOSEN), "dry_np2": Setting("dry_np2", **CHOSEN),
            "wet_serial": Setting("wet_serial", np=1, variant="wet", **CHOSEN),
            "wet_np2": Setting("wet_np2", variant="wet", **CHOSEN)}
    best = speed_study(work, {"split": (ROOT, build)}, restart, repeats, meas)["split"]
    wall = {n: best[n]["wall_s_per_simulated_s"] for n in meas}
    phases = ("dem", "force", "voidage", "exchange", "cfd", "total")
    ph = {n: best[n]["phases"] for n in meas}
    return {
        "what": "the paper's developed bed at the chosen setting, dry and wet (phi 1e-3, bridges live) on the same "
                "particles, serial and np 2; best of repeats by wall time; phases are `cfdDem timing` [s] over the run "
                "(at np 2 the first rank's)",
        "setting": CHOSEN, "repeats": repeats, "runs": best,
        "wet_over_dry_serial": wall["wet_serial"] / wall["dry_serial"],
        "wet_over_dry_np2": wall["wet_np2"] / wall["dry_np2"],
        "np2_efficiency_dry": wall["dry_serial"] / (2 * wall["dry_np2"]),
        "np2_efficiency_wet": wall["wet_serial"] / (2 * wall["wet_np2"]),
        "wet_over_dry_serial_phases": {k: ph["wet_serial"][k] / ph["dry_serial"][k] for k in phases},
        "wet_over_dry_np2_phases": {k: ph["wet_np2"][k] / ph["dry_np2"][k] for k in phases},
    }


def developed_run_bed(spec, option="--developed-beds"):
    """a developed bed of a finished run, given as RUN@T (a run folder of the paper's dry or wet
    case, T its checkpoint in s of gas): (label, Setting fields, its LIGGGHTS restart, the run's
    inputs). The restart is the run's own, with its contact and bridge histories: the wet bed's
    bridges and agglomerates as the run had them, not particles that must find each other again"""
    run, sep, t = spec.rpartition("@")
    if not sep or not run:
        raise SystemExit(f"paper_speed: {option} {spec}: give RUN@T (a run folder and its checkpoint)")
    run = os.path.abspath(run)
    inputs = os.path.join(run, "inputs.json")
    try:
        inp = json.load(open(inputs))
    except (OSError, ValueError) as e:
        raise SystemExit(f"paper_speed: {option} {spec}: cannot read {inputs} ({e}): not a run folder of the "
                         "paper's cases")
    try:
        tnum = float(t)
    except ValueError:
        tnum = None
    folder = [d for d in time_folders(run) if abs(float(d) - tnum) < 1e-9] if tnum is not None else []
    restart = os.path.join(run, folder[0], "liggghts.restart") if folder else None
    if not restart or not os.path.exists(restart):
        have = [d for d in time_folders(run) if os.path.exists(os.path.join(run, d, "liggghts.restart"))]
        raise SystemExit(f"paper_speed: {option} {spec}: no checkpoint {t} with a liggghts.restart in {run} "
                         f"(its checkpoints: {' '.join(have) or 'none'})")
    variant = inp.get("variant")
    if variant not in ("dry", "wet"):
        raise SystemExit(f"paper_speed: {option} {spec}: {inputs}: variant {variant!r}, not dry or wet")
    # the study runs the run's particles with the shipped case's gas and DEM scripts at the
    # chosen setting: a run of another setting or another bed is refused, not measured as one
    case = read_dict(os.path.join(ROOT, "cases", "fluidized-bed-" + variant, "caseParameters"))
    want = {"demTimeStep": [CHOSEN["dt"]], "couplingInterval": [CHOSEN["ci"]], "normalStiffness": [CHOSEN["kn"]]}
    for key in ("nParticles", "particleDiameter", "particleDensity", "bedSize", "cells", "gasVelocity"):
        if key not in case:
            raise SystemExit(f"paper_speed: {option} {spec}: the shipped case's caseParameters has no {key}")
        want[key] = numbers(case[key].value)
    for key, value in want.items():
        try:
            got = [float(x) for x in str(inp[key]).split()]
        except (KeyError, ValueError):
            raise SystemExit(f"paper_speed: {option} {spec}: {inputs}: no number for {key} ({inp.get(key)!r})")
        if len(got) != len(value) or any(abs(g - w) > 1e-9 * abs(w) for g, w in zip(got, value)):
            raise SystemExit(f"paper_speed: {option} {spec}: {inputs}: {key} {inp[key]}, the study's is "
                             + " ".join("%g" % w for w in value))
    fields = {"variant": variant, "restart": restart}
    label = "dry"
    if variant == "wet":
        if not inp.get("liquidContent") or not inp.get("bridgeConvention"):
            raise SystemExit(f"paper_speed: {option} {spec}: {inputs}: no liquidContent or bridgeConvention (a run "
                             "folder of an older Allrun?)")
        fields.update(liquid=inp["liquidContent"], convention=inp["bridgeConvention"])
        phis = inp["liquidContent"].split()
        label = "phi " + (phis[0] if len(set(phis)) == 1 else "/".join(phis)) + " " + inp["bridgeConvention"]
    return f"{label}, {tnum:g} s of gas", fields, restart, inp


def touching_pairs(run, build, every=100):
    """LIGGGHTS' own count of the touching pairs (compute contact/atom: spheres closer than their
    radii's sum, in double precision, each pair counted by both its particles) over a run of
    the prepared serial folder `run`, untimed, with its thermo output edited to print the count
    every `every` DEM steps (LIGGGHTS prints the first and last step of each coupling
    interval's run besides, so the samples come every coupling interval): {step: touching pairs}"""
    p = os.path.join(run, "DEM", "in.fluidize")
    text = open(p).read()
    edited, n = re.subn(r"(?m)^thermo_style\s+custom step atoms c_ke cpu\nthermo\s+\$\{dumpEvery\}$",
                        "compute         touching all contact/atom\n"
                        "compute         touchingSum all reduce sum c_touching\n"
                        f"thermo_style    custom step atoms c_ke cpu c_touchingSum\nthermo          {every}", text)
    if n != 1:
        raise SystemExit(f"paper_speed: {p}: no 'thermo_style custom step atoms c_ke cpu' and 'thermo ${{dumpEvery}}' "
                         "lines to count the touching pairs with (the shipped scripts changed?)")
    open(p, "w").write(edited)
    try:
        timed_run(run, 1, ROOT, build)
    finally:
        open(p, "w").write(text)
    counts, columns = {}, None
    for line in open(os.path.join(run, "log.liggghts")):
        v = line.split()
        if v and v[0] == "Step":
            columns = v if v[-1].startswith("touching") else None   # LIGGGHTS cuts the name
        elif columns and len(v) == len(columns) and v[0].isdigit():
            counts[int(v[0])] = round(float(v[-1]) / 2)
    if not counts:
        raise SystemExit(f"paper_speed: {run}/log.liggghts: no touching-pair counts in its thermo output")
    return counts


def restart_digest(path):
    """the md5 of a LIGGGHTS restart: which particles a measurement started from"""
    import hashlib
    with open(path, "rb") as f:
        return hashlib.md5(f.read()).hexdigest()


def developed_beds_study(work, build, restart, repeats, runs):
    """the cost of the paper's developed beds as their runs had them (wet beds with their
    bridges and agglomerates, from the runs' own checkpoints), each over the headline's dry
    bed (the particles of 0.3 s of gas), serial and np 2, best of `repeats` by wall time,
    every round in the same order; the touching pairs counted by LIGGGHTS in one more run.
    `runs`: (spec, developed_run_bed(spec)) of each bed given"""
    # the headline's two beds: the dry particles of 0.3 s of gas, dry and with the wet case's
    # bridges (phi 1e-3) switched on at the window's start (they form while it is measured)
    beds = {"dry, 0.3 s of gas (the headline's bed)": ({}, restart, None),
            "phi 1e-3 on those particles (the headline's wet bed)": ({"variant": "wet"}, restart, None)}
    for spec, (label, fields, rst, _) in runs:
        beds[label] = (fields, rst, spec)
    meas, names = {}, {}
    for i, (label, (fields, _, _)) in enumerate(beds.items()):
        for np_ in (1, 2):
            name = f"bed{i}_np{np_}"
            meas[name] = Setting(name, np=np_, **dict(CHOSEN, **fields))
            names[name] = (label, np_)
    best = speed_study(work, {"beds": (ROOT, build)}, restart, repeats, meas)["beds"]
    base = {1: best["bed0_np1"]["wall_s_per_simulated_s"], 2: best["bed0_np2"]["wall_s_per_simulated_s"]}
    out = {}
    for name, (label, np_) in names.items():
        e = out.setdefault(label, {"from": beds[label][2] or "the headline's developed bed (its particles alone)"})
        w = best[name]["wall_s_per_simulated_s"]
        ph = best[name]["phases"]
        e["serial" if np_ == 1 else "np2"] = {"wall_s_per_simulated_s": w, "rounds": best[name]["repeats"],
                                               "over_headline_dry": w / base[np_], "phases": ph}
    # the touching pairs over the window: one more, untimed serial run of each bed, with
    # LIGGGHTS' own count at every thermo line (the timed runs print none between dumps)
    for i, label in enumerate(beds):
        run = glob.glob(os.path.join(work, f"beds-bed{i}_np1", "case", "run", "*"))[0]
        counts = touching_pairs(run, build)
        steps = sorted(counts)
        window = [counts[k] for k in steps[1:]]     # the window's steps after the restart's own
        out[label]["touching_pairs"] = {"samples": len(window), "first_step": steps[0], "last_step": steps[-1],
                                        "mean": statistics.mean(window), "min": min(window), "max": max(window),
                                        "at_start": counts[steps[0]]}
        out[label]["restart"] = {"path": os.path.relpath(beds[label][1], ROOT) if beds[label][2] else
                                 os.path.relpath(beds[label][1], build), "md5": restart_digest(beds[label][1]),
                                 "first_dem_step": steps[0]}
        log(f"{label}: touching pairs {out[label]['touching_pairs']['mean']:.0f} "
            f"({min(window)}-{max(window)}) over steps {steps[0]}-{steps[-1]}")
    for label, e in out.items():
        log(f"{label:40s} serial {e['serial']['wall_s_per_simulated_s']:7.1f} s/s ({e['serial']['over_headline_dry']:.2f}), "
            f"np 2 {e['np2']['wall_s_per_simulated_s']:7.1f} s/s ({e['np2']['over_headline_dry']:.2f}), "
            f"touching pairs {e['touching_pairs']['mean']:.0f}")
    return {"what": "the paper's developed beds as their runs had them (each run's own LIGGGHTS checkpoint, "
                    "with its contact and bridge histories), at the chosen setting, serial and np 2, each over the "
                    "headline's dry bed (the particles of 0.3 s of gas) in the same rounds; best of repeats by wall "
                    "time (each run's rounds in `rounds`); the gas of every run starts from the case's initial "
                    "fields, WARMUP s before the window; touching pairs: LIGGGHTS' compute contact/atom in one more, "
                    "untimed serial run of each bed, at every thermo line (the first and last step of each "
                    "coupling interval's run), mean, min and max over the window",
            "setting": CHOSEN, "repeats": repeats, "window_s": Setting("w", **CHOSEN).window(), "beds": out}


def plot_developed_beds(doc, path):
    """each bed's cost over the headline's dry bed, serial and np 2, beside its touching pairs"""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    labels = list(doc["beds"])

    def short(b):
        """a tick label: the bed without its parenthesis, one line per part"""
        return re.sub(r" \(the headline's (.*)\)", r"\n(headline's \1)", b).replace(", ", "\n").replace(" no-overlap", "")
    ticks = [short(b) for b in labels]
    fig, (ax, bx) = plt.subplots(1, 2, figsize=(12, 4.8), dpi=120, gridspec_kw={"width_ratios": [3, 2]})
    for i, key in enumerate(("serial", "np2")):
        ax.bar([x + 0.4 * i for x in range(len(labels))], [doc["beds"][b][key]["over_headline_dry"] for b in labels],
               width=0.38, label="serial" if key == "serial" else "np 2")
    ax.axhline(1.0, color="k", lw=0.6)
    ax.axhline(1.25, color="r", ls="--", lw=0.8, label="target wet / dry 1.25")
    ax.set_xticks([x + 0.2 for x in range(len(labels))])
    ax.set_xticklabels(ticks, fontsize=7, rotation=35, ha="right")
    ax.set_ylabel("wall time per simulated s / the headline's dry bed's")
    top = max(doc["beds"][b][k]["over_headline_dry"] for b in labels for k in ("serial", "np2"))
    ax.set_ylim(0, 1.3 * top)
    ax.legend(fontsize=8, loc="upper left", ncol=3)
    tp = [doc["beds"][b]["touching_pairs"] for b in labels]
    bx.bar(range(len(labels)), [t["mean"] for t in tp], color="tab:gray",
           yerr=[[t["mean"] - t["min"] for t in tp], [t["max"] - t["mean"] for t in tp]], capsize=3)
    bx.set_xticks(range(len(labels)))
    bx.set_xticklabels(ticks, fontsize=7, rotation=35, ha="right")
    bx.set_ylabel("touching pairs, mean over the window")
    fig.suptitle("the paper's developed beds, each from its run's own checkpoint, chosen setting, best of %d" % doc["repeats"],
                 fontsize=9)
    fig.tight_layout()
    fig.savefig(path)


def plot_wet_split(doc, path):
    """per phase: the wet bed's cost over the dry one's, serial and at np 2"""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    phases = ("dem", "force", "voidage", "exchange", "cfd", "total")
    label = {"dem": "DEM", "force": "force", "voidage": "voidage", "exchange": "exchange", "cfd": "gas", "total": "total"}
    fig, ax = plt.subplots(figsize=(8, 4), dpi=120)
    for i, (key, lab) in enumerate((("wet_over_dry_serial_phases", "serial"), ("wet_over_dry_np2_phases", "np 2"))):
        ax.bar([x + 0.4 * i for x in range(len(phases))], [doc[key][k] for k in phases], width=0.38,
               label=f"wet / dry, {lab} (wall: {doc['wet_over_dry_' + ('serial' if i == 0 else 'np2')]:.2f})")
    ax.axhline(1.0, color="k", lw=0.6)
    ax.axhline(1.25, color="r", ls="--", lw=0.8, label="target wet / dry 1.25")
    ax.set_xticks([x + 0.2 for x in range(len(phases))])
    ax.set_xticklabels([label[k] for k in phases])
    ax.set_ylabel("wet phase time / dry phase time")
    ax.legend(fontsize=8)
    ax.set_title("the paper's developed bed, chosen setting, best of %d; np 2 efficiency dry %.2f, wet %.2f"
                 % (doc["repeats"], doc["np2_efficiency_dry"], doc["np2_efficiency_wet"]), fontsize=9)
    fig.tight_layout()
    fig.savefig(path)


def speed_study(work, builds, restart, repeats, meas=None):
    """{build: {measurement: best wall s per simulated s, its rounds, the best run's phases}}, all
    interleaved per round; `meas` {name: Setting}, by default the headline's measurements"""
    meas = meas or {
        "chosen_np2": Setting("chosen_np2", **CHOSEN),
        "chosen_serial": Setting("chosen_serial", np=1, **CHOSEN),
        "dt1e-6_np2": Setting("dt1e-6_np2", **REFERENCE),
        "wet_chosen_np2": Setting("wet_chosen_np2", variant="wet", **CHOSEN),
    }
    # the build before also with the gas cut of its shipped cases (1 x 1 x 2: in height)
    own = {"base": {"chosen_np2_shipped_decomposition": Setting("chosen_np2_112", decomposition=(1, 1, 2), **CHOSEN)}}
    per = {b: dict(meas, **own.get(b, {})) for b in builds}
    out = {b: {} for b in builds}
    runs = {(b, name): prepare(src, build, work, f"{b}-{name}", s, restart)
            for b, (src, build) in builds.items() for name, s in per[b].items()}
    hold(True)
    for r in range(repeats):
        for b, (src, build) in builds.items():
            for name, s in per[b].items():
                run = runs[(b, name)]
                w, ph = timed_run(run, s.np, src, build)
                log(f"  round {r + 1} {b:8s} {name:16s} {w:8.1f} wall s per simulated s, DEM {ph.get('dem', 0):.2f} s, "
                    f"gas {ph.get('cfd', 0):.2f} s")
                e = out[b].setdefault(name, {"wall_s_per_simulated_s": w, "repeats": []})
                e["repeats"].append(w)
                if w <= e["wall_s_per_simulated_s"]:
                    e.update(wall_s_per_simulated_s=w, phases=ph)
    hold(False)
    return out


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--repeats", type=int, default=3)
    ap.add_argument("--base", default=BASE, help="the commit of the build before (default %(default)s)")
    ap.add_argument("--developed", default=None, help="a LIGGGHTS restart of the developed bed to use")
    ap.add_argument("--levers", action="store_true", help="the DEM levers instead of the speed figures")
    ap.add_argument("--contention", action="store_true",
                    help="serial alone, two serial runs at once and np 2 (paper-contention.json)")
    ap.add_argument("--wet-split", action="store_true",
                    help="dry and wet, serial and np 2: the wet/dry ratio's work and parallel parts (paper-wet-split.json)")
    ap.add_argument("--developed-beds", nargs="+", metavar="RUN@T", default=None,
                    help="the developed beds of finished runs (a run folder of the paper's dry or wet case at its "
                    "checkpoint T s), each with its own histories, serial and np 2 against the headline's dry bed "
                    "(paper-developed-beds.json)")
    ap.add_argument("--gas-profile", action="store_true",
                    help="the dry bed serial and np 2 with OpenFOAM's profiling: each part of the step (paper-gas-profile.json)")
    ap.add_argument("--half-cells", action="store_true",
                    help="with --gas-profile: also serially on one rank's share of the cells (8 mm, 16 x 2 x 100): "
                    "what of np 2's loss does not halve with the cells (paper-gas-profile-half-cells.json)")
    ap.add_argument("--against", default=None, metavar="COMMIT",
                    help="a code lever: this build against the build of COMMIT, serial and np 2, the outputs "
                    "compared byte for byte (paper-against-COMMIT.json)")
    ap.add_argument("--only", default="", help="levers: comma-separated subset of: " + ", ".join(LEVERS))
    ap.add_argument("--np", type=int, default=1, help="levers: ranks (default %(default)s)")
    ap.add_argument("--levers-file", default="paper-levers.json",
                    help="levers: the result file's name (.json; its figure: the same name, .png)")
    ap.add_argument("--variant", default=None, choices=("dry", "wet"),
                    help="levers: the paper's dry bed or its wet one (phi 1e-3, bridges live) on the same particles")
    ap.add_argument("--bed", default=None, metavar="RUN@T",
                    help="levers: on the developed bed of a finished run (a run folder of the paper's dry or wet "
                    "case at its checkpoint T s, with its own histories) instead of the headline's; its variant "
                    "is the run's")
    ap.add_argument("--out", default=os.path.join(ROOT, "tests/benchmarks/results"))
    ap.add_argument("--plot", nargs="+", metavar="FILE.json", default=None,
                    help="only redraw the figure (FILE.png) of result files this script wrote; runs nothing")
    ap.add_argument("--hold", default=None, help="a command run as 'CMD STOP' before the timed runs and "
                    "'CMD CONT' after (to pause other work on a shared machine)")
    a = ap.parse_args()
    if a.plot:
        return redraw(a.plot)
    global HOLD
    HOLD = a.hold
    if a.against:
        # before anything runs: a mistyped commit stops here
        r = subprocess.run(["git", "-C", ROOT, "rev-parse", "--short", a.against + "^{commit}"],
                           capture_output=True, text=True)
        if r.returncode != 0:
            raise SystemExit(f"paper_speed: --against {a.against}: not a commit of {ROOT}")
        against = r.stdout.strip()
    # the options' own checks, before the developed bed (0.3 s of gas when it is not there)
    if a.half_cells and not a.gas_profile:
        raise SystemExit("paper_speed: --half-cells goes with --gas-profile")
    if a.levers:
        unknown = [x for x in a.only.split(",") if x and x not in LEVERS]
        if unknown:
            raise SystemExit(f"paper_speed: --only: unknown lever(s) {unknown}; known: {list(LEVERS)}")
        serial = [x for x in a.only.split(",") if x in NP2_ONLY]
        if serial and a.np == 1:
            raise SystemExit(f"paper_speed: the levers {serial} cut the ranks, which a serial run does not have: add --np 2")
    studies = [o for o, on in (("--against", a.against), ("--contention", a.contention), ("--gas-profile", a.gas_profile),
                               ("--wet-split", a.wet_split), ("--developed-beds", a.developed_beds),
                               ("--levers", a.levers)) if on]
    if len(studies) > 1:
        raise SystemExit(f"paper_speed: {' and '.join(studies)}: one study per invocation")
    if a.developed_beds:
        developed_runs = [(spec, developed_run_bed(spec)) for spec in a.developed_beds]
        labels = [r[0] for _, r in developed_runs]
        twice = sorted({x for x in labels if labels.count(x) > 1})
        if twice:
            raise SystemExit(f"paper_speed: --developed-beds: the same bed given twice: {', '.join(twice)}")
    bed = None
    if a.bed:
        if not a.levers:
            raise SystemExit("paper_speed: --bed goes with --levers (for several beds' costs: --developed-beds)")
        label, fields, _, _ = bed = developed_run_bed(a.bed, "--bed")
        if a.variant is not None and a.variant != fields["variant"]:
            raise SystemExit(f"paper_speed: --bed {a.bed} is a {fields['variant']} run, not --variant {a.variant}")
        a.variant = fields["variant"]
    a.variant = a.variant or "dry"
    build = os.environ.get("CFDDEM_BUILD", os.path.join(ROOT, "build"))
    work = os.path.join(build, "paper-speed")
    os.makedirs(work, exist_ok=True)
    chosen = Setting("chosen", np=1, **CHOSEN)
    if a.developed:
        restart = particles_only(os.path.abspath(a.developed), os.path.join(work, "given.restart"), build)
    else:
        restart = developed_bed(work, build, chosen)
    os.makedirs(a.out, exist_ok=True)
    def write(doc, name, plotter):
        """doc as <out>/<name>.json, its figure as <name>.png"""
        doc["measured"] = measured_build()
        # which developed bed every run started from (kept between invocations)
        doc["developed_bed"] = {"restart": os.path.relpath(restart, build), "md5": restart_digest(restart),
                                "made": time.strftime("%Y-%m-%d %H:%M", time.localtime(os.path.getmtime(restart)))}
        path = os.path.join(a.out, name + ".json")
        json.dump(doc, open(path, "w"), indent=1)
        log("wrote " + os.path.relpath(path, ROOT))
        plotter(doc, os.path.join(a.out, name + ".png"))
        log("wrote " + os.path.relpath(os.path.join(a.out, name + ".png"), ROOT) + " and this log, " + name + ".log")
        open(os.path.join(a.out, name + ".log"), "w").write("\n".join(LOG) + "\n")

    if a.against:
        doc = against_study(work, build, restart, against, a.repeats)
        write(doc, "paper-against-" + against, plot_against)
        return 0
    if a.contention:
        doc = contention_study(work, build, restart, a.repeats)
        for k in ("pair_over_alone", "np2_efficiency", "np2_efficiency_against_pair"):
            log(k + ": " + ", ".join("%s %.2f" % kv for kv in doc[k].items()))
        write(doc, "paper-contention", plot_contention)
        return 0
    if a.gas_profile:
        doc = gas_profile_study(work, build, restart, a.repeats, a.half_cells)
        for k, v in doc["gas_profile"].items():
            log(f"{k}: serial {v['serial_s_median']:.3f} s, np 2 {v['np2_slower_rank_s_median']:.3f} s, "
                f"efficiency {v['np2_efficiency_median']:.2f} (best of the rounds {v['np2_efficiency_best']:.2f})")
        if a.half_cells:
            h = doc["half_cells"]
            log("V-cycles per CFD step: " + ", ".join("%s %.1f" % kv for kv in h["p_iterations_per_cfd_step_median"].items()))
            for k, v in h["split"].items():
                log(f"{k}: on one rank's cells serially {v['serial_half_cells_s']:.3f} s; of np 2's "
                    f"{v['excess_over_halving_s']:.3f} s over halving, {v['not_halving_with_cells_s']:.3f} s do not halve "
                    f"with the cells, {v['parallel_own_s']:.3f} s are the parallel run's own")
        write(doc, "paper-gas-profile-half-cells" if a.half_cells else "paper-gas-profile", plot_gas_profile)
        return 0
    if a.wet_split:
        doc = wet_split_study(work, build, restart, a.repeats)
        log(f"wet/dry serial {doc['wet_over_dry_serial']:.2f}, np 2 {doc['wet_over_dry_np2']:.2f}; np 2 efficiency "
            f"dry {doc['np2_efficiency_dry']:.2f}, wet {doc['np2_efficiency_wet']:.2f}")
        write(doc, "paper-wet-split", plot_wet_split)
        return 0
    if a.developed_beds:
        doc = developed_beds_study(work, build, restart, a.repeats, developed_runs)
        write(doc, "paper-developed-beds", plot_developed_beds)
        return 0
    if a.levers:
        only = [x for x in a.only.split(",") if x]
        if a.variant == "wet":
            dry_only = [n for n in (only or LEVERS) if n in DRY_ONLY]
            if only and dry_only:
                raise SystemExit(f"paper_speed: --variant wet: the levers {dry_only} edit a line the wet contact "
                                 "file overrides; use the 'neighbourSkin' and 'bins of the cut-off' levers")
            only = [n for n in (only or LEVERS) if n not in dry_only]
        else:
            wet_only = [n for n in only if n in WET_ONLY]
            if wet_only:
                raise SystemExit(f"paper_speed: the levers {wet_only} edit the wet contact file, which the dry "
                                 "bed does not read; add --variant wet")
            only = [n for n in (only or LEVERS) if n not in WET_ONLY]
        if a.np == 1:
            only = [n for n in only if n not in NP2_ONLY]
        s = Setting("chosen", np=a.np, **dict(CHOSEN, **(bed[1] if bed else {"variant": a.variant})))
        res = lever_study(work, build, restart, s, a.repeats, only)
        doc = {"what": f"levers on the paper's developed {a.variant} bed, np {a.np}, each against the case's own "
                       "scripts in the same round; best of repeats (serial by CPU time, parallel by wall time)",
               "setting": CHOSEN, "variant": a.variant, "np": a.np, "window_s": s.window(), "repeats": a.repeats, "levers": res}
        if bed:
            doc["what"] = doc["what"].replace(f"{a.variant} bed", f"{a.variant} bed ({bed[0]})", 1)
            doc["bed"] = {"label": bed[0], "from": a.bed, "restart": os.path.relpath(bed[2], ROOT),
                          "md5": restart_digest(bed[2])}
        name = a.levers_file[:-len(".json")] if a.levers_file.endswith(".json") else a.levers_file
        write(doc, name, plot_levers)
        return 0
    builds = {"current": (ROOT, build), "base": build_base(a.base, work)}
    res = speed_study(work, builds, restart, a.repeats)
    doc = {"what": "the paper's dry bed (25,000 spheres, 16 x 2 x 200 cells), developed fluidization "
                   f"(the particles of {DEVELOPED_T} s of gas), wall time per simulated second over a window "
                   f"after {WARMUP} s of gas; best of {a.repeats}, all runs of a round interleaved",
           "chosen_setting": CHOSEN, "reference_setting": REFERENCE, "base_commit": a.base}
    for b, r in res.items():
        c, s1, ref, wet = (r[k]["wall_s_per_simulated_s"] for k in
                           ("chosen_np2", "chosen_serial", "dt1e-6_np2", "wet_chosen_np2"))
        doc[b] = {"wall_s_per_simulated_s_np2": c, "wall_s_per_simulated_s_np2_dt1e-6": ref,
                  "wall_s_per_simulated_s_serial": s1, "np2_efficiency": s1 / (2 * c),
                  "wet_over_dry": wet / c, "runs": r}
        if "chosen_np2_shipped_decomposition" in r:
            doc[b]["wall_s_per_simulated_s_np2_shipped_decomposition_1x1x2"] = \
                r["chosen_np2_shipped_decomposition"]["wall_s_per_simulated_s"]
    doc["speedup_np2_vs_base"] = doc["base"]["wall_s_per_simulated_s_np2"] / doc["current"]["wall_s_per_simulated_s_np2"]
    for b in ("base", "current"):
        d = doc[b]
        log(f"{b:8s} np2 {d['wall_s_per_simulated_s_np2']:.0f} s/s (dt 1e-6: {d['wall_s_per_simulated_s_np2_dt1e-6']:.0f}), "
            f"serial {d['wall_s_per_simulated_s_serial']:.0f}, np2 efficiency {d['np2_efficiency']:.2f}, "
            f"wet/dry {d['wet_over_dry']:.2f}")
    write(doc, "paper-speed", plot)
    return 0


def plot_contention(doc, path):
    """per phase: a serial run slowed by a busy second core, and np 2's efficiency against a
    serial run alone and against one sharing the machine"""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    phases = [k for k in ("dem", "force", "voidage", "exchange", "cfd", "total") if k in doc["np2_efficiency"]]
    label = {"dem": "DEM", "force": "force", "voidage": "voidage", "exchange": "exchange", "cfd": "gas", "total": "total"}
    series = [("pair_over_alone", "serial with the other core busy / serial alone"),
              ("np2_efficiency", "np 2 efficiency against serial alone"),
              ("np2_efficiency_against_pair", "np 2 efficiency against serial with the other core busy")]
    fig, ax = plt.subplots(figsize=(8, 4), dpi=120)
    for i, (key, lab) in enumerate(series):
        ax.bar([x + 0.27 * i for x in range(len(phases))], [doc[key][k] for k in phases], width=0.25, label=lab)
    ax.axhline(1.0, color="k", lw=0.6)
    ax.axhline(0.9, color="r", ls="--", lw=0.8, label="target np 2 efficiency 0.9")
    ax.set_xticks([x + 0.27 for x in range(len(phases))])
    ax.set_xticklabels([label[k] for k in phases])
    ax.set_ylim(0.5, 1.4)
    ax.set_ylabel("ratio of the phase's times (1: no loss)")
    ax.legend(fontsize=7, loc="upper center", ncol=2)
    ax.set_title("the paper's developed dry bed, chosen setting, best of %d: what a second busy core costs"
                 % doc["repeats"], fontsize=9)
    fig.tight_layout()
    fig.savefig(path)


def plot_levers(doc, path):
    """each lever's time over the case's: the best of the rounds (what the table cites), its
    best run's DEM and gas phases, and where the file has them each round's own ratio (their
    spread is the machine's noise) and each round's phase pair (DEM over gas, or gas over DEM
    for a pressure lever) over the case's, from which the machine's speed cancels"""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    serial = doc.get("np", 1) == 1
    key = "cpu" if serial else "wall"
    res = doc["levers"]
    names = [n for n in res if n != "case"]
    fig, ax = plt.subplots(figsize=(10.5, max(2.8, 1.2 + 0.5 * (len(names) + 1))), dpi=120)
    shown = set()

    def once(label):
        """a legend entry the first time only"""
        if label in shown:
            return None
        shown.add(label)
        return label
    for y, n in enumerate(names):
        r = res[n]
        if not r or "failed" in r:
            ax.text(1.0, y, "  failed", va="center", fontsize=8, color="r")
            continue
        ax.barh(y, r[key + "_ratio_to_case"] - 1.0, left=1.0, height=0.5, color="tab:blue",
                label=once("best of the rounds"))
        if r.get("dem_s") and res["case"].get("dem_s"):
            ax.plot(r["dem_s"] / res["case"]["dem_s"], y, "D", color="tab:orange", ms=5,
                    label=once("DEM phase, best run"))
        if r.get("cfd_s") and res["case"].get("cfd_s"):
            ax.plot(r["cfd_s"] / res["case"]["cfd_s"], y, "s", color="tab:green", ms=5,
                    label=once("gas phase, best run"))
        # the machine's speed cancels out of a round's phase over the other phase (the DEM's
        # for a gas lever, the gas's for the others: the same work in both runs)
        gas_lever = n.startswith("p ")
        pairs = r.get("gas_over_dem_ratio_to_case_rounds", [])
        pairs = pairs if gas_lever else [1.0 / x for x in pairs]
        if pairs:
            ax.plot(pairs, [y + 0.3] * len(pairs), ".", color="tab:gray", ms=5,
                    label=once("a round's %s over its %s, / the case's" % (("gas", "DEM") if gas_lever else ("DEM", "gas"))))
            ax.plot(statistics.median(pairs), y + 0.3, "v", color="tab:red", ms=6,
                    label=once("their median"))
        case_rounds = {c["round"]: c for c in res["case"].get("rounds", [])}
        own = [c[key + "_s_per_simulated_s"] / case_rounds[c["round"]][key + "_s_per_simulated_s"]
               for c in r.get("rounds", []) if c["round"] in case_rounds]
        if own:
            ax.plot(own, [y] * len(own), "|", color="k", ms=12, label=once("each round"))
    ax.axvline(1.0, color="k", lw=0.8)
    ax.set_yticks(range(len(names)))
    ax.set_yticklabels(names, fontsize=8)
    ax.invert_yaxis()
    ax.set_xlabel("time with the lever / the case's script in the same rounds (%s s per simulated s)"
                  % ("CPU" if serial else "wall"), fontsize=8)
    ax.legend(fontsize=7, loc="upper left", bbox_to_anchor=(1.01, 1.0), borderaxespad=0.0)
    case = res["case"]
    bed = doc.get("variant", "dry") + (" (%s)" % doc["bed"]["label"] if "bed" in doc else "")
    ax.set_title("levers on the paper's developed %s bed, np %s, best of %s; the case: %.0f %s s per simulated s"
                 % (bed, doc.get("np", 1), doc.get("repeats", "?"),
                    case[key + "_s_per_simulated_s"], key), fontsize=9)
    fig.tight_layout()
    fig.savefig(path)


def plot_against(doc, path):
    """this build over the build before: each round's ratio and the best's, serial and np 2,
    and the best runs' phases"""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, (ax, bx) = plt.subplots(1, 2, figsize=(11, 3.6), dpi=120)
    for i, n in enumerate((1, 2)):
        d = doc[f"np{n}"]
        label = "serial (CPU time)" if n == 1 else "np 2 (wall time)"
        ax.plot([i] * len(d["ratio_rounds"]), d["ratio_rounds"], ".", color="tab:gray", ms=6,
                label="each round" if i == 0 else None)
        ax.plot(i, d["ratio_best"], "D", color="tab:blue", ms=7, label="best of the rounds" if i == 0 else None)
        ax.annotate("%.3f" % d["ratio_best"], (i, d["ratio_best"]), xytext=(8, 0), textcoords="offset points",
                    va="center", fontsize=8)
        ks = list(d["phase_ratio_best"])
        bx.barh([j + 0.4 * i for j in range(len(ks))], [d["phase_ratio_best"][k] - 1 for k in ks], left=1,
                height=0.4, label=label)
        bx.set_yticks([j + 0.2 for j in range(len(ks))])
        bx.set_yticklabels(ks)
    ax.axhline(1, color="k", lw=0.8)
    ax.set_xticks([0, 1])
    ax.set_xticklabels(["serial (CPU)", "np 2 (wall)"])
    ax.set_xlim(-0.5, 1.5)
    ax.set_ylabel("this build / the build before")
    ax.set_title(f"against {doc['against_commit']}: time per simulated second", fontsize=9)
    ax.legend(fontsize=7)
    bx.axvline(1, color="k", lw=0.8)
    bx.set_xlabel("phase of the best run: this build / the build before")
    bx.set_title("cfdDem timing's phases", fontsize=9)
    bx.legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(path)
    plt.close(fig)


def redraw(files):
    """the figure of each result file, FILE.png beside FILE.json, by what the file holds"""
    for f in files:
        try:
            doc = json.load(open(f))
        except (OSError, ValueError) as e:
            raise SystemExit(f"paper_speed: --plot {f}: cannot read it as JSON ({e})")
        if "levers" in doc:
            plotter = plot_levers
        elif "pair_over_alone" in doc:
            plotter = plot_contention
        elif "wet_over_dry_serial" in doc:
            plotter = plot_wet_split
        elif "beds" in doc:
            plotter = plot_developed_beds
        elif "gas_profile" in doc:
            plotter = plot_gas_profile
        elif "against_commit" in doc:
            plotter = plot_against
        elif "current" in doc and "base" in doc:
            plotter = plot
        else:
            raise SystemExit(f"paper_speed: --plot {f}: not a result file of this script (no levers, contention, "
                             "wet split, gas profile or headline figures in it)")
        out = (f[:-len(".json")] if f.endswith(".json") else f) + ".png"
        plotter(doc, out)
        log("wrote " + out)
    return 0


def plot(doc, path):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    keys = [("wall_s_per_simulated_s_np2", "chosen, np 2"), ("wall_s_per_simulated_s_serial", "chosen, serial"),
            ("wall_s_per_simulated_s_np2_dt1e-6", "dt 1e-6 s, np 2")]
    fig, ax = plt.subplots(figsize=(7, 4), dpi=120)
    x = range(len(keys))
    for i, b in enumerate(("base", "current")):
        ax.bar([v + 0.38 * i for v in x], [doc[b][k] / 60 for k, _ in keys], width=0.36,
               label=f"{b} ({doc['base_commit'] if b == 'base' else 'this build'})")
    ax.axhline(5, color="r", ls="--", lw=0.8, label="target: 5 min per simulated s (np 2)")
    ax.set_xticks([v + 0.19 for v in x])
    ax.set_xticklabels([lab for _, lab in keys])
    ax.set_ylabel("wall minutes per simulated second")
    ax.set_yscale("log")
    ax.legend(fontsize=8)
    ax.set_title("the paper's dry bed, developed fluidization (same restart, same invocation)", fontsize=9)
    fig.tight_layout()
    fig.savefig(path)


if __name__ == "__main__":
    try:
        sys.exit(main())
    finally:
        hold(False)     # never leave the other work paused
