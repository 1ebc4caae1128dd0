#!/usr/bin/python3
"""Mesh independence of a bubbling bed's structure, with and without the smoothing
(issue 17): the same bed on cells of 1.5 to 4.6 particle diameters, with cell values (each
particle takes the eps and gas velocity of the cell holding its centre, the paper's method)
and with `smoothingLength` 1 d and 2.5 d (with `particleVoidage cellPoint`, `interpolation
cellPoint`); and the paper's dry bed on cells of 2 to 5.3 d, cell values against the default.

    mesh_independence.py --make  FOLDER   make the study's cases in FOLDER (copies of
                                          cases/quickstart with docs/mesh-independence/
                                          caseParameters, the cells and smoothing of each run)
    mesh_independence.py --run   FOLDER   ... and run them, two at a time (nice; --jobs N)
    mesh_independence.py --make-paper / --run-paper PAPERFOLDER
                                          the same for the paper-bed series (copies of
                                          cases/fluidized-bed-dry)
    mesh_independence.py FOLDER [--paper PAPERFOLDER] [--out docs/mesh-independence]
                                          measure the runs there: one CSV, the figures
    (--only a,b,...: those runs, in that order)

What is measured, per run, over the gas time `WINDOW` (the start-up bubble excluded; the
*_long runs over LONG_WINDOW, the paper's bed over PAPER_WINDOW), from the particle dumps
and the inlet pressure (every CFD step), all on the same grid for every mesh:
  layering_amplitude   the time-averaged particle-centre density n(z)'s component at the
                       cell period, and the noise at incommensurate periods
                       (tools/cfddem/post/layering.py)
  solids fraction      across the width at two heights (16.4 and 31.2 mm, the heights of
                       the published MRI profiles of this kind of bed), in 2 mm bins of x,
                       a 4 mm band of z, over the whole depth: sum V_p / V_bin, time-averaged;
                       wall_minus_centre: the two outer bins' mean minus the two central ones'
  solids velocity      the particles' mean vz across the width at 20 mm height (same bins);
                       circulation_20mm: its centre minus its wall value
  bed height           twice the mean centre height: mean and standard deviation over dumps
  dP                   inlet pressure x rho: mean, standard deviation, the dominant frequency
                       of its spectrum (Hann window, 0.5-30 Hz)
  *_subwindow_std      (the *_long runs) the standard deviation of a statistic over the
                       window's thirds: the sampling scatter of a window of that length
and for the paper's bed (--paper) the Lacey mixing time (M > 0.8 to the end).
"""
import argparse
import csv
import json
import math
import os
import shutil
import subprocess
import sys
import time

import numpy as np

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
sys.path.insert(0, os.path.join(ROOT, "tools"))
from cfddem.post.dumps import read_dump, dump_files   # noqa: E402
from cfddem.post import layering                       # noqa: E402
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from speed_vs_error import set_entry                   # noqa: E402

HERE = os.path.join(ROOT, "docs", "mesh-independence")
WINDOW = (0.2, 0.8)                 # [s of gas]
HEIGHTS = (0.0164, 0.0312)          # [m] solids-fraction profiles
VHEIGHT = 0.020                     # [m] solids-velocity profile
BIN = 0.002                         # [m] x bins
BAND = 0.004                        # [m] z band

# the study: label, cells (nx ny nz) of the 44 x 10 x 150 mm bed, smoothing length [m]
# (None: cell values, the paper's; else with particleVoidage and interpolation cellPoint)
D = 0.0012
BUBBLING = [
    ("c20_off", (22, 1, 75), None), ("c20_l25d", (22, 1, 75), 2.5 * D),
    ("c29_off", (15, 1, 50), None), ("c29_l25d", (15, 1, 50), 2.5 * D), ("c29_l1d", (15, 1, 50), 1.0 * D),
    ("c18_l1d", (24, 1, 82), 1.0 * D),
    # a second realisation of the default: another insertion seed, so another settled bed
    ("c29_l1d_s2", (15, 1, 50), 1.0 * D, 32452843),
    # coarse cells, 4.6 d (5.5 x 10 x 5.6 mm): the upper end of the range
    ("c46_off", (8, 1, 27), None), ("c46_l1d", (8, 1, 27), 1.0 * D),
    # the default on the finest and the middle mesh over a long window (LONG): the profiles'
    # mesh dependence beyond a short window's sampling scatter
    ("c18_l1d_long", (24, 1, 82), 1.0 * D), ("c29_l1d_long", (15, 1, 50), 1.0 * D),
]
LONG_GAS_TIME = 2.4                 # [s] gas time of the *_long runs
LONG_WINDOW = (0.2, LONG_GAS_TIME)  # their window, and its SUBWINDOWS thirds for the scatter
SUBWINDOWS = 3

# the paper's dry bed (cases/fluidized-bed-dry at its defaults) on cells of 2 to 5.3 d in x
# and z (the depth keeps the paper's 2 cells of 4 mm), cell values (smoothingLength 0)
# against the default (no entry: 1 d); 1.5 s of gas, so the mixing time (about 1 s on 4 mm
# cells) is reached with a margin
PAPER = [
    ("p20_off", (32, 2, 400), 0.0), ("p20_on", (32, 2, 400), None),
    ("p27_off", (24, 2, 300), 0.0), ("p27_on", (24, 2, 300), None),
    ("p4_off", (16, 2, 200), 0.0), ("p4_on", (16, 2, 200), None),
    ("p53_off", (12, 2, 150), 0.0), ("p53_on", (12, 2, 150), None),
    # second realisations on the paper's mesh: another insertion seed
    ("p4_on_s2", (16, 2, 200), None, 32452843), ("p4_off_s2", (16, 2, 200), 0.0, 32452843),
    # ... and of the default on a finer mesh, whose mixing time differs from 4 d's
    ("p27_on_s2", (24, 2, 300), None, 32452843),
]
# the CFD step where the default's 2e-4 s is above the fluid CFL limit: 2 mm cells reach
# CFL 1.01 in the start-up plug at 2e-4 s (the guard stops the run at 0.42 s); 1e-4 s there
PAPER_COUPLING_INTERVAL = {"p20_off": 10, "p20_on": 10}
PAPER_GAS_TIME = 1.5                # [s]
PAPER_WINDOW = (0.5, PAPER_GAS_TIME)   # after the start-up plug (it falls back by 0.5 s)


def selected(only, study=None):
    """the study's runs, or those named in `only` (comma-separated)"""
    study = BUBBLING if study is None else study
    names = [n for n in (only or "").split(",") if n]
    unknown = sorted(set(names) - {b[0] for b in study})
    if unknown:
        raise SystemExit(f"mesh_independence: --only: unknown run(s) {unknown}; known: {[b[0] for b in study]}")
    if not names:
        return list(study)
    return sorted((b for b in study if b[0] in names), key=lambda b: names.index(b[0]))   # in the order given


def make(folder, only=None):
    os.makedirs(folder, exist_ok=True)
    runs = selected(only)
    for name, cells, smooth, *seed in runs:
        case = os.path.join(folder, name)
        shutil.rmtree(case, ignore_errors=True)
        shutil.copytree(os.path.join(ROOT, "cases", "quickstart"), case,
                        ignore=shutil.ignore_patterns("run", "results", "settled"))
        cp = os.path.join(case, "caseParameters")
        shutil.copyfile(os.path.join(HERE, "caseParameters"), cp)
        set_entry(cp, "cells", f"({cells[0]} {cells[1]} {cells[2]})")
        if name.endswith("_long"):
            set_entry(cp, "gasTime", f"{LONG_GAS_TIME:g}")
        # the study sets the drag's settings in couplingProperties (caseParameters: none)
        with open(cp, "a") as f:
            f.write(f"smoothingLength {smooth or 0:g};\n")
        open(os.path.join(case, "seed"), "w").write(str(seed[0]) if seed else "")
    print(f"mesh_independence: {len(runs)} cases in {folder}")


def make_paper(folder, only=None):
    os.makedirs(folder, exist_ok=True)
    runs = selected(only, PAPER)
    for name, cells, smooth, *seed in runs:
        case = os.path.join(folder, name)
        shutil.rmtree(case, ignore_errors=True)
        shutil.copytree(os.path.join(ROOT, "cases", "fluidized-bed-dry"), case,
                        ignore=shutil.ignore_patterns("run", "results", "settled"))
        cp = os.path.join(case, "caseParameters")
        set_entry(cp, "cells", f"({cells[0]} {cells[1]} {cells[2]})")
        set_entry(cp, "gasTime", f"{PAPER_GAS_TIME:g}")
        if name in PAPER_COUPLING_INTERVAL:
            set_entry(cp, "couplingInterval", f"{PAPER_COUPLING_INTERVAL[name]}")
        if smooth is not None:
            with open(cp, "a") as f:
                f.write(f"smoothingLength {smooth:g};\n")
        open(os.path.join(case, "seed"), "w").write(str(seed[0]) if seed else "")
    print(f"mesh_independence: {len(runs)} paper-bed cases in {folder}")


def run(folder, only=None, paper=False, jobs=2):
    (make_paper if paper else make)(folder, only)
    env = dict(os.environ)
    env.setdefault("CFDDEM_ROOT", ROOT)     # the copies live outside the package

    def one(name):
        case = os.path.join(folder, name)
        seed = open(os.path.join(case, "seed")).read().strip()
        e = dict(env, BED_SETTLED_ROOT=os.path.join(folder, "settled" + ("-" + seed if seed else "")))
        if seed:
            e["BED_SETTLE_SEED"] = seed
        cmd = ["nice", "-n", "10", "./Allrun"] + ([] if paper else ["--only", "dry"])
        with open(os.path.join(folder, name + ".log"), "w") as log:
            return subprocess.Popen(cmd, cwd=case, env=e, stdout=log, stderr=subprocess.STDOUT)
    todo = [b[0] for b in selected(only, PAPER if paper else None)]
    running = []
    while todo or running:
        while todo and len(running) < jobs:
            running.append((todo[0], one(todo.pop(0))))
            print(f"mesh_independence: {running[-1][0]} started", flush=True)
        time.sleep(5)
        for name, p in list(running):
            if p.poll() is not None:
                running.remove((name, p))
                print(f"mesh_independence: {name} exit {p.returncode}", flush=True)


# ---------------------------------------------------------------- measurements

def gas_time_of(run_dir):
    """DEM step -> gas time, from the run's inputs.json"""
    inp = json.load(open(os.path.join(run_dir, "inputs.json")))
    s0 = round(inp["settleTime"] / inp["settleTimeStep"])
    dt = inp["demTimeStep"]
    return lambda step: (step - s0) * dt, inp


def dumps_in(run_dir, window):
    t_of, _ = gas_time_of(run_dir)
    files = dump_files(os.path.join(run_dir, "DEM", "post", "dump*.liggghts"))
    out = []
    for f in files:
        for s in read_dump(f):
            if window[0] - 1e-9 <= t_of(s.step) <= window[1] + 1e-9:
                out.append(s)
    return out


def profiles(snaps, Lx, Ly, r):
    """solids fraction at HEIGHTS and mean vz at VHEIGHT, per x bin, time-averaged"""
    nb = int(round(Lx / BIN))
    vp = 4 / 3 * math.pi * r ** 3
    vbin = BIN * BAND * Ly
    frac = {h: np.zeros(nb) for h in HEIGHTS}
    vsum, vcnt = np.zeros(nb), np.zeros(nb)
    for s in snaps:
        x, z, vz = s.col("x"), s.col("z"), s.col("vz")
        ib = np.clip((x / BIN).astype(int), 0, nb - 1)
        for h in HEIGHTS:
            m = np.abs(z - h) < BAND / 2
            frac[h] += np.bincount(ib[m], minlength=nb) * vp / vbin
        m = np.abs(z - VHEIGHT) < BAND / 2
        vsum += np.bincount(ib[m], weights=vz[m], minlength=nb)
        vcnt += np.bincount(ib[m], minlength=nb)
    xc = (np.arange(nb) + 0.5) * BIN
    return xc, {h: f / len(snaps) for h, f in frac.items()}, np.where(vcnt > 0, vsum / np.maximum(vcnt, 1), np.nan)


def pressure_series(run_dir, rho):
    """the inlet's mean pressure [Pa] (rho times the kinematic p) against the gas time"""
    # one folder per start time (a continued run writes another); later ones take over
    series = {}
    base = os.path.join(run_dir, "postProcessing", "inletPressure")
    for start in sorted(os.listdir(base), key=float):
        for line in open(os.path.join(base, start, "surfaceFieldValue.dat")):
            if line.startswith("#") or not line.strip():
                continue
            a, b = line.split()[:2]
            series[float(a)] = float(b) * rho
    t = np.array(sorted(series))
    return t, np.array([series[k] for k in t])


def pressure(run_dir, rho, window):
    t, p = pressure_series(run_dir, rho)
    m = (t >= window[0]) & (t <= window[1])
    t, p = t[m], p[m]
    dt = np.median(np.diff(t))
    q = (p - p.mean()) * np.hanning(len(p))
    spec = np.abs(np.fft.rfft(q)) ** 2
    freq = np.fft.rfftfreq(len(q), dt)
    band = (freq >= 0.5) & (freq <= 30)
    return p.mean(), p.std(), float(freq[band][np.argmax(spec[band])]), freq, spec


class Incomplete(Exception):
    pass


SCATTERED = ("alpha_s_16.4mm_wall_minus_centre", "alpha_s_31.2mm_wall_minus_centre", "circulation_20mm",
             "bed_height_mm", "layering_amplitude")


def subwindow_scatter(run_dir, window, n=SUBWINDOWS):
    """the standard deviation over the window's n equal parts of each SCATTERED statistic
    (`<name>_subwindow_std`), and the parts' length"""
    inp = gas_time_of(run_dir)[1]
    di = inp["dumpSteps"] * inp["demTimeStep"]                              # [s] between dumps
    edges = np.round(np.linspace(window[0], window[1], n + 1) / di) * di     # on dumps
    # disjoint parts: each ends one dump before the next begins (the last at the window's end)
    parts = [measure(run_dir, (a, b - (di if k < n - 1 else 0)))[0]
             for k, (a, b) in enumerate(zip(edges[:-1], edges[1:]))]
    out = {"subwindow_s": float((window[1] - window[0]) / n)}
    for k in SCATTERED:
        out[k + "_subwindow_std"] = float(np.std([p[k] for p in parts], ddof=1))
    return out


def measure(run_dir, window, rho_gas=1.205):
    t_of, inp = gas_time_of(run_dir)
    Lx, Ly, Lz = (float(v) for v in inp["bedSize"].split())
    nx, ny, nz = (int(v) for v in inp["cells"].split())
    r = inp["particleDiameter"] / 2
    snaps = dumps_in(run_dir, window)
    if not snaps or t_of(max(s.step for s in snaps)) < window[1] - 1e-6:
        raise Incomplete(f"{run_dir}: the dumps do not reach gas time {window[1]} s (a run still going?)")
    first_step, last_step = min(s.step for s in snaps), max(s.step for s in snaps)
    dz = Lz / nz
    amp, noise, nd = layering.measure(run_dir, dz, first_step, t_last_step=last_step)
    xc, frac, vz = profiles(snaps, Lx, Ly, r)
    H = np.array([2 * np.mean(s.col("z")) for s in snaps])
    dp, dp_std, f_dom, freq, spec = pressure(run_dir, rho_gas, window)
    out = dict(cell_dx_mm=1e3 * Lx / nx, cell_dz_mm=1e3 * dz, cell_over_d=dz / (2 * r), dumps=len(snaps),
               layering_amplitude=amp, layering_noise=noise, bed_height_mm=1e3 * H.mean(),
               bed_height_std_mm=1e3 * H.std(), dp_pa=dp, dp_std_pa=dp_std, dp_frequency_hz=f_dom)
    for h in HEIGHTS:
        f = frac[h]
        out[f"alpha_s_{h * 1e3:g}mm_mean"] = float(f.mean())
        out[f"alpha_s_{h * 1e3:g}mm_wall_minus_centre"] = float((f[0] + f[-1]) / 2 - f[len(f) // 2 - 1:len(f) // 2 + 1].mean())
    n = len(vz)
    out["vz_20mm_centre"] = float(np.nanmean(vz[n // 2 - 2:n // 2 + 2]))
    out["vz_20mm_wall"] = float(np.nanmean([vz[0], vz[-1]]))
    out["circulation_20mm"] = out["vz_20mm_centre"] - out["vz_20mm_wall"]
    return out, dict(x=xc, frac=frac, vz=vz, freq=freq, spec=spec)


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("folder")
    ap.add_argument("--make", action="store_true")
    ap.add_argument("--run", action="store_true")
    ap.add_argument("--make-paper", action="store_true", help="make the paper-bed series (PAPER) in FOLDER")
    ap.add_argument("--run-paper", action="store_true", help="... and run it")
    ap.add_argument("--jobs", type=int, default=2, help="--run/--run-paper: runs at a time (default 2)")
    ap.add_argument("--paper", help="folder of the paper-bed runs (PAPER: --make-paper/--run-paper)")
    ap.add_argument("--paper-window", nargs=2, type=float, default=PAPER_WINDOW, metavar=("T0", "T1"),
                    help="gas-time window of the paper-bed runs [s] (default %g %g)" % PAPER_WINDOW)
    ap.add_argument("--out", default=HERE)
    ap.add_argument("--only", default="", help="--make/--run: comma-separated runs of the study")
    ap.add_argument("--previous", help="an earlier mesh-independence.csv: its rows stand for the runs not in "
                    "FOLDER (their figures are not redrawn: the bubbling-bed figure goes to --figure)")
    ap.add_argument("--figure", default="bubbling-bed.png", help="the bubbling-bed figure's file name")
    a = ap.parse_args(argv)
    if a.make:
        return make(a.folder, a.only)
    if a.make_paper:
        return make_paper(a.folder, a.only)
    if a.run or a.run_paper:
        return run(a.folder, a.only, paper=a.run_paper, jobs=a.jobs)

    rows, curves = [], {}
    for name, cells, smooth, *seed in BUBBLING:
        rd = os.path.join(a.folder, name, "run", "dry")
        if not os.path.isfile(os.path.join(rd, "inputs.json")):
            print(f"mesh_independence: {name}: no run in {rd}, skipped")
            continue
        win = LONG_WINDOW if name.endswith("_long") else WINDOW
        try:
            m, c = measure(rd, win)
        except Incomplete as e:
            print(f"mesh_independence: {name}: skipped: {e}")
            continue
        m.update(bed="bubbling", run=name, smoothing_d=(smooth or 0) / D, realisation=2 if seed else 1,
                 window_s=f"{win[0]:g}-{win[1]:g}")
        if name.endswith("_long"):
            # the sampling scatter of a window of the short runs' length: the statistics of
            # the long window's thirds (their standard deviation, of one third's value)
            m.update(subwindow_scatter(rd, win))
        rows.append(m)
        curves[name] = c
        print(f"{name:12s} " + " ".join(f"{k} {v:.4g}" for k, v in m.items() if isinstance(v, float)), flush=True)
    if a.paper:
        from cfddem.post.plots import read_csv
        for name, cells, smooth, *seed in PAPER:
            rd = os.path.join(a.paper, name, "run", "dry")
            if not os.path.isfile(os.path.join(rd, "inputs.json")):
                continue
            t_of, inp = gas_time_of(rd)
            win = tuple(a.paper_window)
            try:
                m, c = measure(rd, win)
            except Incomplete as e:
                print(f"mesh_independence: {name}: skipped: {e}")
                continue
            s0 = round(inp["settleTime"] / inp["settleTimeStep"])
            _, _, _, zb, nb = layering.measure_profile(rd, float(inp["bedSize"].split()[2]) / int(inp["cells"].split()[2]),
                                                       s0 + round(win[0] / inp["demTimeStep"]),
                                                       t_last_step=s0 + round(win[1] / inp["demTimeStep"]))
            c["nz"] = (zb, nb)
            d = read_csv(os.path.join(rd, "postProcessing", "particles.csv"))
            t0 = inp["settleTime"] if d["t"][0] > 0.5 * inp["settleTime"] else 0.0
            t, M = np.array(d["t"]) - t0, np.array(d["lacey"])
            above = M > 0.8
            tm = next((t[i] for i in range(len(t)) if above[i:].all()), float("nan")) if above.any() else float("nan")
            m.update(bed="paper", run=name, smoothing_d=0.0 if smooth == 0 else 1.0, realisation=2 if seed else 1,
                     mixing_time_s=tm, lacey_end=float(M[-1]), window_s=f"{win[0]:g}-{win[1]:g}")
            c["lacey"] = (t, M)
            c["snapshots"] = [(t_of(sn.step), sn) for sn in dumps_in(rd, win)]
            rows.append(m)
            curves[name] = c
            print(f"{name:12s} " + " ".join(f"{k} {v:.4g}" for k, v in m.items() if isinstance(v, float)), flush=True)
    if a.previous:
        have = {r["run"] for r in rows}
        with open(a.previous) as f:
            for r in csv.DictReader(f):
                if r["run"] in have:
                    continue
                if r["bed"] == "paper" and not r.get("window_s"):
                    print(f"{r['run']:12s} from {a.previous}: dropped (an earlier paper-bed pair at other settings)")
                    continue
                row = {}
                for k, v in r.items():
                    try:
                        row[k] = float(v) if k not in ("bed", "run") else v
                    except ValueError:
                        row[k] = v
                row["realisation"] = int(row.get("realisation") or 1)
                row["window_s"] = row.get("window_s") or "%g-%g" % WINDOW
                if not isinstance(row.get("circulation_20mm"), float):
                    row["circulation_20mm"] = row["vz_20mm_centre"] - row["vz_20mm_wall"]
                rows.append(row)
                print(f"{r['run']:12s} from {a.previous}")
    if not rows:
        raise SystemExit("mesh_independence: no runs found")
    os.makedirs(a.out, exist_ok=True)
    keys = ["bed", "run", "smoothing_d"] + [k for k in rows[0] if k not in ("bed", "run", "smoothing_d")]
    keys += sorted({k for r in rows for k in r} - set(keys))
    with open(os.path.join(a.out, "mesh-independence.csv"), "w", newline="") as f:
        w = csv.DictWriter(f, keys)
        w.writeheader()
        for r in rows:
            w.writerow({k: (f"{v:.6g}" if isinstance(v, float) else v) for k, v in r.items()})
    figures(rows, curves, a.out, a.figure)


def figures(rows, curves, out, name="bubbling-bed.png"):
    """the bubbling bed's figure (the series of every run, the profiles of the runs measured
    now) and, when the paper-bed runs were measured now, the paper bed's two"""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    second = [r for r in rows if r["bed"] == "bubbling" and r["realisation"] == 2]
    bub = [r for r in rows if r["bed"] == "bubbling" and r["realisation"] == 1 and not r["run"].endswith("_long")]
    long = [r for r in rows if r["bed"] == "bubbling" and r["run"].endswith("_long")]
    fig, axs = plt.subplots(2, 3, figsize=(13, 7.5))
    styles = {0.0: dict(ls="--", marker="o", color="C3"), 1.0: dict(ls="-", marker="s", color="C0"),
              2.5: dict(ls=":", marker="^", color="C2")}
    lab = {0.0: "cell values", 1.0: "smoothed 1 d", 2.5: "smoothed 2.5 d"}
    series = (("layering_amplitude", "face-layering amplitude (dotted: noise)"),
              ("alpha_s_31.2mm_wall_minus_centre", "solids fraction, wall - centre, at 31.2 mm"),
              ("circulation_20mm", "solids vz, centre - wall, at 20 mm [m/s]"))
    for sd in sorted({r["smoothing_d"] for r in bub}):
        rr = sorted([r for r in bub if r["smoothing_d"] == sd], key=lambda r: r["cell_over_d"])
        x = [r["cell_over_d"] for r in rr]
        st = styles.get(sd, dict(marker="x"))
        for ax, (k, _) in zip(axs[0], series):
            ax.plot(x, [r[k] for r in rr], label=lab.get(sd, f"{sd:g} d") + f", {WINDOW[1] - WINDOW[0]:g} s", **st)
        axs[0, 0].plot(x, [r["layering_noise"] for r in rr], lw=0.8, ls=":", color=st.get("color"))
    for r in second:
        for ax, (k, _) in zip(axs[0], series):
            ax.plot(r["cell_over_d"], r[k], marker="x", color="k", ms=9, ls="none", label="second realisation")
    if long:
        rr = sorted(long, key=lambda r: r["cell_over_d"])
        w = rr[0]["window_s"].split("-")
        for ax, (k, _) in zip(axs[0], series):
            # the error bar: the thirds' scatter / sqrt(3), the long window's own uncertainty
            ax.errorbar([r["cell_over_d"] for r in rr], [r[k] for r in rr],
                        yerr=[r.get(k + "_subwindow_std", 0) / math.sqrt(SUBWINDOWS) for r in rr],
                        color="navy", marker="D", ms=7, lw=1.6, capsize=4,
                        label=f"smoothed 1 d, {float(w[1]) - float(w[0]):g} s")
    for ax, (_, yl) in zip(axs[0], series):
        ax.set_ylabel(yl)
        ax.set_xlabel("cell size / particle diameter")
        ax.legend(fontsize=7)
    drawn = sorted([r for r in bub + long if r["run"] in curves], key=lambda r: (r["smoothing_d"], r["cell_over_d"]))
    for r in drawn:
        c = curves[r["run"]]
        lg = r["run"].endswith("_long")
        st = styles.get(r["smoothing_d"], {})
        kw = dict(ls=["--", "-", ":"][[0.0, 1.0, 2.5].index(r["smoothing_d"])] if r["smoothing_d"] in (0.0, 1.0, 2.5) else "-",
                  color=("navy" if r["cell_over_d"] < 2 else "darkorange") if lg else st.get("color"),
                  lw=2.0 if lg else 1.2, alpha=1.0 if lg else 0.5 + 0.5 * (r["cell_over_d"] > 2),
                  label=f"{r['cell_over_d']:.1f} d cells, {lab.get(r['smoothing_d'])}, {r['window_s']} s")
        axs[1, 0].plot(c["x"] * 1e3, c["frac"][HEIGHTS[0]], **kw)
        axs[1, 1].plot(c["x"] * 1e3, c["frac"][HEIGHTS[1]], **kw)
        axs[1, 2].plot(c["x"] * 1e3, c["vz"], **kw)
    axs[1, 0].set_ylabel(f"solids fraction at {HEIGHTS[0] * 1e3:g} mm")
    axs[1, 1].set_ylabel(f"solids fraction at {HEIGHTS[1] * 1e3:g} mm")
    axs[1, 2].set_ylabel(f"mean particle vz at {VHEIGHT * 1e3:g} mm [m/s]")
    for ax in axs[1]:
        ax.set_xlabel("x [mm]")
    axs[1, 2].legend(fontsize=6)
    paper = [r for r in rows if r["bed"] == "paper" and r["run"] in curves]
    if paper:
        paper_figures(paper, curves, out, lab, plt)
    fig.suptitle("Pseudo-2D bubbling bed (1.2 mm, 1000 kg/m3, 44 x 10 mm, 0.6 m/s), time averages over "
                 "the gas-time windows named", fontsize=10)
    fig.tight_layout()
    fig.savefig(os.path.join(out, name), dpi=110)
    print(f"mesh_independence: {os.path.join(out, name)}")


def paper_figures(paper, curves, out, lab, plt):
    """paper-bed.png: n(z), the Lacey index and the dP spectrum of each run, and the series
    against the cell size; paper-bed-snapshots.png: the paper's mesh before and after"""
    first = [r for r in paper if r["realisation"] == 1]
    sizes = sorted({round(r["cell_over_d"], 2) for r in paper})
    colour = {c: plt.cm.viridis(i / max(1, len(sizes) - 1) * 0.85) for i, c in enumerate(sizes)}
    pf, pa = plt.subplots(2, 4, figsize=(16, 7.5))
    for r in sorted(paper, key=lambda r: r["cell_over_d"]):
        c = curves[r["run"]]
        kw = dict(ls="-" if r["smoothing_d"] else "--", color=colour[round(r["cell_over_d"], 2)],
                  lw=0.8 if r["realisation"] == 2 else 1.3,
                  label=f"{r['cell_over_d']:.2g} d, {lab.get(r['smoothing_d'])}" + (" (2nd)" if r["realisation"] == 2 else ""))
        zb, nb = c["nz"]
        pa[0, 0 if r["smoothing_d"] == 0 else 1].plot(np.asarray(zb) * 1e3, nb, **kw)
        pa[0, 2].plot(*c["lacey"], **kw)
        pa[0, 3].semilogy(c["freq"], c["spec"], **kw)
    for ax, t in zip(pa[0, :2], ("cell values", "smoothed 1 d (the default)")):
        ax.set_xlabel("height z [mm]")
        ax.set_ylabel("time-averaged particle density / mean")
        ax.set_title(t, fontsize=9)
        ax.legend(fontsize=7)
    pa[0, 2].set_xlabel("gas time [s]")
    pa[0, 2].set_ylabel("Lacey index M")
    pa[0, 2].axhline(0.8, color="grey", lw=0.6)
    pa[0, 2].legend(fontsize=6)
    pa[0, 3].set_xlim(0, 30)
    pa[0, 3].set_xlabel("frequency [Hz]")
    pa[0, 3].set_ylabel("dP power spectrum |FFT|^2 [Pa^2, relative]")
    panels = (("layering_amplitude", "face-layering amplitude (dotted: noise)"), ("mixing_time_s", "mixing time [s] (M > 0.8)"),
              ("bed_height_mm", "bed height [mm] (bars: its std)"), ("circulation_20mm", "solids vz, centre - wall, at 20 mm [m/s]"))
    for sd in (0.0, 1.0):
        rr = sorted([r for r in first if r["smoothing_d"] == sd], key=lambda r: r["cell_over_d"])
        if not rr:
            continue
        x = [r["cell_over_d"] for r in rr]
        st = dict(ls="--", marker="o", color="C3") if sd == 0 else dict(ls="-", marker="s", color="C0")
        for ax, (k, _) in zip(pa[1], panels):
            if k == "bed_height_mm":
                ax.errorbar(x, [r[k] for r in rr], yerr=[r["bed_height_std_mm"] for r in rr], capsize=3, label=lab[sd], **st)
            else:
                ax.plot(x, [r[k] for r in rr], label=lab[sd], **st)
        pa[1, 0].plot(x, [r["layering_noise"] for r in rr], lw=0.8, ls=":", color=st["color"])
    for r in paper:
        if r["realisation"] == 2:
            for ax, (k, _) in zip(pa[1], panels):
                ax.plot(r["cell_over_d"], r[k], marker="x", color="C3" if r["smoothing_d"] == 0 else "C0", ms=9,
                        ls="none", label=f"second realisation, {lab[r['smoothing_d']]}")
    for ax, (_, yl) in zip(pa[1], panels):
        ax.set_xlabel("cell size (x, z) / particle diameter")
        ax.set_ylabel(yl)
        ax.legend(fontsize=7)
    w = paper[0]["window_s"]
    pf.suptitle("The paper's dry bed (25,000 x 1 mm, 64 x 8 mm, 1.6 m/s, the shipped defaults) on cells of "
                f"{sizes[0]:.2g}-{sizes[-1]:.2g} d: statistics over gas time {w} s, mixing from t = 0", fontsize=10)
    pf.tight_layout()
    pf.savefig(os.path.join(out, "paper-bed.png"), dpi=100)
    print(f"mesh_independence: {os.path.join(out, 'paper-bed.png')}")
    pair = [r for r in first if r["run"] in ("p4_off", "p4_on")]
    if len(pair) != 2:
        return
    # before/after: front views of the lower bed at three times of the window, the paper's mesh
    sf, sa = plt.subplots(1, 6, figsize=(13, 5.2), sharey=True)
    k = 0
    for r in sorted(pair, key=lambda r: r["smoothing_d"]):
        snaps = curves[r["run"]]["snapshots"]
        for tt, sn in [snaps[0], snaps[len(snaps) // 2], snaps[-1]]:
            ax = sa[k]
            k += 1
            x, z, ty = sn.col("x"), sn.col("z"), sn.col("type")
            ax.scatter(x * 1e3, z * 1e3, s=0.15, c=np.where(ty > 1.5, "tab:blue", "tab:orange"), linewidths=0)
            for zf in np.arange(0, 0.1, r["cell_dz_mm"] * 1e-3):
                ax.axhline(zf * 1e3, color="grey", lw=0.3)
            ax.set_xlim(0, 64)
            ax.set_ylim(0, 100)
            ax.set_aspect("equal")
            ax.set_title(f"{lab.get(r['smoothing_d'])}\nt = {tt:.2f} s", fontsize=8)
            ax.set_xlabel("x [mm]")
    sa[0].set_ylabel("z [mm] (grey: cell faces)")
    sf.suptitle("The paper's dry bed near the distributor, 4 mm cells: cell values (left) against the default smoothing (right)", fontsize=10)
    sf.tight_layout()
    sf.savefig(os.path.join(out, "paper-bed-snapshots.png"), dpi=120)
    print(f"mesh_independence: {os.path.join(out, 'paper-bed-snapshots.png')}")


if __name__ == "__main__":
    main()
