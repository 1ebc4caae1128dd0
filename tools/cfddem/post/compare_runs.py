#!/usr/bin/python3
"""The figures of several runs side by side, from their postProcessing/particles.csv: the
Lacey index at chosen times, the mixing time, the highest bed, the time-averaged bed height
and pressure drop, the agglomerates and the mean kinetic energy; a markdown table on
stdout and the same numbers as JSON (--json).

    compare_runs.py --run dry RUN_OR_CSV --run wet RUN_OR_CSV [--t-gas 0.5] [--t-from 0.7] \\
                    [--times 1.0 1.5 2.0 2.5] [--weight-per-area 626.7] [--json OUT.json]

RUN_OR_CSV is a run folder (its postProcessing/particles.csv) or the CSV itself. The
mixing time is report.py's (M > 0.8 from then to the end), counted from --t-gas; the
averages are over t >= --t-from. A value a run does not reach (a time past its end, a dry
run's agglomerates) is shown as "-".
"""
import argparse
import json
import math
import os
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__)))))  # tools/
from cfddem.post.plots import read_csv as read_columns  # noqa: E402
from cfddem.post.report import finite_or_none, mixing_time, since, time_average  # noqa: E402


def read_csv(path):
    """particles.csv as {column: float array}; a missing file, no rows or a missing column is
    an error naming it"""
    if os.path.isdir(path):
        path = os.path.join(path, "postProcessing", "particles.csv")
    if not os.path.isfile(path):
        sys.exit(f"compare_runs: ERROR: {path}: no such file (a run folder with postProcessing/particles.csv, or the CSV)")
    data = read_columns(path)
    if not data or not len(data.get("t", [])):
        sys.exit(f"compare_runs: ERROR: {path}: no rows")
    for need in ("t", "lacey", "bed_height", "dp_bed", "mean_ke"):
        if need not in data:
            sys.exit(f"compare_runs: ERROR: {path}: no column '{need}'")
    return data


def json_ready(v):
    """the figures with every undefined number (nan) as None: JSON has no NaN"""
    if isinstance(v, dict):
        return {k: json_ready(x) for k, x in v.items()}
    if isinstance(v, list):
        return [json_ready(x) for x in v]
    return finite_or_none(v) if isinstance(v, float) else v


def at(d, key, t, tol=1e-6):
    """the value of a column at the dump at time t (nan when there is none or no such column)"""
    if key not in d:
        return math.nan
    i = np.where(np.abs(d["t"] - t) < tol)[0]
    return float(d[key][i[0]]) if len(i) else math.nan


def figures(d, t_gas, t_from, times):
    """one run's figures (nan where it has none)"""
    tm = mixing_time(d["t"], d["lacey"])
    h, window = d["bed_height"], since(d["t"], t_from)
    ok = np.isfinite(h)
    imax = int(np.argmax(np.where(ok, h, -np.inf)))
    return {
        "t_end": float(d["t"][-1]),
        "lacey": {f"{t:g}": at(d, "lacey", t) for t in times},
        "mixing_time_s": None if tm is None else tm - t_gas,
        "highest_bed_m": float(h[imax]), "highest_bed_at_s": float(d["t"][imax]),
        "bed_height_mean_m": time_average(d["t"], h, t_from),
        "bed_height_sd_m": float(np.nanstd(h[window])),
        "dp_bed_mean_Pa": time_average(d["t"], d["dp_bed"], t_from),
        "dp_bed_sd_Pa": float(np.nanstd(d["dp_bed"][window])),
        "agglomerates": {f"{t:g}": [at(d, "agglomerates", t), at(d, "agglomerates_10", t),
                                    at(d, "largest_agglomerate_share", t)] for t in times},
        "mean_ke_J": {f"{t:g}": at(d, "mean_ke", t) for t in times},
    }


def fmt(v, spec):
    return "-" if v is None or (isinstance(v, float) and not math.isfinite(v)) else format(v, spec)


def markdown(labels, figs, times, w_a):
    rows = [("Lacey index at " + ", ".join(f"{t:g}" for t in times) + " s",
             lambda f: ", ".join(fmt(f["lacey"][f"{t:g}"], ".3f") for t in times)),
            ("mixing time (M > 0.8 to the end, from the gas start)",
             lambda f: "not reached" if f["mixing_time_s"] is None else f"{f['mixing_time_s']:.2f} s"),
            ("highest bed (at t)", lambda f: f"{f['highest_bed_m'] * 1e3:.0f} mm ({f['highest_bed_at_s']:.2f} s)"),
            ("mean bed height (sd)", lambda f: f"{fmt(f['bed_height_mean_m'] * 1e3, '.1f')} mm ({fmt(f['bed_height_sd_m'] * 1e3, '.1f')})"),
            ("mean dP (sd)" + (f", in W/A = {w_a:g} Pa" if w_a else ""),
             lambda f: f"{fmt(f['dp_bed_mean_Pa'], '.1f')} Pa ({fmt(f['dp_bed_sd_Pa'], '.0f')})"
             + (f", {f['dp_bed_mean_Pa'] / w_a:.3f} W/A" if w_a and math.isfinite(f["dp_bed_mean_Pa"]) else "")),
            ("agglomerates >= 2 / >= 10 (largest's share) at " + ", ".join(f"{t:g}" for t in times) + " s",
             lambda f: ", ".join("-" if not math.isfinite(a[0]) else f"{a[0]:.0f} / {a[1]:.0f} ({a[2] * 100:.1f} %)"
                                 for a in (f["agglomerates"][f"{t:g}"] for t in times))),
            ("mean particle kinetic energy at " + ", ".join(f"{t:g}" for t in times) + " s",
             lambda f: ", ".join(fmt(f["mean_ke_J"][f"{t:g}"], ".2g") for t in times) + " J")]
    out = ["| figure | " + " | ".join(labels) + " |", "|---|" + "---|" * len(labels)]
    for name, cell in rows:
        out.append(f"| {name} | " + " | ".join(cell(figs[lab]) for lab in labels) + " |")
    return "\n".join(out)


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--run", nargs=2, action="append", metavar=("LABEL", "RUN_OR_CSV"), required=True)
    ap.add_argument("--t-gas", type=float, default=0.5, help="time the gas starts [s]")
    ap.add_argument("--t-from", type=float, default=0.7, help="averages over t >= this [s]")
    ap.add_argument("--times", type=float, nargs="+", default=[1.0, 1.5, 2.0, 2.5])
    ap.add_argument("--weight-per-area", type=float, default=None, help="W/A [Pa]")
    ap.add_argument("--json", default=None, help="write the figures here too")
    a = ap.parse_args(argv)
    labels = [lab for lab, _ in a.run]
    if len(set(labels)) != len(labels):
        sys.exit("compare_runs: ERROR: a label given twice: " + " ".join(labels))
    figs = {lab: figures(read_csv(p), a.t_gas, a.t_from, a.times) for lab, p in a.run}
    print(markdown(labels, figs, a.times, a.weight_per_area))
    if a.json:
        with open(a.json, "w") as f:
            json.dump({"t_gas_s": a.t_gas, "t_from_s": a.t_from, "weight_per_area_Pa": a.weight_per_area,
                       "sources": {lab: p for lab, p in a.run}, "runs": json_ready(figs)}, f, indent=1, allow_nan=False)
            f.write("\n")


if __name__ == "__main__":
    main()
