#!/usr/bin/python3
"""Speed versus error over a whole run of the paper's dry bed (issue 15, item 4), or of its
wet bed (--variant wet).

    speed_vs_error.py --whole [--variant wet] [--tgas 1.2] [--jobs 2] [--only ref,dt5e-6,...] [--work DIR]
                          [--keep] [--previous CSV]
    (--keep: a setting whose run folder in --work has a log is analysed as it is, not run;
     --previous: the settings of an earlier campaign's CSV (its runs, made on another machine
     or at another time) that are not in --only keep their row, run folder or not; the
     default is run again ("anchor") and this campaign's CPU times are scaled by the ratio of
     its two costs, so that costs from machines of different load compare; the CSV's
     campaign column numbers them, 1 being the reference's)

Every setting is the case cases/fluidized-bed-dry made by its own Allrun (--prepare
--dt --ci), from the same settled bed, run for tgas s of gas from the settled bed: the
packed start, the first bubbles, developed fluidization and the mixing of the two layers.
The statistics of a chaotic bed are compared, over gas time T_FROM..tgas:
  - time-averaged pressure drop (inlet pressure less the gas column) and bed height
    (twice the mean particle height), and their fluctuation amplitudes (standard deviations),
  - the dominant frequency of the pressure drop,
  - the mixing time (from which the Lacey index stays above 0.8).
The reference is the paper's DEM dt 1e-6 s with a CFD step of 1e-4 s. A second realisation
of the chosen setting (another order of the atoms in LIGGGHTS, 'atom_modify sort': the
same physics, different round-off, which the chaotic bed amplifies) measures the noise
floor no setting can beat. A step of 1e-5 s resolves the paper's 9e-5 s collision with
fewer than 10 steps, so those settings soften k_n to 640 N/m (collision 1.0e-4 s, the
restitution kept) - the softer spring is part of what they are measured for.
Cost: the CPU time of the solver process (ExecutionTime) per simulated second, whole run.

Writes tests/benchmarks/results/speed-vs-error-paper.csv and speed-vs-error-paper.png.

--variant wet: the same settings on the case cases/fluidized-bed-wet as its caseParameters
sets it (the liquid content and bridge reading it ships with), from the same settled beds
(one per spring), the bridges forming when the gas starts. A wet bed's layers do not mix within a run (the Lacey
index levels off far below 0.8), so its mixing time is replaced by the Lacey index at the end
of the window, compared as a difference (budget 0.05, as the short study's); the dP and
height budgets are the dry bed's. Writes speed-vs-error-paper-wet.csv and .png.
Its settings ramp<n>_*: the case's no-overlap reading made continuous at contact (mikami_overlap
ramp, depth D = f(0)/(n k_n), f(0) the pair's force at contact for the case's liquid and
particles; n = 1 without a number), errors still against the no-overlap reference. The walls
take the same depth, so their ramp, with their larger f(0), is about 4 x stiffer.
"""
import csv
import json
import math
import os
import re
import shutil
import subprocess
import sys
from concurrent.futures import ThreadPoolExecutor

import numpy as np

ROOT = os.environ.get("CFDDEM_ROOT") or os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))
sys.path.insert(0, os.path.join(ROOT, "tools"))
from cfddem.post.plots import read_csv          # noqa: E402
from cfddem.post.report import mixing_time      # noqa: E402
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from speed_vs_error import set_entry, with_gamg_merge_levels, with_piso_correctors, with_pressure_tolerance   # noqa: E402
from mesh_independence import pressure, pressure_series     # noqa: E402
sys.path.insert(0, os.path.join(ROOT, "tests", "plugin"))
import mikami_reference as M                                # noqa: E402

PY = os.environ.get("CFDDEM_PYTHON", "/usr/bin/python3")
T_FROM = 0.2        # [s] of gas: statistics after the packed start and the first bubble
# name: DEM dt [s], couplingInterval, cells in height (4 mm: 200), voidage, k_n [N/m], extra
SETTINGS = {
    "ref":            (1e-6, 100, 200, "divided", 800, ""),
    "dt2e-6":         (2e-6, 50, 200, "divided", 800, ""),
    "dt5e-6":         (5e-6, 20, 200, "divided", 800, ""),
    "dt5e-6_cfd2e-4": (5e-6, 40, 200, "divided", 800, ""),
    "dt5e-6_cfd5e-4": (5e-6, 100, 200, "divided", 800, ""),
    "dt1e-5":         (1e-5, 10, 200, "divided", 640, ""),
    "dt1e-5_cfd2e-4": (1e-5, 20, 200, "divided", 640, ""),
    "dt1e-5_cfd5e-4": (1e-5, 50, 200, "divided", 640, ""),
    "cells8mm":       (1e-5, 20, 100, "divided", 640, ""),
    "centre":         (1e-5, 20, 200, "centre", 640, ""),
    "noise":          (1e-5, 20, 200, "divided", 640, "sort"),
    # the default with the pressure solved to 1e-6 instead of 1e-8 (the gas lever at np 2)
    "ptol1e-6":       (1e-5, 20, 200, "divided", 640, "ptol1e-6"),
    # the default with one or three PISO pressure corrections per CFD step instead of two
    # (PIMPLE's nCorrectors; the gas lever "PISO 1 corrector" of paper_speed.py)
    "ncorr1":         (1e-5, 20, 200, "divided", 640, "ncorr1"),
    "ncorr3":         (1e-5, 20, 200, "divided", 640, "ncorr3"),
    # the default with the pressure's GAMG coarsening two levels at once (mergeLevels 2: half
    # the levels, less work per V-cycle; the gas lever "p GAMG mergeLevels 2"). The cases'
    # setting since this run (part 7); the rows before it ran with mergeLevels 1
    "merge2":         (1e-5, 20, 200, "divided", 640, "merge2"),
    # DEM dt 5e-6 s with the default's softer spring (settled as the default): beside dt5e-6
    # (k_n 800) and the default, it tells the step's effect from the spring's (the wet bed)
    "dt5e-6_kn640":   (5e-6, 20, 200, "divided", 640, ""),
    # the wet bed's no-overlap reading made continuous at contact (mikami_overlap ramp: f(0)
    # falling linearly to zero at the overlap depth f(0)/k_n, the overlap at which the spring
    # alone carries the contact force), at the default's step and at dt 2e-6 s with the same
    # spring and CFD step: whether the force's jump at contact makes the bed depend on dt
    "ramp_dt1e-5":    (1e-5, 20, 200, "divided", 640, "ramp"),
    "ramp_dt2e-6":    (2e-6, 100, 200, "divided", 640, "ramp"),
    # a ten times shallower ramp (depth f(0)/(10 k_n): a pair's contact 11 k_n stiff in it,
    # which dt 2e-6 s resolves; a wall's, with the same depth, about 40 k_n), nearer the
    # no-overlap reading: a resting pair's contact carries f(0)/11, not f(0)/2
    "ramp10_dt2e-6":  (2e-6, 100, 200, "divided", 640, "ramp10"),
    "ramp10_dt5e-6":  (5e-6, 40, 200, "divided", 640, "ramp10"),
    "ramp10_dt1e-5":  (1e-5, 20, 200, "divided", 640, "ramp10"),
    # its second realisation (another order of the atoms, as "noise"): the ramp's own floor
    "ramp10_dt1e-5_noise": (1e-5, 20, 200, "divided", 640, "ramp10+sort"),
    # twenty times shallower: whether the bed converges as the ramp's depth goes to zero
    "ramp20_dt2e-6":  (2e-6, 100, 200, "divided", 640, "ramp20"),
    # the default again, in a later campaign with --previous: the cost anchor of that
    # campaign's runs, and a third realisation (its build's neighbour skin, 0.4 mm instead of
    # 0.2 mm, orders the pair sums differently)
    "anchor":         (1e-5, 20, 200, "divided", 640, "anchor"),
}
# the rest of the grid DEM dt x CFD step x cells in height: the corners the settings above
# leave out (named dt<dt>_cfd<step>, with _cells8mm for 8 mm cells; the paper's stiffness
# k_n 800 N/m where dt resolves its collision with 10 steps, 640 N/m at 1e-5 s)
for _dt, _kn in ((1e-6, 800), (2e-6, 800), (5e-6, 800), (1e-5, 640)):
    for _cfd in (1e-4, 2e-4, 5e-4):
        for _nz, _tail in ((200, ""), (100, "_cells8mm")):
            _ci = round(_cfd / _dt)
            if any(s[:3] == (_dt, _ci, _nz) and s[3] == "divided" and s[5] == "" for s in SETTINGS.values()):
                continue
            _name = "dt%s_cfd%s%s" % (("%.0e" % _dt).replace("e-0", "e-"), ("%.0e" % _cfd).replace("e-0", "e-"), _tail)
            SETTINGS[_name] = (_dt, _ci, _nz, "divided", _kn, "")
NOISE_OF = "dt1e-5_cfd2e-4"     # the setting the second realisation repeats (the default)
COST_NOISE = 0.05               # costs closer than this are not told apart
# the error budget (the statistics a study reports; the noise floor is printed beside)
BUDGET = {"dp_err": 0.05, "height_err": 0.05, "dp_std_err": 0.30, "height_std_err": 0.30,
          "mixing_time_err": 0.20}
# the wet bed's: its layers do not mix within a run, so the Lacey index at the window's end
# (an absolute difference) instead of the mixing time
BUDGETS = {"dry": BUDGET,
           "wet": {**{k: v for k, v in BUDGET.items() if k != "mixing_time_err"}, "lacey_end_err": 0.05}}


def sh(cmd, cwd, log):
    with open(log, "w") as out:
        return subprocess.run(["bash", "-c", f". {ROOT}/etc/cfddem.sh; {cmd}"], cwd=cwd,
                              stdout=out, stderr=subprocess.STDOUT).returncode


def run_folders(top):
    base = os.path.join(top, "run")
    return sorted(os.path.join(base, d) for d in os.listdir(base)
                  if os.path.isdir(os.path.join(base, d))) if os.path.isdir(base) else []


def run_folder(top, variant):
    """the run folder the case's Allrun made in top/run (dry: run/dry; wet: run/phi<phi>-<reading>),
    of the study's variant: a --work folder of the other variant's study is refused, not analysed"""
    runs = run_folders(top)
    if len(runs) != 1:
        raise SystemExit(f"{top}: expected one run folder in run/, found {[os.path.basename(r) for r in runs] or 'none'}")
    inputs = os.path.join(runs[0], "inputs.json")
    try:
        made = json.load(open(inputs)).get("variant")
    except (OSError, ValueError) as e:
        raise SystemExit(f"{inputs}: cannot read it ({e})")
    if made != variant:
        raise SystemExit(f"{inputs}: a run of the {made} case, not of this --variant {variant} study "
                         "(another --work folder for each variant)")
    return runs[0]


def prepare(name, work, tgas, settled_root, variant="dry"):
    dt, ci, nz, voidage, kn, extra = SETTINGS[name]
    top = os.path.join(work, name)
    shutil.rmtree(top, ignore_errors=True)
    shutil.copytree(os.path.join(ROOT, "cases", "fluidized-bed-" + variant), top,
                    ignore=shutil.ignore_patterns("run", "results", "settled"))
    cp = os.path.join(top, "caseParameters")
    set_entry(cp, "gasTime", "%g" % tgas)
    set_entry(cp, "cells", "(16 2 %d)" % nz)
    # the stiffness through the case's own entry: its Allrun writes k_n and the damping of the
    # restitution into run-parameters ('index' variables: a line appended after them is ignored)
    set_entry(cp, "normalStiffness", "%g" % kn)
    # the steps in the case's own entries too: its Allrun checks them (10 steps per collision)
    # before --dt applies; a stiffer spring than the default settles at 5e-6 s (another settled
    # bed, shared by the settings of that spring)
    set_entry(cp, "demTimeStep", "%g" % dt)
    set_entry(cp, "couplingInterval", "%d" % ci)
    if kn > 640:
        set_entry(cp, "settleTimeStep", "5e-6")
    if sh(f"BED_SETTLED_ROOT={settled_root} ./Allrun --prepare --dt {dt:g} --ci {ci}", top,
          os.path.join(top, "prepare.log")) != 0:
        raise SystemExit(f"{name}: preparing failed, see {top}/prepare.log")
    run = run_folder(top, variant)
    set_entry(os.path.join(run, "constant/couplingProperties"), "voidage", voidage)
    par = os.path.join(run, "DEM", "run-parameters.liggghts")
    text = open(par).read()
    if not re.search(r"(?m)^variable kn\s+index %g$" % kn, text):
        raise SystemExit(f"{name}: {par} does not set k_n = {kn:g} N/m")
    if is_ramp(name):
        inp = json.load(open(os.path.join(run, "inputs.json")))
        phis = {float(v) for v in inp["liquidContent"].split()}
        if len(phis) != 1:
            raise SystemExit(f"{name}: the ramp's depth is for one liquid content, the case has {sorted(phis)}")
        depth = ramp_depth(kn, phis.pop(), 0.5 * float(inp["particleDiameter"])) / ramp_n(name)
        text, found = re.subn(r"(?m)^variable mikamiOverlap\s+string none$",
                              'variable mikamiOverlap    string "ramp mikami_overlap_depth %.4g"   # [m]' % depth, text)
        if found != 1:
            raise SystemExit(f"{name}: {par} does not set the no-overlap reading the ramp continues")
        with open(par, "w") as f:
            f.write(text)
    with open(par, "a") as f:
        if extra.split("+")[-1] == "sort":
            f.write("atom_modify sort 500 0.0   # another order of the atoms: a round-off realisation\n")
    fv = os.path.join(run, "system", "fvSolution")
    # the file is read before it is opened for writing (which empties it)
    solution = open(fv).read()
    if extra.startswith("ptol"):
        # the pressure's final tolerance (the p dictionary's 'tolerance 1e-8', which pFinal takes)
        solution = with_pressure_tolerance(solution, extra[4:], fv)
    if extra.startswith("ncorr"):
        # PISO's pressure corrections per CFD step (the case's PIMPLE dictionary: 2)
        solution = with_piso_correctors(solution, int(extra[5:]), fv)
    if extra.startswith("merge"):
        solution = with_gamg_merge_levels(solution, int(extra[5:]), fv)
    with open(fv, "w") as f:
        f.write(solution)
    return run


def star_key(runs):
    """what the star marks among these runs: the default with one thing changed, another reading"""
    extras = {SETTINGS[r["setting"]][5].split("+")[0] for r in runs} | {"centre" for r in runs if r["voidage"] != "divided"}
    changed = [text for key, text in (("centre", "centre voidage"), ("ptol", "pressure 1e-6"),
                                      ("ncorr", "1 or 3 PISO correctors"), ("merge", "GAMG mergeLevels 2"))
               if any(e.startswith(key) for e in extras)]
    parts = ["the default with " + " / ".join(changed)] if changed else []
    if any(e.startswith("ramp") for e in extras):
        parts.append("the bridge ramped at contact (ramp*: another reading, not on the front)")
    return parts or ["the default with one thing changed"]


def ramp_n(name):
    """n of a setting of the continuous reading of the bridge at overlap (mikami_overlap ramp,
    depth f(0)/(n k_n); 'ramp' is n = 1, 'ramp10' n = 10), None for any other setting"""
    reading = SETTINGS[name][5].split("+")[0]
    return int(reading[4:] or 1) if reading.startswith("ramp") else None


def is_ramp(name):
    return ramp_n(name) is not None


def ramp_depth(kn, phi, radius):
    """the overlap [m] at which the spring k_n alone carries a pair's capillary force at contact,
    f(0) of eq. (14) (the paper's liquid, two equal spheres of the bed's radius): mikami_overlap
    ramp's depth for n = 1"""
    return M.force(0.0, phi * M.sphere_volume(radius), radius) / kn


def finished(run):
    log = os.path.join(run, "log.cfdDemFoam")
    return os.path.exists(log) and any(l.startswith("cfdDem timing") for l in open(log))


def run_one(name, run):
    sh("nice -n 5 cfdDemFoam > log.cfdDemFoam 2>&1", run, os.path.join(run, "log.run"))
    return name


def monitor(run, dt):
    """the particle dumps as postProcessing/particles.csv (Lacey index, bed height), on the
    gas time of the run's own settling (its time and step, inputs.json)"""
    col = 0.8 - 25000 * math.pi * 1e-9 / 6 / (0.064 * 0.008)
    inp = json.load(open(os.path.join(run, "inputs.json")))
    t_settle = float(inp["settleTime"])
    step0 = round(t_settle / float(inp["settleTimeStep"]))
    cmd = [PY, os.path.join(ROOT, "tools/cfddem/post/monitor.py"), run, "--t-start", "%g" % t_settle,
           "--step0", str(step0), "--dt", "%g" % dt, "--t-gas", "%g" % t_settle, "--t-end", "10",
           "--block", "0.008", "0.008", "0.008",
           "--box", "0", "0.064", "0", "0.008", "0", "0.8", "--gas-column", str(col),
           "--density", "2500", "--rho-gas", "1.205"]
    subprocess.run(cmd, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)


GAS_COLUMN = 1.205 * 9.81 * (0.8 - 25000 * math.pi * 1e-9 / 6 / (0.064 * 0.008))   # [Pa]


def statistics(name, run, t_end):
    """the run's statistics over T_FROM..t_end of gas, its cost, and how far it got"""
    dt, ci, nz, voidage, kn, extra = SETTINGS[name]
    log = open(os.path.join(run, "log.cfdDemFoam")).read()
    times = [float(x) for x in re.findall(r"(?m)^Time = ([0-9.eE+-]+)$", log)]
    cpu = [float(x) for x in re.findall(r"(?m)^ExecutionTime = ([0-9.eE+-]+) s", log)]
    reached = times[-1] if times else 0.0
    # the solver's largest Courant number of the interstitial gas, the guard's fluid CFL
    courant = [float(x) for x in re.findall(r"(?m)^Courant Number mean: \S+ max: ([0-9.eE+-]+)$", log)]
    stopped = re.search(r"cfdDem guard: (.*?) at DEM step \d+ \(t = ([0-9.eE+-]+) s\)", log)
    row = dict(setting=name, dem_dt=dt, coupling_interval=ci, cfd_dt=dt * ci, cell_dz_mm=800.0 / nz,
               voidage=voidage, normal_stiffness=kn, realisation={"sort": 2, "anchor": 3}.get(extra.split("+")[-1], 1),
               gas_time_reached=reached, cpu_s_per_sim_s=cpu[-1] / reached if cpu and reached else float("nan"),
               courant_max=max(courant, default=float("nan")))
    if stopped and not finished(run):
        row["status"] = "stopped by the guard (%s at t = %s s)" % (stopped.group(1), stopped.group(2))
        return row
    if reached < t_end - 1e-9:
        row["status"] = "incomplete"
        return row
    monitor(run, dt)
    d = read_csv(os.path.join(run, "postProcessing", "particles.csv"))
    tg = d["t"] - float(json.load(open(os.path.join(run, "inputs.json")))["settleTime"])
    sel = (tg >= T_FROM - 1e-9) & (tg <= t_end + 1e-9)
    # the bed's pressure drop: rho p at the inlet less the gas column
    dp, dp_std, f_dom = pressure(run, 1.205, (T_FROM, t_end))[:3]
    tm = mixing_time(tg, d["lacey"])
    row.update(status="ok", dp_mean_Pa=float(dp - GAS_COLUMN), dp_std_Pa=float(dp_std),
               dp_frequency_Hz=float(f_dom),
               bed_height_mm=1e3 * float(np.nanmean(d["bed_height"][sel])),
               bed_height_std_mm=1e3 * float(np.nanstd(d["bed_height"][sel])),
               mixing_time_s=tm if tm is not None else float("nan"), lacey_end=float(d["lacey"][sel][-1]))
    if "agglomerates" in d:
        # a wet run's highest bed in the window (the first lift) and its agglomerates at the
        # window's end (the monitor's count from the bridge partners of the last dump):
        # reported beside the statistics, not budgeted
        row.update(bed_height_max_mm=1e3 * float(np.nanmax(d["bed_height"][sel])),
                   agglomerates_end=float(d["agglomerates"][sel][-1]),
                   largest_agglomerate_share_end=float(d["largest_agglomerate_share"][sel][-1]))
    return row


def errors(row, ref, variant="dry"):
    rel = lambda k: abs(row[k] / ref[k] - 1)   # noqa: E731
    out = dict(dp_err=rel("dp_mean_Pa"), height_err=rel("bed_height_mm"), dp_std_err=rel("dp_std_Pa"),
               height_std_err=rel("bed_height_std_mm"), mixing_time_err=rel("mixing_time_s"),
               dp_frequency_err=rel("dp_frequency_Hz"))
    if variant == "wet":
        out["lacey_end_err"] = abs(row["lacey_end"] - ref["lacey_end"])
    return out


LEGACY_CAMPAIGN = {"earlier": 1, "this": 2}
# the columns' earlier names
RENAMED = {"session": "campaign", "cpu_s_per_sim_s_ref_session": "cpu_s_per_sim_s_ref_campaign"}


def read_previous(path, variant="dry"):
    """{setting: row} of an earlier campaign's CSV (the floor rows left out), numbers as floats"""
    rows = {}
    with open(path) as f:
        reader = csv.DictReader(f)
        # the wet study's CSV has the Lacey index's error, the dry one's has not
        if ("lacey_end_err" in (reader.fieldnames or ())) != (variant == "wet"):
            raise SystemExit(f"--previous {path}: the CSV of a {'wet' if variant == 'dry' else 'dry'} study, "
                             f"not of this --variant {variant} one")
        for r in reader:
            if r["status"] == "floor" or not r["setting"] in SETTINGS:
                continue
            row = {}
            for k, v in r.items():
                if v == "":
                    continue            # not measured (the column of another campaign)
                k = RENAMED.get(k, k)
                try:
                    row[k] = float(v)
                except (TypeError, ValueError):
                    row[k] = v
            row["within_budget"] = r.get("within_budget") == "True"
            # the campaign that ran it, numbered (a CSV written before the numbers says
            # 'earlier' for the reference's campaign, 1, and 'this' for the one after it, 2)
            row["campaign_number"] = int(LEGACY_CAMPAIGN.get(r["campaign"], r["campaign"]))
            row["campaign"] = "earlier"
            rows[r["setting"]] = row
    return rows


def main(a):
    tgas = a.tgas or 1.2
    variant = getattr(a, "variant", None) or "dry"
    budget = BUDGETS[variant]
    tag = "" if variant == "dry" else "-" + variant     # the output files' and work folder's
    unknown = [n for n in (a.only.split(",") if a.only else ()) if n and n not in SETTINGS]
    if unknown:
        # before anything is made: a misspelt name would otherwise settle the bed first
        raise SystemExit(f"speed_vs_error.py --whole --only: unknown setting(s) {', '.join(unknown)}; "
                         f"the settings: {', '.join(SETTINGS)}")
    work = a.work or os.path.join(os.environ.get("CFDDEM_BUILD", os.path.join(ROOT, "build")), "speed-vs-error-whole" + tag)
    os.makedirs(work, exist_ok=True)
    settled = os.path.join(work, "settled")
    # --previous CSV: the settings not run here keep an earlier campaign's row (statistics and
    # cost); this campaign's costs are scaled by the default measured again here ("anchor")
    previous = read_previous(a.previous, variant) if a.previous else {}
    names = [n for n in (a.only.split(",") if a.only else SETTINGS) if n]
    for n in ("ref", NOISE_OF, "noise") + (("anchor",) if previous else ()):
        if n not in names:
            names.insert(0 if n == "ref" else len(names), n)
    names += [n for n in previous if n not in names]
    todo, earlier = [], {}
    for n in names:
        if n in previous and n != "anchor" and n not in (a.only.split(",") if a.only else ()):
            # the earlier campaign's row, even where its run folder is still in --work: that
            # folder is the run the row came from, not one of this campaign (never the anchor:
            # it is this campaign's own measure of the default, whatever --only says)
            earlier[n] = previous[n]
            print(f"  {n:16s} from {a.previous}", flush=True)
            continue
        kept = run_folders(os.path.join(work, n)) if a.keep else []
        if len(kept) == 1 and os.path.exists(os.path.join(kept[0], "log.cfdDemFoam")):
            # finished, stopped by the guard, or still running elsewhere: analysed as it is
            print(f"  {n:16s} kept ({run_folder(os.path.join(work, n), variant)})", flush=True)
            continue
        todo.append((n, prepare(n, work, tgas, settled, variant)))
    with ThreadPoolExecutor(max_workers=a.jobs) as pool:
        for n in pool.map(lambda x: run_one(*x), todo):
            print(f"  {n:16s} done", flush=True)
    rows = [earlier[n] if n in earlier else dict(statistics(n, run_folder(os.path.join(work, n), variant), tgas),
                                                  campaign="this") for n in names]
    ref = next(r for r in rows if r["setting"] == "ref")
    if ref["status"] != "ok":
        raise SystemExit("the reference run did not finish: " + ref["status"])
    # this campaign's CPU times in the units of the reference's campaign
    scale = 1.0
    anchor = next((r for r in rows if r["setting"] == "anchor"), None)
    if ref["campaign"] == "earlier" and any(r["campaign"] == "this" for r in rows):
        if not (anchor and anchor["status"] == "ok" and NOISE_OF in earlier):
            raise SystemExit("--previous: the anchor (the default run again) did not finish: cannot compare costs")
        # the default's cost in the reference campaign's units (its own, if it ran there)
        base = earlier[NOISE_OF].get("cpu_s_per_sim_s_ref_campaign", earlier[NOISE_OF]["cpu_s_per_sim_s"])
        scale = base / anchor["cpu_s_per_sim_s"]
    number = 1 + max((r.get("campaign_number", 0) for r in rows), default=0)
    for r in rows:
        if r["campaign"] == "this":
            r["campaign_number"] = number
            r["cpu_s_per_sim_s_ref_campaign"] = r["cpu_s_per_sim_s"] * scale
        if r["status"] == "ok":
            # an earlier campaign's row against the same reference keeps the errors it was
            # written with (from its unrounded statistics; the CSV keeps four digits)
            if not (r["campaign"] == "earlier" and ref["campaign"] == "earlier" and "dp_err" in r):
                r.update(errors(r, ref, variant))
            r["speedup_vs_ref"] = ref["cpu_s_per_sim_s"] / r.get("cpu_s_per_sim_s_ref_campaign", r["cpu_s_per_sim_s"])
            r["within_budget"] = all(r[k] <= v for k, v in budget.items())
    base = next(r for r in rows if r["setting"] == NOISE_OF)
    noise = next(r for r in rows if r["setting"] == "noise")
    floor = errors(noise, base, variant) if noise["status"] == "ok" and base["status"] == "ok" else {}
    floor3 = errors(anchor, base, variant) if anchor and anchor["status"] == "ok" and base["status"] == "ok" else {}
    keys = ["setting", "status", "campaign", "dem_dt", "coupling_interval", "cfd_dt", "cell_dz_mm", "voidage",
            "normal_stiffness", "realisation", "gas_time_reached", "courant_max", "cpu_s_per_sim_s", "cpu_s_per_sim_s_ref_campaign",
            "speedup_vs_ref", "dp_mean_Pa", "dp_std_Pa",
            "dp_frequency_Hz", "bed_height_mm", "bed_height_std_mm", "mixing_time_s", "lacey_end", "dp_err",
            "height_err", "dp_std_err", "height_std_err", "mixing_time_err", "dp_frequency_err"] \
        + (["lacey_end_err", "bed_height_max_mm", "agglomerates_end", "largest_agglomerate_share_end"]
           if variant == "wet" else []) \
        + ["within_budget"]
    bed = "dry bed"
    if variant == "wet":
        # the liquid and reading of this campaign's runs (the case's caseParameters when they ran)
        made = [n for n in names if n not in earlier]
        inp = json.load(open(os.path.join(run_folder(os.path.join(work, made[0]), variant), "inputs.json")))
        phis = inp["liquidContent"].split()
        bed = "wet bed (phi %s, %s)" % (phis[0] if len(set(phis)) == 1 else "/".join(phis), inp["bridgeConvention"])
    os.makedirs(a.out, exist_ok=True)
    path = os.path.join(a.out, "speed-vs-error-paper%s.csv" % tag)
    with open(path, "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=keys)
        w.writeheader()
        for r in rows:
            w.writerow({k: ("%.4g" % r[k] if isinstance(r.get(k), float) else r.get(k, "")) for k in keys}
                       | {"campaign": r["campaign_number"]})
        if floor:
            w.writerow({"setting": "noise floor (realisation 2 against 1 of %s)" % NOISE_OF, "status": "floor",
                        **{k: "%.4g" % v for k, v in floor.items()}})
        if floor3:
            w.writerow({"setting": "noise floor (realisation 3 against 1 of %s)" % NOISE_OF, "status": "floor",
                        **{k: "%.4g" % v for k, v in floor3.items()}})
    ok = [r for r in rows if r["status"] == "ok" and r["setting"] not in ("ref", "noise", "anchor")]
    # the fastest setting of the case's own model: a ramp setting changes the bridge's reading
    # (another model, not another step), so it is reported beside, never chosen
    another_reading = [r for r in ok if is_ramp(r["setting"])]
    within = [r for r in ok if r["within_budget"] and not is_ramp(r["setting"])]
    best = max(within, key=lambda r: r["speedup_vs_ref"]) if within else None
    # a setting less than COST_NOISE faster than the default is not measurably faster: the
    # default stays (the spread of repeated timings of one run, docs/performance.md)
    default = next((r for r in within if r["setting"] == NOISE_OF), None)
    if best and default and best is not default and best["speedup_vs_ref"] < (1 + COST_NOISE) * default["speedup_vs_ref"]:
        print("%s is %.1f %% cheaper than the default %s, within the timing noise (%g %%): the default stays"
              % (best["setting"], 100 * (best["speedup_vs_ref"] / default["speedup_vs_ref"] - 1), NOISE_OF,
                 100 * COST_NOISE))
        best = default
    plot(rows, floor, tgas, os.path.join(a.out, "speed-vs-error-paper%s.png" % tag),
         floors=((floor, "noise floor (realisation 2 of the default against 1)"), (floor3, "realisation 3 against 1")),
         variant=variant, bed=bed)
    if variant == "wet":
        # a wet bed's window is its start-up: its time series say more than five numbers
        this_runs = [(r["setting"], run_folder(os.path.join(work, r["setting"]), variant)) for r in rows
                     if r["campaign"] == "this" and r["status"] == "ok"]
        plot_series([x for x in this_runs if not is_ramp(x[0])],
                    os.path.join(a.out, "speed-vs-error-paper%s-series.png" % tag), bed, tgas)
        ramps = [x for x in this_runs if is_ramp(x[0]) or x[0] in ("ref", NOISE_OF)]
        if any(is_ramp(n) for n, _ in ramps):
            # the continuous readings against the reference and the shipped setting
            plot_series(ramps, os.path.join(a.out, "speed-vs-error-paper%s-ramp-series.png" % tag), bed, tgas,
                        title="the paper's %s made continuous at contact (mikami_overlap ramp,\n"
                              "depth f(0)/(n k_n)) against the no-overlap runs" % bed.replace(", no-overlap", ""))
    print("wrote " + path)
    if floor:
        print("noise floor: " + ", ".join("%s %.3f" % kv for kv in floor.items()))
    print("fastest within the budget: %s" % (("%s (%.2fx the reference)" % (best["setting"], best["speedup_vs_ref"]))
                                            if best else "none"))
    for r in another_reading:
        print("  another reading of the bridge, %s: %s (%.2fx the reference)"
              % (r["setting"], "within the budget" if r["within_budget"] else "outside the budget", r["speedup_vs_ref"]))
    return 0


def plot_series(runs, path, bed, tgas, title=None):
    """each run's Lacey index, bed height, pressure drop (over 10 ms) and agglomerates against
    the gas time, the reference in black"""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, axes = plt.subplots(4, 1, figsize=(9, 11), dpi=110, sharex=True)
    for k, (name, run) in enumerate(runs):
        d = read_csv(os.path.join(run, "postProcessing", "particles.csv"))
        tg = d["t"] - float(json.load(open(os.path.join(run, "inputs.json")))["settleTime"])
        style = dict(color="k", lw=1.8, zorder=5) if name == "ref" else dict(color="C%d" % k, lw=1.0)
        label = SETTINGS[name]
        label = "%s (dt %g s, CFD %g s, k_n %g%s)" % (name, label[0], label[0] * label[1], label[4],
                                                    ", n = %d" % ramp_n(name) if is_ramp(name) else "")
        axes[0].plot(tg, d["lacey"], label=label, **style)
        axes[1].plot(tg, 1e3 * d["bed_height"], **style)
        tp, dp = pressure_series(run, 1.205)
        # 10 ms means: the CFD step's own fluctuations hide the bed's
        width = max(1, int(round(0.01 / np.median(np.diff(tp)))))
        n = len(dp) // width
        axes[2].plot(tp[:n * width].reshape(n, width).mean(1), dp[:n * width].reshape(n, width).mean(1) - GAS_COLUMN,
                     **style)
        if "agglomerates" in d:
            axes[3].plot(tg, d["agglomerates"], **style)
    axes[2].axhline(25000 * 2500 * math.pi * 1e-9 / 6 * 9.81 / (0.064 * 0.008), color="grey", ls=":", lw=0.8,
                    label="weight / area")
    for ax, lab in zip(axes, ("Lacey index", "bed height [mm]", "pressure drop [Pa], 10 ms means",
                              "agglomerates (>= 2 particles)")):
        ax.set_ylabel(lab)
        ax.grid(alpha=0.3)
        ax.axvspan(0, T_FROM, color="grey", alpha=0.12, lw=0)
    axes[0].legend(fontsize=7)
    axes[2].legend(fontsize=7)
    axes[-1].set_xlabel("gas time [s] (shaded: before the statistics' window)")
    fig.suptitle(title or "the paper's %s: each setting's run against the reference" % bed, fontsize=10)
    fig.tight_layout(rect=(0, 0, 1, 0.98))
    fig.savefig(path)
    plt.close(fig)


def worst_error(r, budget=BUDGET):
    """the largest of a run's errors, each in units of its budget (<= 1: within the budget); a
    statistic that could not be compared (NaN: a mixing time never reached) is infinitely far"""
    e = [r[k] / v for k, v in budget.items()]
    return math.inf if any(x != x for x in e) else max(e)


def plot(rows, floor, tgas, path, floors=(), variant="dry", bed="dry bed"):
    """the Pareto figure: each run's worst error (in units of its budget) against its cost,
    the non-dominated runs joined; below it, the five statistics one by one"""
    budget = BUDGETS[variant]
    worst = lambda r: worst_error(r, budget)    # noqa: E731
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    from matplotlib.lines import Line2D
    colour = {1e-4: "C0", 2e-4: "C1", 5e-4: "C3"}            # by CFD step
    marker = {1e-6: "o", 2e-6: "s", 5e-6: "^", 1e-5: "D"}     # by DEM step
    cost = lambda r: r.get("cpu_s_per_sim_s_ref_campaign", r["cpu_s_per_sim_s"])   # noqa: E731
    ref = next(r for r in rows if r["setting"] == "ref")
    fig = plt.figure(figsize=(18, 10), dpi=110)
    grid = fig.add_gridspec(2, 5, height_ratios=(1.5, 1))
    top = fig.add_subplot(grid[0, :])
    bottom = [fig.add_subplot(grid[1, k]) for k in range(5)]

    def draw(ax, r, y, label):
        fine = r["cell_dz_mm"] < 6
        c = colour.get(round(r["cfd_dt"], 6), "k")
        # the default with one thing changed (its voidage or a solver entry; not a realisation)
        special = r["voidage"] != "divided" or SETTINGS[r["setting"]][5] not in ("", "sort", "anchor")
        ax.scatter(cost(r), y, marker="*" if special else marker.get(r["dem_dt"], "o"), s=70 if special else 42,
                   facecolors=c if fine else "none", edgecolors=c, linewidths=1.4,
                   alpha=0.6 if r["setting"] in ("noise", "anchor") else 1.0, zorder=3)
        if label:
            # the marker says the cells (open: 8 mm), the label the steps
            ax.annotate(r["setting"].replace("_cells8mm", ""), (cost(r), y), xytext=(4, 3),
                        textcoords="offset points", fontsize=6.5)

    runs = [r for r in rows if r["setting"] != "ref"]
    ok = [r for r in runs if r["status"] == "ok"]
    for r in ok:
        # a run with a statistic that could not be compared: at the top of the axis
        draw(top, r, min(worst(r), 12.0), True)
    # the runs the guard stopped: at their cost until then, above the axis' errors (a run
    # that did not finish for another reason is not drawn)
    for r in runs:
        if r["status"].startswith("stopped by the guard"):
            draw(top, r, 12.0, False)
            top.annotate(r["setting"].replace("_cells8mm", "") + ": unstable", (cost(r), 12.0), xytext=(4, -9), textcoords="offset points",
                         fontsize=6.5, color="C3")
    # the Pareto front: the runs no cheaper run beats (the realisations of the default and the
    # other readings of the bridge aside)
    front, best = [], float("inf")
    for r in sorted((r for r in ok if r["setting"] not in ("noise", "anchor") and not is_ramp(r["setting"])), key=cost):
        if worst(r) < best:
            best = worst(r)
            front.append(r)
    top.step([cost(r) for r in front], [worst(r) for r in front], where="post", color="k", lw=0.8,
             alpha=0.5, label="Pareto front")
    top.axhline(1.0, color="r", ls="--", lw=1.0, label="budget (every statistic within its own)")
    # the cost axis: the dry study's fixed range; the wet bed's from its runs
    costs = [c for c in (r.get("cpu_s_per_sim_s_ref_campaign", r.get("cpu_s_per_sim_s")) for r in rows)
             if isinstance(c, float) and math.isfinite(c)]
    xlim = (500, 6e3) if variant == "dry" else (0.7 * min(costs), 1.4 * max(costs))
    # the noise floor in the same units: a second realisation of the default against the first
    for (f, lab), x in zip(floors, (xlim[0] * 1.04, xlim[0] * 3.4)):
        if f:
            y = worst(f)
            top.axhline(y, color="grey", ls=":", lw=0.9)
            top.annotate(lab, (x, y), fontsize=6.5, color="grey", xytext=(0, 2), textcoords="offset points")
    top.axvline(ref["cpu_s_per_sim_s"], color="k", lw=0.6)
    top.annotate("reference (dt 1e-6 s, CFD 1e-4 s, 4 mm)", (ref["cpu_s_per_sim_s"], 0.02), rotation=90,
                 fontsize=7, xytext=(-9, 0), textcoords="offset points")
    top.set_xscale("log")
    top.set_yscale("log")
    top.set_xlim(*xlim)
    top.set_ylim(0.01, 30)
    top.set_xlabel("CPU s per simulated s (whole run, serial)")
    top.set_ylabel("worst error / its budget")
    top.grid(alpha=0.3, which="both")
    keys = [Line2D([], [], color=c, marker="o", ls="", label="CFD step %.0e s" % k) for k, c in colour.items()]
    keys += [Line2D([], [], color="k", marker=m, ls="", mfc="none", label="DEM dt %.0e s" % k) for k, m in marker.items()]
    keys += [Line2D([], [], color="k", marker="o", ls="", label="4 mm cells (filled)"),
             Line2D([], [], color="k", marker="o", mfc="none", ls="", label="8 mm cells (open)"),
             Line2D([], [], color="k", marker="*", ls="", label=" / ".join(star_key(ok)))]
    top.legend(handles=keys + top.get_legend_handles_labels()[0], fontsize=7, ncol=2, loc="lower left")
    panels = [("dp_err", "|dP / dP_ref - 1|"), ("height_err", "|H / H_ref - 1|"),
              ("dp_std_err", "dP fluctuation |std / std_ref - 1|"),
              ("height_std_err", "H fluctuation |std / std_ref - 1|"),
              ("lacey_end_err", "Lacey index at the end |M - M_ref|") if variant == "wet"
              else ("mixing_time_err", "mixing time |t / t_ref - 1|")]
    for ax, (key, lab) in zip(bottom, panels):
        for r in ok:
            draw(ax, r, max(r[key], 1.2e-3), False)     # an error of 0 (the same mixing time) on the axis
        ax.axhline(budget[key], color="r", ls="--", lw=0.8, label="budget")
        if floor:
            ax.axhline(max(floor[key], 1e-4), color="grey", ls=":", lw=0.8, label="noise floor")
        ax.axvline(ref["cpu_s_per_sim_s"], color="k", lw=0.6)
        ax.set_yscale("log")
        ax.set_xscale("log")
        ax.set_ylim(1e-3, 1.0)
        ax.set_xlim(*xlim)
        ax.set_xlabel("CPU s per simulated s")
        ax.set_ylabel(lab)
        ax.grid(alpha=0.3, which="both")
        ax.legend(fontsize=7)
    run = "a whole run" if variant == "dry" else "the start-up"     # a wet window is its first lift and break-up
    fig.suptitle("speed vs error over %s of the paper's %s (%g s of gas, statistics from %g s; "
                 "reference dt 1e-6 s, CFD step 1e-4 s, 4 mm cells); the costs of a later campaign are scaled by its "
                 "run of the default" % (run, bed, tgas, T_FROM), fontsize=9)
    fig.tight_layout(rect=(0, 0, 1, 0.97))
    fig.savefig(path)
