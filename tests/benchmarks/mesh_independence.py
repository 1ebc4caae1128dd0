#!/usr/bin/python3
"""Mesh independence of a bubbling bed's structure, with and without the smoothing
(issue 17): the same bed on cells of 1.5 to 2.5 particle diameters, with cell values (each
particle takes the eps and gas velocity of the cell holding its centre, the paper's method)
and with `smoothingLength` 1 d and 2.5 d (with `particleVoidage cellPoint`, `interpolation
cellPoint`).

    mesh_independence.py --make  FOLDER   make the study's cases in FOLDER (copies of
                                          cases/quickstart with docs/mesh-independence/
                                          caseParameters, the cells and smoothing of each run)
    mesh_independence.py --run   FOLDER   ... and run them, two at a time (nice)
    mesh_independence.py FOLDER [--paper PAPERFOLDER] [--out docs/mesh-independence]
                                          measure the runs there: one CSV, the figures

What is measured, per run, over the gas time `WINDOW` (the start-up bubble excluded),
from the particle dumps (every 0.01 s) and the inlet pressure (every CFD step), all on
the same grid for every mesh:
  layering_amplitude   the time-averaged particle-centre density n(z)'s component at the
                       cell period, and the noise at incommensurate periods
                       (tools/cfddem/post/layering.py)
  solids fraction      across the width at two heights (16.4 and 31.2 mm, the heights of
                       the published MRI profiles of this kind of bed), in 2 mm bins of x,
                       a 4 mm band of z, over the whole depth: sum V_p / V_bin, time-averaged;
                       wall_minus_centre: the two outer bins' mean minus the two central ones'
  solids velocity      the particles' mean vz across the width at 20 mm height (same bins)
  bed height           twice the mean centre height: mean and standard deviation over dumps
  dP                   inlet pressure x rho: mean, standard deviation, the dominant frequency
                       of its spectrum (Hann window, 0.5-30 Hz)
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

import numpy as np

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
sys.path.insert(0, os.path.join(ROOT, "tools"))
from cfddem.post.dumps import read_dump, dump_files   # noqa: E402
from cfddem.post import layering                       # noqa: E402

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
]


def selected(only):
    """the study's runs, or those named in `only` (comma-separated)"""
    names = [n for n in (only or "").split(",") if n]
    unknown = sorted(set(names) - {b[0] for b in BUBBLING})
    if unknown:
        raise SystemExit(f"mesh_independence: --only: unknown run(s) {unknown}; known: {[b[0] for b in BUBBLING]}")
    return [b for b in BUBBLING if not names or b[0] in names]


def make(folder, only=None):
    os.makedirs(folder, exist_ok=True)
    base = open(os.path.join(HERE, "caseParameters")).read()
    runs = selected(only)
    for name, cells, smooth, *seed in runs:
        case = os.path.join(folder, name)
        shutil.rmtree(case, ignore_errors=True)
        shutil.copytree(os.path.join(ROOT, "cases", "quickstart"), case,
                        ignore=shutil.ignore_patterns("run", "results", "settled"))
        txt = "\n".join(f"cells ({cells[0]} {cells[1]} {cells[2]});" if l.startswith("cells ") else l
                        for l in base.splitlines()) + "\n"
        # the study sets the drag's settings in couplingProperties (caseParameters: none)
        txt += f"smoothingLength {smooth or 0:g};\n"
        open(os.path.join(case, "caseParameters"), "w").write(txt)
        open(os.path.join(case, "seed"), "w").write(str(seed[0]) if seed else "")
    print(f"mesh_independence: {len(runs)} cases in {folder}")


def run(folder, only=None):
    make(folder, only)
    env = dict(os.environ)

    def one(name):
        case = os.path.join(folder, name)
        seed = open(os.path.join(case, "seed")).read().strip()
        e = dict(env, BED_SETTLED_ROOT=os.path.join(folder, "settled" + ("-" + seed if seed else "")))
        if seed:
            e["BED_SETTLE_SEED"] = seed
        with open(os.path.join(folder, name + ".log"), "w") as log:
            return subprocess.Popen(["nice", "-n", "10", "./Allrun", "--only", "dry"], cwd=case, env=e,
                                    stdout=log, stderr=subprocess.STDOUT)
    todo = [b[0] for b in selected(only)]
    running = []
    while todo or running:
        while todo and len(running) < 2:
            running.append((todo[0], one(todo.pop(0))))
        name, p = running.pop(0)
        print(f"mesh_independence: {name} exit {p.wait()}", flush=True)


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


def pressure(run_dir, rho, window):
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
    p = np.array([series[k] for k in t])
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
    return out, dict(x=xc, frac=frac, vz=vz, freq=freq, spec=spec)


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("folder")
    ap.add_argument("--make", action="store_true")
    ap.add_argument("--run", action="store_true")
    ap.add_argument("--paper", help="folder of the paper-bed runs (p4_off, p4_on, p53_off, p53_on)")
    ap.add_argument("--paper-window", nargs=2, type=float, default=(0.2, 1.0), metavar=("T0", "T1"),
                    help="gas-time window of the paper-bed runs [s] (default 0.2 1.0)")
    ap.add_argument("--out", default=HERE)
    ap.add_argument("--only", default="", help="--make/--run: comma-separated runs of the study")
    ap.add_argument("--previous", help="an earlier mesh-independence.csv: its rows stand for the runs not in "
                    "FOLDER (their figures are not redrawn: the bubbling-bed figure goes to --figure)")
    ap.add_argument("--figure", default="bubbling-bed.png", help="the bubbling-bed figure's file name")
    a = ap.parse_args(argv)
    if a.make:
        return make(a.folder, a.only)
    if a.run:
        return run(a.folder, a.only)

    rows, curves = [], {}
    for name, cells, smooth, *seed in BUBBLING:
        rd = os.path.join(a.folder, name, "run", "dry")
        if not os.path.isfile(os.path.join(rd, "inputs.json")):
            print(f"mesh_independence: {name}: no run in {rd}, skipped")
            continue
        try:
            m, c = measure(rd, WINDOW)
        except Incomplete as e:
            print(f"mesh_independence: {name}: skipped: {e}")
            continue
        m.update(bed="bubbling", run=name, smoothing_d=(smooth or 0) / D, realisation=2 if seed else 1)
        rows.append(m)
        curves[name] = c
        print(f"{name:12s} " + " ".join(f"{k} {v:.4g}" for k, v in m.items() if isinstance(v, float)), flush=True)
    if a.paper:
        from cfddem.post.plots import read_csv
        for name in ("p4_off", "p4_on", "p53_off", "p53_on"):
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
            m.update(bed="paper", run=name, smoothing_d=1.0 if name.endswith("_on") else 0.0, realisation=1, mixing_time_s=tm,
                     lacey_end=float(M[-1]))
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
                row = {}
                for k, v in r.items():
                    try:
                        row[k] = float(v) if k not in ("bed", "run") else v
                    except ValueError:
                        row[k] = v
                row["realisation"] = int(row.get("realisation") or 1)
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
    """the bubbling bed's figure (the profiles of the runs measured now) and, when every
    paper-bed run was measured now, the paper bed's"""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    second = [r for r in rows if r["bed"] == "bubbling" and r["realisation"] == 2]
    bub = [r for r in rows if r["bed"] == "bubbling" and r["realisation"] == 1]
    fig, axs = plt.subplots(2, 3, figsize=(13, 7.5))
    styles = {0.0: dict(ls="--", marker="o", color="C3"), 1.0: dict(ls="-", marker="s", color="C0"),
              2.5: dict(ls=":", marker="^", color="C2")}
    lab = {0.0: "cell values", 1.0: "smoothed 1 d", 2.5: "smoothed 2.5 d"}
    for sd in sorted({r["smoothing_d"] for r in bub}):
        rr = sorted([r for r in bub if r["smoothing_d"] == sd], key=lambda r: r["cell_over_d"])
        x = [r["cell_over_d"] for r in rr]
        st = styles.get(sd, dict(marker="x"))
        axs[0, 0].plot(x, [r["layering_amplitude"] for r in rr], label=lab.get(sd, f"{sd:g} d"), **st)
        axs[0, 0].plot(x, [r["layering_noise"] for r in rr], lw=0.8, ls=":", color=st.get("color"))
        axs[0, 1].plot(x, [r["alpha_s_31.2mm_wall_minus_centre"] for r in rr], label=lab.get(sd), **st)
        axs[0, 2].plot(x, [r["vz_20mm_centre"] - r["vz_20mm_wall"] for r in rr], label=lab.get(sd), **st)
    for r in second:
        kw = dict(marker="x", color="k", ms=9, ls="none")
        axs[0, 0].plot(r["cell_over_d"], r["layering_amplitude"], **kw, label="second realisation")
        axs[0, 1].plot(r["cell_over_d"], r["alpha_s_31.2mm_wall_minus_centre"], **kw, label="second realisation")
        axs[0, 2].plot(r["cell_over_d"], r["vz_20mm_centre"] - r["vz_20mm_wall"], **kw, label="second realisation")
    axs[0, 0].set_ylabel("face-layering amplitude (dotted: noise)")
    axs[0, 1].set_ylabel("solids fraction, wall - centre, at 31.2 mm")
    axs[0, 2].set_ylabel("solids vz, centre - wall, at 20 mm [m/s]")
    for ax in axs[0]:
        ax.set_xlabel("cell size / particle diameter")
        ax.legend(fontsize=8)
    for r in sorted(bub, key=lambda r: (r["smoothing_d"], r["cell_over_d"])):
        if r["run"] not in curves:
            continue
        c = curves[r["run"]]
        st = styles.get(r["smoothing_d"], {})
        kw = dict(ls=["--", "-", ":"][[0.0, 1.0, 2.5].index(r["smoothing_d"])] if r["smoothing_d"] in (0.0, 1.0, 2.5) else "-",
                  color=st.get("color"), alpha=0.5 + 0.5 * (r["cell_over_d"] > 2),
                  label=f"{r['cell_over_d']:.1f} d cells, {lab.get(r['smoothing_d'])}")
        axs[1, 0].plot(c["x"] * 1e3, c["frac"][HEIGHTS[0]], **kw)
        axs[1, 1].plot(c["x"] * 1e3, c["frac"][HEIGHTS[1]], **kw)
        axs[1, 2].plot(c["x"] * 1e3, c["vz"], **kw)
    axs[1, 0].set_ylabel(f"solids fraction at {HEIGHTS[0] * 1e3:g} mm")
    axs[1, 1].set_ylabel(f"solids fraction at {HEIGHTS[1] * 1e3:g} mm")
    axs[1, 2].set_ylabel(f"mean particle vz at {VHEIGHT * 1e3:g} mm [m/s]")
    for ax in axs[1]:
        ax.set_xlabel("x [mm]")
    axs[1, 2].legend(fontsize=6)
    paper = [r for r in rows if r["bed"] == "paper"]
    if paper and all(r["run"] in curves for r in paper):
        pf, pa = plt.subplots(1, 3, figsize=(13, 3.8))
        for r in paper:
            c = curves[r["run"]]
            kw = dict(ls="-" if r["smoothing_d"] else "--",
                      label=f"{r['cell_dz_mm']:.2g} mm cells, {lab.get(r['smoothing_d'])} (layering {r['layering_amplitude']:.3f})")
            zb, nb = c["nz"]
            pa[0].plot(np.asarray(zb) * 1e3, nb, **kw)
            pa[1].plot(*c["lacey"], **kw)
            pa[2].semilogy(c["freq"], c["spec"], **kw)
        for z in np.arange(0, 0.045, paper[0]["cell_dz_mm"] * 1e-3):
            pa[0].axvline(z * 1e3, color="grey", lw=0.4)
        pa[0].set_xlabel("height z [mm] (grey: cell faces)")
        pa[0].set_ylabel("time-averaged particle density / mean")
        pa[1].set_xlabel("gas time [s]")
        pa[1].set_ylabel("Lacey index M")
        pa[1].axhline(0.8, color="grey", lw=0.6)
        pa[2].set_xlim(0, 30)
        pa[2].set_xlabel("frequency [Hz]")
        pa[2].set_ylabel("dP power spectrum")
        pa[0].legend(fontsize=7)
        # before/after: front views of the lower bed at three times of the window
        sf, sa = plt.subplots(1, 6, figsize=(13, 5.2), sharey=True)
        k = 0
        for r in sorted(paper, key=lambda r: r["smoothing_d"]):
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
        sf.suptitle("The paper's dry bed near the distributor: cell values (left) against the default smoothing (right)", fontsize=10)
        sf.tight_layout()
        sf.savefig(os.path.join(out, "paper-bed-snapshots.png"), dpi=120)
        print(f"mesh_independence: {os.path.join(out, 'paper-bed-snapshots.png')}")
        pf.suptitle("The paper's dry bed (25,000 x 1 mm, 64 x 8 mm, 1.6 m/s, DEM dt 5e-6 s): cell values against the smoothed drag", fontsize=10)
        pf.tight_layout()
        pf.savefig(os.path.join(out, "paper-bed.png"), dpi=110)
        print(f"mesh_independence: {os.path.join(out, 'paper-bed.png')}")
    fig.suptitle(f"Pseudo-2D bubbling bed (1.2 mm, 1000 kg/m3, 44 x 10 mm, 0.6 m/s), time averages over "
                 f"{WINDOW[0]}-{WINDOW[1]} s of gas", fontsize=10)
    fig.tight_layout()
    fig.savefig(os.path.join(out, name), dpi=110)
    print(f"mesh_independence: {os.path.join(out, name)}")


if __name__ == "__main__":
    main()
