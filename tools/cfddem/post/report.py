#!/usr/bin/python3
"""After a run (or several): PNG plots of the time series with the runs on the same axes,
front-view snapshots coloured by layer, and the mixing time, into OUT/.

    report.py --run dry cases/fluidized-bed-dry --run wet cases/fluidized-bed-wet \\
              --out results/ --snapshots 0.5 0.7 1.0 1.5 2.5 --weight-per-area 627

The mixing time is the first time after which the Lacey index M stays above 0.8
("not reached" otherwise).  A summary is written to OUT/summary.json.
"""
import argparse
import glob
import json
import math
import os
import sys
import numpy as np

sys.path.insert(0, os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__)))))  # tools/
from cfddem.post import plots                         # noqa: E402
from cfddem.post.dumps import read_dump, dump_files, gas_start_step   # noqa: E402
from cfddem.post import agglomerates as agg            # noqa: E402


# what a report writes into OUT (the per-run figures name their run)
REPORT_FILES = ("summary.json", "time-series.png", "bridges.png", "agglomerates.png",
                "snapshots-*.png", "agglomerates-*.png", "agglomerate-sizes-*.png")


def clear_earlier_report(out):
    """a report of other runs (a wet run before a dry-only one) would leave its figures
    beside this one's: they go, the runs' own data (particles.csv, dumps) stay"""
    gone = sorted({f for pat in REPORT_FILES for f in glob.glob(os.path.join(out, pat))})
    for f in gone:
        os.remove(f)
    if gone:
        print("report: removed the earlier report in %s (%d files); the runs' data are untouched" % (out, len(gone)))


def mixing_time(t, M, threshold=0.8):
    """First time from which M stays above `threshold` to the end (None: not reached). A
    dump whose M is undefined (too few particles per sample block) counts as not mixed:
    the mixing time is the first from which M is known to stay above the threshold."""
    t, M = np.asarray(t), np.asarray(M)
    ok = np.isfinite(M) & (M > threshold)
    if not len(ok) or not ok[-1]:
        return None
    last_bad = np.where(~ok)[0]
    i = last_bad[-1] + 1 if len(last_bad) else 0
    return float(t[i])


def finite_or_none(v):
    """JSON has no NaN: an undefined value is null"""
    return float(v) if v is not None and math.isfinite(v) else None


def since(t, t_from):
    """the rows at t >= t_from; a row at t_from itself is in (its time, from the dump's step,
    may differ in the last bits)"""
    return np.asarray(t) >= t_from - 1e-9 * max(1.0, abs(t_from))


def time_average(t, y, t_from):
    y = np.asarray(y)
    sel = since(t, t_from) & np.isfinite(y)
    return float(np.mean(y[sel])) if sel.any() else float("nan")


# the one time base of the plots and particles.csv: simulated time from the start of the
# settling (OpenFOAM's time folders count gas time: t - t_gas)
TIME_LABEL = "time since the start of settling [s] (gas from the dotted line)"


def dump_clock(case, a):
    """(dt, t_start, step0) that turn a dump's DEM step into time: the options where given,
    else the run's inputs.json (written by the case's Allrun), else 1e-6 s, 0 s, step 0"""
    inputs = {}
    path = os.path.join(case, "inputs.json")
    if os.path.exists(path):
        with open(path) as f:
            inputs = json.load(f)
    dt = a.dt if a.dt is not None else float(inputs.get("demTimeStep", 1e-6))
    t_start = a.t_start if a.t_start is not None else float(inputs.get("settleTime", 0.0))
    if a.step0 is not None:
        step0 = a.step0
    elif "settleTime" in inputs:
        step0 = gas_start_step(dict(inputs, demTimeStep=dt))
    else:
        step0 = 0
    return dt, t_start, step0


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--run", nargs=2, action="append", metavar=("LABEL", "CASE"), required=True)
    ap.add_argument("--out", required=True)
    ap.add_argument("--dumps", default="DEM/post/dump*.liggghts")
    ap.add_argument("--dt", type=float, default=None,
                    help="the coupled run's DEM step [s] (default: the run's inputs.json, else 1e-6)")
    ap.add_argument("--t-start", type=float, default=None,
                    help="simulated time of dump step STEP0 [s] (default: the run's settleTime, else 0)")
    ap.add_argument("--step0", type=int, default=None,
                    help="DEM step at time T_START (the settling may run at another dt than the coupled run; "
                         "default: the run's settling steps, else 0)")
    ap.add_argument("--t-fluidize", type=float, default=None, help="time the gas is switched on [s]")
    ap.add_argument("--snapshots", type=float, nargs="*", default=[])
    ap.add_argument("--zmax", type=float, default=None, help="height shown in snapshots [m]")
    ap.add_argument("--weight-per-area", type=float, default=None, help="W/A [Pa], drawn on the dP plot")
    a = ap.parse_args(argv)
    for name in ("dt", "t_start", "t_fluidize", "weight_per_area", "zmax"):
        v = getattr(a, name)
        if v is not None and not np.isfinite(v):
            ap.error(f"--{name.replace('_', '-')} {v}: not a finite number")

    data = []
    for label, case in a.run:
        path = os.path.join(case, "postProcessing", "particles.csv")
        if not os.path.exists(path):
            print("report: %s: no %s (run the case, or its monitor, first)" % (label, path), file=sys.stderr)
            return 2
        d = plots.read_csv(path)
        if not d or not len(d.get("t", [])):
            print("report: %s: %s has no rows (the run wrote no particle dump yet)" % (label, path), file=sys.stderr)
            return 2
        data.append((label, case, d))
    # the snapshots' dumps, chosen (or refused) before anything is written
    snapshots = []
    for label, case in a.run:
        files = dump_files(os.path.join(case, a.dumps))
        if not files or not a.snapshots:
            continue
        dt, t_start, step0 = dump_clock(case, a)
        steps = {}
        for p in files:
            for s in read_dump(p):
                steps[t_start + (s.step - step0) * dt] = s
        times = sorted(steps)
        # the dumps' spacing: a requested time farther than that from every dump is refused
        # (a wrong DEM step or settling would otherwise pick the same far dump for every time)
        spacing = float(np.median(np.diff(times))) if len(times) > 1 else 0.0
        # a time no dump is near is left out of this run's snapshots (a shorter run in a
        # report of several); when no time is near any dump, the clock is wrong: refused
        chosen, left_out = [], []
        for t in a.snapshots:
            tt = min(steps, key=lambda x: abs(x - t))
            if abs(tt - t) > max(spacing, 1e-9):
                left_out.append(t)
            else:
                chosen.append((steps[tt], "t = %.2f s" % tt))
        if left_out:
            src = ("the run's inputs.json" if os.path.exists(os.path.join(case, "inputs.json"))
                   else "no inputs.json in the run folder: 1e-6 s, step 0 at t = 0 assumed")
            where = ("its dumps span %g-%g s at DEM step %g s, step %d at t = %g s (--dt, --step0, --t-start "
                     "where given, else %s)" % (times[0], times[-1], dt, step0, t_start, src))
            if not chosen:
                print("report: %s: no particle dump near t = %s s: %s"
                      % (label, ", ".join("%g" % t for t in left_out), where), file=sys.stderr)
                return 2
            print("report: %s: no particle dump near t = %s s, left out of its snapshots: %s"
                  % (label, ", ".join("%g" % t for t in left_out), where), file=sys.stderr)
        snapshots.append((label, chosen))
    os.makedirs(a.out, exist_ok=True)
    clear_earlier_report(a.out)

    runs, summary = [], {}
    for label, case, d in data:
        runs.append((label, d))
        t_fl = a.t_fluidize if a.t_fluidize is not None else float(d["t"][0])
        tm = mixing_time(d["t"], d["lacey"])
        n = np.asarray(d["particles"])
        emptied = np.where(n == 0)[0]
        M_ok = np.isfinite(np.asarray(d["lacey"]))
        summary[label] = {
            "case": case,
            "t_end": float(d["t"][-1]),
            # the last defined M (an emptied bed has none at its end)
            "lacey_final": float(np.asarray(d["lacey"])[M_ok][-1]) if M_ok.any() else None,
            "lacey_note": "the Lacey index at the last dump" if M_ok.any() and M_ok[-1] else
                          ("undefined at the end (too few particles in the sample blocks): the last defined value"
                           if M_ok.any() else "undefined in every dump: too few particles per sample block"),
            "mixing_time_s": tm if tm is None else tm - t_fl,
            "mixing_time_note": "first time after the gas is switched on from which M > 0.8 to the end"
                                if tm is not None else "not reached",
            "dp_bed_mean_Pa": finite_or_none(time_average(d["t"], d["dp_bed"], t_fl + 0.1 * (d["t"][-1] - t_fl))),
            "bed_height_mean_m": finite_or_none(time_average(d["t"], d["bed_height"], t_fl + 0.1 * (d["t"][-1] - t_fl))),
            "bed_emptied_at_s": float(d["t"][emptied[0]]) if len(emptied) else None,
        }
        for k in agg.CONTRACT_KEYS:
            v = np.asarray(d.get(k, [np.nan]))
            summary[label][k + "_final"] = finite_or_none(v[-1]) if len(v) else None
        # every input of the run (written by the case's Allrun: bedcase.sh bed_record)
        inputs = os.path.join(case, "inputs.json")
        if os.path.exists(inputs):
            with open(inputs) as f:
                summary[label]["inputs"] = json.load(f)
        summary[label]["weight_per_area_Pa"] = a.weight_per_area
        summary[label]["time_base"] = "t: simulated time from the start of the settling; the gas starts at t_gas_start_s"
        summary[label]["t_gas_start_s"] = t_fl
    hl = {"lacey": [(0.8, "M = 0.8")]}
    if a.weight_per_area:
        hl["dp_bed"] = [(a.weight_per_area, "W/A")]
    plots.time_series(runs, ["lacey", "dp_bed", "bed_height", "mean_ke"],
                      os.path.join(a.out, "time-series.png"),
                      ylabels={"lacey": "Lacey index M", "dp_bed": "bed dP [Pa]",
                               "bed_height": "bed height [m]", "mean_ke": "mean KE [J]"},
                      hlines=hl, xlabel=TIME_LABEL, t_gas=a.t_fluidize,
                      title="%s: the bed over time (particles.csv)" % ", ".join(l for l, _ in runs))
    # the runs with bridges (a dry run's column is undefined throughout: no curve, no figure)
    bridged = [(label, d) for label, d in runs if np.isfinite(np.asarray(d.get("bridges", [np.nan]), float)).any()]
    if bridged:
        plots.time_series(bridged, ["bridges"], os.path.join(a.out, "bridges.png"),
                          ylabels={"bridges": "live liquid bridges"}, xlabel=TIME_LABEL, t_gas=a.t_fluidize,
                          title="%s: live liquid bridges" % ", ".join(l for l, _ in bridged))
    wet = [(label, d) for label, d in runs if np.isfinite(d.get("agglomerates", [np.nan])).any()]
    if wet:
        plots.time_series(wet, list(agg.CONTRACT_KEYS), os.path.join(a.out, "agglomerates.png"),
                          ylabels={"agglomerates": "agglomerates (>= 2)", "agglomerates_10": "agglomerates (>= 10)",
                                   "largest_agglomerate_share": "largest / bed", "mean_agglomerate_size": "mean size (by particle)"},
                          xlabel=TIME_LABEL, t_gas=a.t_fluidize,
                          title="%s: liquid-bridge agglomerates" % ", ".join(l for l, _ in wet))

    for label, chosen in snapshots:
        box = chosen[0][0].box
        plots.snapshot_strip(chosen, box, os.path.join(a.out, "snapshots-%s.png" % label),
                             zmax=a.zmax, suptitle="%s: lower layer blue, upper layer amber" % label)
        if agg.bridge_pairs(chosen[0][0]) is not None:
            plots.agglomerate_strip(chosen, box, os.path.join(a.out, "agglomerates-%s.png" % label),
                                    zmax=a.zmax, suptitle="%s: liquid-bridge agglomerates (largest in colour, single particles grey)" % label)
            plots.size_distribution_plot([(title, agg.agglomerate_stats(s)["size_distribution"]) for s, title in chosen],
                                         os.path.join(a.out, "agglomerate-sizes-%s.png" % label),
                                         title="%s: agglomerate sizes" % label, log_bins=True)
    # written whole or not at all (a NaN from an input is refused before the file is touched)
    path = os.path.join(a.out, "summary.json")
    try:
        text = json.dumps(summary, indent=2, allow_nan=False)
    except ValueError as e:
        print("report: summary.json not written: a value is not finite (%s); check the run's inputs.json" % e,
              file=sys.stderr)
        return 2
    with open(path + ".tmp", "w") as f:
        f.write(text)
    os.replace(path + ".tmp", path)
    fmt = lambda v, f, unit="": "n/a" if v is None else (f % v) + unit   # noqa: E731
    for label, s in summary.items():
        mt = s["mixing_time_s"]
        print("%-8s mixing time %s, final M = %s, <dP> = %s, <H> = %s%s%s"
              % (label, "%.3f s" % mt if mt is not None else "not reached", fmt(s["lacey_final"], "%.3f"),
                 fmt(s["dp_bed_mean_Pa"], "%.1f", " Pa"),
                 fmt(None if s["bed_height_mean_m"] is None else 1e3 * s["bed_height_mean_m"], "%.1f", " mm"),
                 "" if s["agglomerates_final"] is None else
                 ", %d agglomerates at the end (largest %.0f %% of the bed)" % (s["agglomerates_final"], 100 * (s["largest_agglomerate_share_final"] or 0)),
                 "" if s["bed_emptied_at_s"] is None else ", no particles in the bed from t = %.4f s" % s["bed_emptied_at_s"]))
    return 0


if __name__ == "__main__":
    sys.exit(main())
