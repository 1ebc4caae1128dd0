#!/usr/bin/python3
"""Face layering: does the bed's time-averaged structure carry the mesh's imprint?

With each particle's drag taken from the cell holding its centre, particles gather or
thin out at the cell faces; the time-averaged particle-centre density n(z) then has a
component at the cell period. This measures it from LIGGGHTS dumps:

    n(z)   histogram of particle centres in bins of dz = cell / 16 over the dense bed
           (from one cell above the inlet to `top` x the mean bed height), averaged over
           the dumps of the window, divided by its mean (a fraction, 1 = uniform)
    A(P)   amplitude of the Fourier component of n(z) at period P, over a whole number
           of periods: sqrt(a^2 + b^2), a = 2 <n cos(2 pi z / P)>, ...
    layering amplitude   A(cell height)
    noise  the mean of A at incommensurate periods 0.6 ... 0.9 and 1.15 ... 1.4 x the cell
           height (no reason to be there but the finite sample)

    layering.py [LABEL=]RUN ... --cell 0.004 [--from-step S] [--top 0.8] [--csv F] [--plot F.png]
prints a line per run: amplitude, noise, ratio; `measure()` returns them for scripts.
"""
import argparse
import math
import os
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__)))))  # tools/
from cfddem.post.dumps import read_dump, dump_files    # noqa: E402


def fourier_amplitude(z, n, period):
    """amplitude of n(z)'s component at `period` over the whole periods inside z's range"""
    span = z[-1] - z[0]
    whole = math.floor(span / period + 1e-9) * period
    keep = z < z[0] + whole - 1e-9 * period        # whole periods, the end excluded
    zz, nn = z[keep] - z[0], n[keep] - n[keep].mean()
    w = 2 * math.pi / period
    return float(math.hypot(2 * np.mean(nn * np.cos(w * zz)), 2 * np.mean(nn * np.sin(w * zz))))


def measure(run, cell, t_first_step=0, top=0.8, dumps="DEM/post/dump*.liggghts", t_last_step=None):
    """(amplitude at the cell period, noise, number of dumps) over the dumps from DEM step
    t_first_step on (to t_last_step, if given); n(z) referred to the inlet at z = 0"""
    amp, noise, nd, _, _ = measure_profile(run, cell, t_first_step, top, dumps, t_last_step)
    return amp, noise, nd


def measure_profile(run, cell, t_first_step=0, top=0.8, dumps="DEM/post/dump*.liggghts", t_last_step=None):
    """measure() and the profile itself: (amp, noise, dumps, z of the bins, n(z))"""
    def step(f):
        return int(''.join(ch for ch in os.path.basename(f) if ch.isdigit()) or 0)
    files = [f for f in dump_files(os.path.join(run, dumps))
             if step(f) >= t_first_step and (t_last_step is None or step(f) <= t_last_step)]
    if not files:
        raise SystemExit(f"layering: no dumps in {run}/{dumps} from step {t_first_step}")
    zs = [s.xyz()[:, 2] for f in files for s in read_dump(f)]
    h = np.mean([np.mean(z) for z in zs]) * 2                  # mean bed height: twice the mean centre
    z0, z1 = cell, max(top * h, 3 * cell)
    dz = cell / 16
    edges = np.arange(z0, z1 + 1e-12, dz)
    counts = np.zeros(len(edges) - 1)
    for z in zs:
        counts += np.histogram(z, bins=edges)[0]
    centres = 0.5 * (edges[1:] + edges[:-1])
    n = counts / counts.mean()
    amp = fourier_amplitude(centres, n, cell)
    noise = float(np.mean([fourier_amplitude(centres, n, f * cell)
                           for f in (0.6, 0.7, 0.8, 0.9, 1.15, 1.25, 1.4)]))
    return amp, noise, len(files), centres, n


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("run", nargs="+", help="run folders (LABEL=FOLDER to name one)")
    ap.add_argument("--cell", type=float, required=True, help="cell height [m]")
    ap.add_argument("--from-step", type=int, default=0, help="first DEM step of the window")
    ap.add_argument("--top", type=float, default=0.8, help="top of the window / mean bed height")
    ap.add_argument("--csv", help="write the profiles n(z) of every run here")
    ap.add_argument("--plot", help="plot the profiles, the cell faces marked, here (PNG)")
    a = ap.parse_args(argv)
    out = []
    for spec in a.run:
        label, _, run = spec.rpartition("=")
        label = label or os.path.basename(os.path.abspath(run))
        amp, noise, nd, z, n = measure_profile(run, a.cell, a.from_step, a.top)
        out.append((label, amp, noise, z, n))
        print(f"{label}: layering amplitude {amp:.4f} at the cell period {a.cell:g} m, noise {noise:.4f}, "
              f"ratio {amp / noise if noise > 0 else float('inf'):.2f} ({nd} dumps)")
    if a.csv:
        import csv
        with open(a.csv, "w", newline="") as f:
            w = csv.writer(f, lineterminator="\n")   # quotes a label holding a comma
            w.writerow(["run", "z_m", "n_over_mean", "layering_amplitude", "noise"])
            for label, amp, noise, z, n in out:
                for zz, nn in zip(z, n):
                    w.writerow([label, f"{zz:.6g}", f"{nn:.5g}", f"{amp:.5g}", f"{noise:.5g}"])
    if a.plot:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
        fig, ax = plt.subplots(figsize=(7, 3.2), dpi=120)
        for label, amp, noise, z, n in out:
            ax.plot(z * 1e3, n, lw=1.0, label=f"{label}: amplitude {amp:.3f} (noise {noise:.3f})")
        for k in range(1, int(max(z) / a.cell) + 1):
            ax.axvline(k * a.cell * 1e3, color="0.85", lw=0.6, zorder=0)
        ax.set_xlabel("height [mm] (grey: cell faces)")
        ax.set_ylabel("particle-centre density / mean")
        ax.legend(fontsize=7)
        fig.tight_layout()
        fig.savefig(a.plot)
    return 0


if __name__ == "__main__":
    sys.exit(main())
