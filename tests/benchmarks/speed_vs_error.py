#!/usr/bin/python3
"""Speed versus error of a bed case over its numerical settings (issue 6).

Every setting starts from the same settled bed (cases/common/settled/) and runs the dry
variant for the same simulated time; the reference is DEM dt 1e-6 s, couplingInterval 100,
4 mm cells, divided voidage. For each setting the script records the wall time per
simulated second (and its ratio to the reference, measured in the same invocation) and
the error against the reference in time-averaged dP, time-averaged bed height and the
Lacey index curve (max abs difference). A repeat of the reference from a perturbed bed
(the settling seed changed) measures the chaotic noise floor that no setting can beat.

    speed_vs_error.py [--case quickstart] [--tgas 0.6] [--jobs 2] [--only ref,dt2e-6,...]

Writes tests/benchmarks/results/speed-vs-error.csv (one table, a row per case and setting:
the rows of other cases already there are kept) and speed-vs-error.png (the quickstart) or
speed-vs-error-<case>.png, and prints the fastest setting within the error budget (5 % in dP
and bed height, 0.05 in M).  The paper case:
    speed_vs_error.py --case fluidized-bed-dry --tgas 0.5 --only dt5e-6
The paper's bed over a whole run (1.2 s of gas, statistics and mixing time; issue 15):
    speed_vs_error.py --whole [--variant wet] [--keep --work DIR]     (speed_vs_error_whole.py)
"""
import argparse
import csv
import os
import re
import shutil
import subprocess
import sys
import time
from concurrent.futures import ThreadPoolExecutor

ROOT = os.environ.get("CFDDEM_ROOT") or os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))
sys.path.insert(0, os.path.join(ROOT, "tools"))
from cfddem.post.plots import read_csv  # noqa: E402
import numpy as np  # noqa: E402

BUDGET = {"dp": 0.05, "height": 0.05, "lacey": 0.05}

# name: (DEM dt, couplingInterval, cells per 4 mm reference cell edge factor, voidage, seed)
SETTINGS = {
    "ref":        (1e-6, 100, 1.0, "divided", None),
    "noise":      (1e-6, 100, 1.0, "divided", 32452843),   # perturbed bed: the noise floor
    "dt2e-6":     (2e-6, 50, 1.0, "divided", None),        # same CFD step 1e-4 s
    "dt5e-6":     (5e-6, 20, 1.0, "divided", None),
    "ci50":       (1e-6, 50, 1.0, "divided", None),
    "ci200":      (1e-6, 200, 1.0, "divided", None),
    "dt2e-6ci100": (2e-6, 100, 1.0, "divided", None),      # CFD step 2e-4 s
    "cells8mm":   (1e-6, 100, 2.0, "divided", None),
    "centre":     (1e-6, 100, 1.0, "centre", None),
}


def sh(cmd, cwd=None, log=None):
    out = open(log, "w") if log else subprocess.DEVNULL
    r = subprocess.run(["bash", "-c", cmd], cwd=cwd, stdout=out, stderr=subprocess.STDOUT)
    if log:
        out.close()
    return r.returncode


def case_params(case):
    """BED_* of the case: its caseParameters, read and checked by the case scripts' own
    reader (tools/cfddem/case/parameters.py shell, what Allrun evaluates)"""
    import shlex
    r = subprocess.run([os.environ.get("CFDDEM_PYTHON", "/usr/bin/python3"),
                        os.path.join(ROOT, "tools/cfddem/case/parameters.py"), "shell", case],
                       capture_output=True, text=True)
    if r.returncode != 0:
        raise SystemExit(f"speed_vs_error: {case}/caseParameters: {r.stderr.strip() or r.stdout.strip()}")
    env = {}
    for line in r.stdout.splitlines():
        key, eq, value = line.partition("=")
        if eq and re.fullmatch(r"BED_[A-Z_0-9]+", key):
            env[key] = " ".join(shlex.split(value))
    missing = [k for k in ("BED_N", "BED_LX", "BED_LY", "BED_LZ", "BED_TSETTLE", "BED_SETTLE_DT", "BED_DT",
                           "BED_BLOCK", "BED_TGAS") if not env.get(k)]
    if missing:
        raise SystemExit(f"speed_vs_error: {case}/caseParameters gives no {', '.join(missing)}")
    return env


def dump_times(env):
    """Particle-dump and VTK intervals [s] of the case (the same simulated times at every dt;
    --dump-interval overrides the case's)."""
    dump = float(env.get("SVE_DUMP_INTERVAL") or env.get("BED_DUMP_S") or 0.02)
    vtk = float(env.get("BED_VTK_S") or 0.1)
    return dump, vtk


def set_entry(path, key, value):
    s = open(path).read()
    s2, n = re.subn(r"(?m)^([ \t]*%s[ \t]+)[^;\n]*;" % re.escape(key), r"\g<1>%s;" % value, s)
    if n == 0:
        raise SystemExit("%s: no entry %s" % (path, key))
    open(path, "w").write(s2)


# the pressure's dictionary `p` in a case's fvSolution: its opening, its entries, its closing
P_DICTIONARY = re.compile(r"(?s)(\n    p\n    \{)(.*?)(\n    \})")


def p_dictionary(text, where="system/fvSolution"):
    """the pressure's dictionary `p` in fvSolution's text, as a match of P_DICTIONARY (group
    2: its entries and comments); it must be there and hold entries only"""
    block = P_DICTIONARY.search(text)
    if not block:
        raise SystemExit(f"{where}: no pressure dictionary 'p'")
    if "{" in re.sub(r"//[^\n]*", "", block.group(2)):
        raise SystemExit(f"{where}: the p dictionary has a sub-dictionary; its editors expect entries only")
    return block


def with_p_entries(text, where="system/fvSolution", solver=None, drop=(), **entries):
    """fvSolution's text with the pressure's dictionary `p` (which pFinal takes) edited in
    place, its order and comments kept: each of `entries` set (a new one after the solver
    line; a value in braces is a sub-dictionary), each of `drop` removed with the comment
    just above it (OpenFOAM's default then). `solver`: the solver p must have"""
    block = p_dictionary(text, where)
    body = block.group(2)
    if solver and not re.search(r"(?m)^\s*solver\s+%s;" % re.escape(solver), body):
        raise SystemExit(f"{where}: the p dictionary's solver is not {solver}")
    for key in drop:
        body, n = re.subn(r"(?m)(\n[ \t]*//[^\n]*)*\n[ \t]*%s[ \t]+[^;\n]*;" % re.escape(key), "", body)
        if n != 1:
            raise SystemExit(f"{where}: the p dictionary has no '{key}' to drop")
    for key, value in entries.items():
        line = "%-15s %s" % (key, value) if str(value).startswith("{") else "%-15s %s;" % (key, value)
        body, n = re.subn(r"(?m)^([ \t]*)%s[ \t]+[^;\n]*;" % re.escape(key), lambda m: m.group(1) + line, body)
        if n == 0:
            body, n = re.subn(r"(?m)^([ \t]*)(solver[ \t]+[^;\n]*;)$",
                              lambda m: m.group(1) + m.group(2) + "\n" + m.group(1) + line, body, count=1)
        if n != 1:
            raise SystemExit(f"{where}: cannot set '{key}' in the p dictionary")
    return text[:block.start(2)] + body + text[block.end(2):]


def with_pressure_tolerance(text, tol, where="system/fvSolution"):
    """fvSolution's text with the pressure's final tolerance `tol` (the p dictionary's
    'tolerance 1e-8', which pFinal takes)"""
    if not re.search(r"(?m)^\s*tolerance\s+1e-8;", p_dictionary(text, where).group(2)):
        raise SystemExit(f"{where}: no 'tolerance 1e-8' (the pressure's) to change")
    return with_p_entries(text, where, tolerance=tol)


def with_gamg_merge_levels(text, n, where="system/fvSolution"):
    """fvSolution's text with the pressure's GAMG coarsening `n` levels at once (its
    mergeLevels, OpenFOAM's default 1)"""
    return with_p_entries(text, where, solver="GAMG", mergeLevels=n)


def with_piso_correctors(text, n, where="system/fvSolution"):
    """fvSolution's text with `n` PISO pressure corrections per CFD step (PIMPLE's
    nCorrectors; the last is always solved to pFinal, so continuity holds to its tolerance)"""
    new, k = re.subn(r"(?m)^(\s*nCorrectors\s+)\d+;", r"\g<1>%d;" % n, text, count=1)
    if k != 1:
        raise SystemExit(f"{where}: no 'nCorrectors' entry to change")
    return new


def prepare(name, setting, case, work, env, tgas):
    """The run folder of one setting: bed_prepare (cases/common/bedcase.sh) writes the
    DEM dt, couplingInterval, CFD step and dump intervals from BED_DT, BED_CI, BED_DUMP,
    BED_VTK; here only the voidage method and the mesh are set."""
    dt, ci, coarsen, voidage, seed = setting
    run = os.path.join(work, name)
    e = dict(env)
    t_dump, t_vtk = dump_times(env)
    # this setting's DEM step and interval; the bed settles once, at BED_SETTLE_DT;
    # dumps at the same simulated times whatever dt
    e.update(BED_DT="%g" % dt, BED_CI=str(ci),
             BED_DUMP=str(round(t_dump / dt)), BED_VTK=str(round(t_vtk / dt)))
    if seed:
        e["BED_SETTLED_ROOT"] = os.path.join(work, "settled-seed%d" % seed)
    exports = " ".join("%s=%r" % kv for kv in e.items())
    script = f"""set -e; export {exports}; . {ROOT}/etc/cfddem.sh; . {ROOT}/cases/common/bedcase.sh
settled=$(bed_settle_dir)
bed_settle "$settled" > {work}/{name}.settle.log 2>&1
bed_prepare {case} {run} contact.liggghts 0 "$settled/settled.restart" {tgas}
"""
    if seed:
        # the perturbed bed: the same script with another insertion seed
        script = script.replace('bed_settle "$settled"',
                                'BED_SETTLE_SEED=%d bed_settle "$settled"' % seed)
    if sh(script, log=os.path.join(work, name + ".prepare.log")) != 0:
        raise SystemExit("%s: preparing failed, see %s/%s.prepare.log" % (name, work, name))
    set_entry(os.path.join(run, "constant/couplingProperties"), "voidage", voidage)
    if coarsen != 1.0:
        bm = os.path.join(run, "system/blockMeshDict")
        s = open(bm).read()
        m = re.search(r"\((\d+) (\d+) (\d+)\) simpleGrading", s)
        n = [max(1, int(round(int(v) / coarsen))) for v in m.groups()]
        s = s.replace(m.group(0), "(%d %d %d) simpleGrading" % tuple(n))
        open(bm, "w").write(s)
        if sh("blockMesh > log.blockMesh 2>&1", cwd=run) != 0:
            raise SystemExit("%s: blockMesh failed" % name)
    return run


def run_one(name, run, env, tgas):
    col = float(env["BED_LZ"]) - int(env["BED_N"]) * np.pi * 1e-9 / 6 / (float(env["BED_LX"]) * float(env["BED_LY"]))
    t0 = time.time()
    rc = sh(f". {ROOT}/etc/cfddem.sh; cfdDemFoam", cwd=run, log=os.path.join(run, "log.cfdDemFoam"))
    wall = time.time() - t0
    if rc != 0:
        return name, None, wall
    ts = float(env["BED_TSETTLE"])
    # the coupled run's steps count on from the end of the settling (at BED_SETTLE_DT)
    dt = SETTINGS[name][0]
    mon = [os.environ.get("CFDDEM_PYTHON", "/usr/bin/python3"), os.path.join(ROOT, "tools/cfddem/post/monitor.py"), run,
           "--t-start", str(ts), "--step0", str(round(ts / float(env["BED_SETTLE_DT"]))), "--dt", str(dt),
           "--t-gas", str(ts), "--t-end", str(ts + tgas), "--block", *env["BED_BLOCK"].split(),
           "--box", "0", env["BED_LX"], "0", env["BED_LY"], "0", env["BED_LZ"], "--gas-column", str(col)]
    subprocess.run(mon, stdout=subprocess.DEVNULL)
    cpu = None
    for line in open(os.path.join(run, "log.cfdDemFoam")):
        m = re.match(r"ExecutionTime = ([\d.eE+-]+) s", line)
        if m:
            cpu = float(m.group(1))
    return name, cpu, wall


def metrics(d, t_from):
    sel = d["t"] >= t_from
    return (float(np.nanmean(d["dp_bed"][sel])), float(np.nanmean(d["bed_height"][sel])))


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--case", default="quickstart")
    ap.add_argument("--tgas", type=float, default=None, help="fluidization time [s] (default: the case's)")
    ap.add_argument("--jobs", type=int, default=2)
    ap.add_argument("--only", default="", help="comma-separated subset of: " + ",".join(SETTINGS))
    ap.add_argument("--work", default=None)
    ap.add_argument("--dump-interval", type=float, default=None,
                    help="particle dumps (Lacey, bed height) every this many simulated s (default: the case's)")
    ap.add_argument("--out", default=os.path.join(ROOT, "tests/benchmarks/results"))
    ap.add_argument("--whole", action="store_true",
                    help="the paper's bed over a whole run (speed_vs_error_whole.py): --tgas, --only, --jobs, --work")
    ap.add_argument("--keep", action="store_true", help="--whole: keep the runs already in --work (finished or stopped)")
    ap.add_argument("--variant", default="dry", choices=("dry", "wet"),
                    help="--whole: the paper's dry bed (default) or its wet case as its caseParameters sets it")
    ap.add_argument("--previous", default=None, help="--whole: an earlier campaign's speed-vs-error-paper.csv whose "
                    "rows stand for the settings not run now (costs scaled by the default, run again)")
    a = ap.parse_args()
    if a.variant != "dry" and not a.whole:
        ap.error("--variant goes with --whole (the short study runs --case)")
    if a.whole:
        sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
        import speed_vs_error_whole
        return speed_vs_error_whole.main(a)
    case = a.case if os.path.isdir(a.case) else os.path.join(ROOT, "cases", a.case)
    if not os.path.isfile(os.path.join(case, "Allrun")):
        ap.error(f"--case {a.case}: no Allrun in {case} (a bed case: quickstart, or a folder made from it)")
    names = [n for n in (a.only.split(",") if a.only else SETTINGS) if n]
    unknown = [n for n in names if n not in SETTINGS]
    if unknown:
        ap.error(f"--only: unknown setting(s) {', '.join(unknown)}; the settings: {', '.join(SETTINGS)}")
    env = case_params(case)
    if a.dump_interval:
        env["SVE_DUMP_INTERVAL"] = str(a.dump_interval)
    tgas = a.tgas or float(env["BED_TGAS"])
    if "ref" not in names:
        names.insert(0, "ref")
    work = a.work or os.path.join(ROOT, "build", "speed-vs-error", os.path.basename(case))
    shutil.rmtree(work, ignore_errors=True)
    os.makedirs(work)
    print("speed vs error: %s, %g s of gas, settings %s, work %s" % (case, tgas, ",".join(names), work), flush=True)
    runs = {n: prepare(n, SETTINGS[n], case, work, env, tgas) for n in names}
    results = {}
    with ThreadPoolExecutor(max_workers=a.jobs) as pool:
        for name, cpu, wall in pool.map(lambda n: run_one(n, runs[n], env, tgas), names):
            results[name] = (cpu, wall)
            print("  %-12s %s" % (name, "FAILED" if cpu is None else "cpu %.0f s, wall %.0f s" % (cpu, wall)), flush=True)

    ts = float(env["BED_TSETTLE"])
    t_from = ts + 0.25 * tgas            # time averages after the start-up transient
    if results["ref"][0] is None:
        raise SystemExit(f"speed_vs_error: the reference run failed, see {runs['ref']}/log.cfdDemFoam")
    ref = read_csv(os.path.join(runs["ref"], "postProcessing/particles.csv"))
    if len(ref.get("t", [])) < 2 or not (ref["t"] >= t_from).any():
        raise SystemExit(f"speed_vs_error: the reference run's particles.csv has {len(ref.get('t', []))} rows, none "
                         f"after {t_from:g} s: too short a --tgas for the case's dump interval "
                         f"({dump_times(env)[0]:g} s); nothing written")
    dp0, h0 = metrics(ref, t_from)
    cpu0 = results["ref"][0]
    rows = []
    for n in names:
        cpu, wall = results[n]
        dt, ci, coarsen, voidage, seed = SETTINGS[n]
        row = {"setting": n, "dem_dt": dt, "coupling_interval": ci, "cfd_dt": dt * ci,
               "cell_mm": 4.0 * coarsen, "voidage": voidage, "perturbed_bed": bool(seed)}
        if cpu is None:
            row.update(status="failed")
            rows.append(row)
            continue
        d = read_csv(os.path.join(runs[n], "postProcessing/particles.csv"))
        dp, h = metrics(d, t_from)
        # Lacey curves at the reference's dump times
        m_ref = np.interp(ref["t"], d["t"], d["lacey"])
        dm = float(np.nanmax(np.abs(m_ref - ref["lacey"])))
        row.update(status="ok", cpu_s_per_sim_s=cpu / tgas, speedup_vs_ref=cpu0 / cpu,
                   dp_mean_Pa=dp, dp_err=abs(dp / dp0 - 1), bed_height_mm=1e3 * h, height_err=abs(h / h0 - 1),
                   lacey_max_abs_diff=dm,
                   within_budget=bool(abs(dp / dp0 - 1) <= BUDGET["dp"] and abs(h / h0 - 1) <= BUDGET["height"]
                                      and dm <= BUDGET["lacey"]))
        rows.append(row)
    os.makedirs(a.out, exist_ok=True)
    keys = ["case", "setting", "status", "dem_dt", "coupling_interval", "cfd_dt", "cell_mm", "voidage", "perturbed_bed",
            "cpu_s_per_sim_s", "speedup_vs_ref", "dp_mean_Pa", "dp_err", "bed_height_mm", "height_err",
            "lacey_max_abs_diff", "within_budget"]
    csv_path = os.path.join(a.out, "speed-vs-error.csv")
    # one table for every case: the rows of the other cases are kept (a table written
    # before the column `case` existed holds the quickstart)
    cname = os.path.basename(os.path.normpath(case))
    kept = []
    if os.path.exists(csv_path):
        with open(csv_path, newline="") as f:
            kept = [dict(r, case=r.get("case") or "quickstart") for r in csv.DictReader(f)]
        kept = [r for r in kept if r["case"] != cname]
    for r in rows:
        r["case"] = cname
    with open(csv_path, "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=keys)
        w.writeheader()
        for r in kept:
            w.writerow({k: r.get(k, "") for k in keys})
        for r in rows:
            w.writerow({k: ("%.4g" % r[k] if isinstance(r.get(k), float) else r.get(k, "")) for k in keys})
    ok = [r for r in rows if r.get("status") == "ok" and not r["perturbed_bed"] and r["setting"] != "ref"]
    within = [r for r in ok if r["within_budget"]]
    best = max(within, key=lambda r: r["speedup_vs_ref"]) if within else None
    noise = next((r for r in rows if r["perturbed_bed"] and r.get("status") == "ok"), None)

    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, axes = plt.subplots(1, 3, figsize=(13, 4), dpi=120)
    for ax, key, lab, lim in zip(axes, ["dp_err", "height_err", "lacey_max_abs_diff"],
                                 ["|dP / dP_ref - 1|", "|H / H_ref - 1|", "max |M - M_ref|"],
                                 [BUDGET["dp"], BUDGET["height"], BUDGET["lacey"]]):
        for r in rows:
            if r.get("status") != "ok":
                continue
            ax.scatter(r["cpu_s_per_sim_s"], r[key],
                       marker="*" if r["setting"] == "ref" else "x" if r["perturbed_bed"] else "o")
            ax.annotate(r["setting"], (r["cpu_s_per_sim_s"], r[key]), fontsize=7)
        ax.axhline(lim, color="r", ls="--", lw=0.8, label="budget")
        ax.set_xlabel("CPU s per simulated s")
        ax.set_ylabel(lab)
        ax.grid(alpha=0.3)
        ax.legend(fontsize=7)
    fig.suptitle("speed vs error, %s (reference: dt 1e-6 s, couplingInterval 100, 4 mm cells, divided); "
                 "* = reference, x = perturbed bed (noise floor)" % os.path.basename(case), fontsize=8)
    fig.tight_layout()
    fig.savefig(os.path.join(a.out, "speed-vs-error.png" if cname == "quickstart" else "speed-vs-error-%s.png" % cname))
    print("wrote %s" % csv_path)
    if noise:
        print("noise floor (perturbed bed): dP %.1f %%, H %.1f %%, M %.3f"
              % (100 * noise["dp_err"], 100 * noise["height_err"], noise["lacey_max_abs_diff"]))
    print("fastest within the budget: %s" % (("%s (%.2fx the reference)" % (best["setting"], best["speedup_vs_ref"]))
                                            if best else "none"))
    return 0


if __name__ == "__main__":
    sys.exit(main())
