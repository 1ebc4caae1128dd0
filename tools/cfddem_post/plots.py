"""PNG output a person would rather look at than read: front-view snapshots of the bed
(particles coloured by layer, like the seed paper's Figs. 1-2) and time-series plots
with several runs on the same axes."""
import csv
import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

LAYER_COLOURS = {1: "#1f4e9c", 2: "#e8a317"}   # lower layer blue, upper layer amber


def snapshot(ax, snap, box, title=None, zmax=None):
    """Front view (x-z) of one dump snapshot, particles drawn to scale, coloured by type."""
    x, z, r = snap.col("x"), snap.col("z"), snap.col("radius")
    t = snap.col("type").astype(int)
    order = np.argsort(snap.col("y"))            # draw back to front
    x, z, r, t = x[order], z[order], r[order], t[order]
    ax.set_xlim(box[0][0], box[0][1])
    ax.set_ylim(box[2][0], zmax if zmax else box[2][1])
    ax.set_aspect("equal")
    # marker size in points^2 from the radius in data units
    fig = ax.figure
    fig.canvas.draw()
    p0 = ax.transData.transform((0, 0))
    p1 = ax.transData.transform((1, 0))
    pts_per_m = (p1[0] - p0[0]) * 72.0 / fig.dpi
    s = (2 * r * pts_per_m) ** 2
    colours = [LAYER_COLOURS.get(v, "#888888") for v in t]
    ax.scatter(x, z, s=s, c=colours, linewidths=0)
    ax.set_xticks([])
    ax.set_yticks([])
    if title:
        ax.set_title(title, fontsize=8)


def snapshot_strip(snaps_with_titles, box, path, zmax=None, suptitle=None):
    """A row of snapshots (like the paper's figures) written to one PNG."""
    n = len(snaps_with_titles)
    width = box[0][1] - box[0][0]
    height = (zmax or box[2][1]) - box[2][0]
    panel_h = 6.0
    panel_w = max(0.8, panel_h * width / height)
    fig, axes = plt.subplots(1, n, figsize=(panel_w * n + 0.5, panel_h + 0.6), dpi=150, squeeze=False)
    for ax, (snap, title) in zip(axes[0], snaps_with_titles):
        snapshot(ax, snap, box, title, zmax)
    if suptitle:
        fig.suptitle(suptitle, fontsize=9)
    fig.tight_layout()
    fig.savefig(path)
    plt.close(fig)


def read_csv(path):
    with open(path) as f:
        rows = [r for r in csv.DictReader(f)]
    return {k: np.array([float(r[k]) if r[k] not in ("", "nan") else np.nan for r in rows])
            for k in (rows[0].keys() if rows else [])}


def time_series(runs, columns, path, xlabel="time [s]", ylabels=None, hlines=None):
    """runs: list of (label, dict of arrays with key 't'); one panel per column."""
    fig, axes = plt.subplots(len(columns), 1, figsize=(7, 2.2 * len(columns)), dpi=120,
                             sharex=True, squeeze=False)
    for ax, col in zip(axes[:, 0], columns):
        for label, data in runs:
            if col in data and len(data[col]):
                ax.plot(data["t"], data[col], label=label, lw=1.2)
        if hlines and col in hlines:
            for y, lab in hlines[col]:
                ax.axhline(y, color="k", ls="--", lw=0.8, label=lab)
        ax.set_ylabel((ylabels or {}).get(col, col))
        ax.grid(alpha=0.3)
        ax.legend(fontsize=7, loc="best")
    axes[-1, 0].set_xlabel(xlabel)
    fig.tight_layout()
    fig.savefig(path)
    plt.close(fig)
