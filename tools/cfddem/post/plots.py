"""PNG output a person would rather look at than read: front-view snapshots of the bed
(particles coloured by layer, like the seed paper's Figs. 1-2, or by liquid-bridge
agglomerate), agglomerate size distributions and time-series plots with several runs on
the same axes."""
import csv
import textwrap
import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from .agglomerates import agglomerate_labels  # noqa: E402

LAYER_COLOURS = {1: "#1f4e9c", 2: "#e8a317"}   # lower layer blue, upper layer amber
# the largest agglomerates, in order (tab10/tab20 without their greys)
AGGLOMERATE_COLOURS = ["#1f77b4", "#d62728", "#2ca02c", "#ff7f0e", "#9467bd", "#8c564b",
                       "#e377c2", "#bcbd22", "#17becf", "#aec7e8", "#ff9896", "#98df8a",
                       "#ffbb78", "#c5b0d5", "#c49c94", "#f7b6d2", "#dbdb8d", "#9edae5"]
OTHER_AGGLOMERATE_COLOUR = "#606060"   # agglomerates beyond the coloured largest ones
SINGLETON_COLOUR = "#cccccc"           # particles without pp bridges


def snapshot(ax, snap, box, title=None, zmax=None, colours=None):
    """Front view (x-z) of one dump snapshot, particles drawn to scale, coloured by type
    (LAYER_COLOURS), or by `colours` (one colour per particle, in the dump's order)."""
    x, z, r = snap.col("x"), snap.col("z"), snap.col("radius")
    if colours is None:
        colours = [LAYER_COLOURS.get(v, "#888888") for v in snap.col("type").astype(int)]
    order = np.argsort(snap.col("y"))            # draw back to front
    x, z, r = x[order], z[order], r[order]
    colours = [colours[i] for i in order]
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
    ax.scatter(x, z, s=s, c=colours, linewidths=0)
    ax.set_xticks([])
    ax.set_yticks([])
    if title:
        ax.set_title(title, fontsize=8)


def _bar_length(width, wanted):
    """`wanted` [m] if it fits in 80 % of the panel width, else the largest 1/2/5 x 10^k
    that fits in half of it."""
    if wanted <= 0.8 * width:
        return wanted
    k = np.floor(np.log10(0.5 * width))
    for m in (5.0, 2.0, 1.0):
        if m * 10 ** k <= 0.5 * width:
            return m * 10 ** k
    return 10 ** k


def _length_text(metres):
    mm = metres * 1e3
    return "%g mm" % float("%.3g" % mm) if mm >= 1 else "%g um" % float("%.3g" % (mm * 1e3))


def _scale_and_range(ax, box, zmax, scale_bar):
    """A length scale bar under the panel (at its left edge) and the shown height range as
    the panel's y label."""
    z0, z1 = box[2][0], zmax if zmax else box[2][1]
    ax.set_ylabel("height %s to %s" % (("%g" % float("%.4g" % (z0 * 1e3))),
                                        "%g mm" % float("%.4g" % (z1 * 1e3))), fontsize=7)
    if scale_bar:
        L = _bar_length(box[0][1] - box[0][0], scale_bar)
        tr = matplotlib.transforms.blended_transform_factory(ax.transData, ax.transAxes)
        x0 = box[0][0]
        ax.plot([x0, x0 + L], [-0.012, -0.012], color="k", lw=2.5, solid_capstyle="butt",
                transform=tr, clip_on=False)
        ax.text(x0, -0.022, _length_text(L), transform=tr, ha="left", va="top", fontsize=6)


def _strip(panels, box, path, zmax, suptitle, scale_bar):
    """panels: list of (snap, title, colours or None) drawn side by side into one PNG."""
    n = len(panels)
    width = box[0][1] - box[0][0]
    height = (zmax or box[2][1]) - box[2][0]
    panel_h = 6.0
    panel_w = max(0.8, panel_h * width / height)
    fig, axes = plt.subplots(1, n, figsize=(panel_w * n + 0.7, panel_h + 0.9), dpi=150, squeeze=False)
    for k, (ax, (snap, title, colours)) in enumerate(zip(axes[0], panels)):
        snapshot(ax, snap, box, title, zmax, colours=colours)
        if k == 0:
            _scale_and_range(ax, box, zmax, scale_bar)
    if suptitle:
        fig.suptitle(suptitle, fontsize=9)
    fig.tight_layout()
    fig.savefig(path)
    plt.close(fig)


def snapshot_strip(snaps_with_titles, box, path, zmax=None, suptitle=None, scale_bar=0.01):
    """A row of snapshots (like the paper's figures) written to one PNG, coloured by layer.
    The first panel carries a length scale bar (`scale_bar` [m], 10 mm; shorter when the
    bed is narrower; None: none) and the height range shown (box z to zmax)."""
    _strip([(snap, title, None) for snap, title in snaps_with_titles], box, path, zmax,
           suptitle, scale_bar)


def agglomerate_colours(snap, n_largest=8):
    """(colours per particle in the dump's order, caption) for an agglomerate snapshot: the
    n_largest agglomerates (>= 2 particles) each in its own colour (AGGLOMERATE_COLOURS, in
    order of size), smaller agglomerates dark grey, singletons light grey.  A dump without
    bridge partner columns: all light grey, caption "no bridge data"."""
    lab = agglomerate_labels(snap)
    if lab is None:
        return [SINGLETON_COLOUR] * len(snap), "no bridge data"
    labels, sizes = lab
    n_largest = min(n_largest, len(AGGLOMERATE_COLOURS))
    table = np.array([AGGLOMERATE_COLOURS[c] if c < n_largest and sizes[c] >= 2
                      else OTHER_AGGLOMERATE_COLOUR if sizes[c] >= 2 else SINGLETON_COLOUR
                      for c in range(sizes.size)], dtype=object)
    n_agg = int(np.count_nonzero(sizes >= 2))
    share = sizes[0] / labels.size if n_agg else 0.0
    caption = "%d aggl., largest %.0f %%" % (n_agg, 100 * share)
    return list(table[labels]), caption


def agglomerate_strip(snaps_with_titles, box, path, zmax=None, suptitle=None, scale_bar=0.01,
                      n_largest=8):
    """A row of front-view snapshots like snapshot_strip, coloured by liquid-bridge
    agglomerate (see agglomerate_colours; the colours rank the agglomerates of each panel
    by size, so one colour may be different agglomerates at different times).  Each
    panel's title gets the number of agglomerates and the largest one's share of the
    particles; the first panel carries the scale bar and the height range shown."""
    panels = []
    for snap, title in snaps_with_titles:
        colours, caption = agglomerate_colours(snap, n_largest)
        panels.append((snap, "%s\n%s" % (title, caption) if title else caption, colours))
    if suptitle is None:
        suptitle = ("largest %d agglomerates in colour, smaller ones dark grey, single "
                    "particles light grey" % min(n_largest, len(AGGLOMERATE_COLOURS)))
    _strip(panels, box, path, zmax, suptitle, scale_bar)


def size_fractions(dist, log_bins=False):
    """(size, fraction of particles) of a size distribution {size: count}: per size, or
    (log_bins) per bin [2^k, 2^(k+1)) at the bin's geometric middle, empty bins between
    the smallest and the largest size as NaN (a gap in the curve); fractions sum to 1."""
    s = np.array(sorted(dist), dtype=float)
    c = np.array([dist[v] for v in sorted(dist)], dtype=float)
    f = s * c / np.sum(s * c)
    if not log_bins:
        return s, f
    k = np.floor(np.log2(s)).astype(int)
    bins = np.arange(k.min(), k.max() + 1)
    return 2.0 ** (bins + 0.5), np.array([f[k == b].sum() if np.any(k == b) else np.nan
                                          for b in bins])


def size_distribution_plot(dists_with_labels, path, title=None, log_bins=False):
    """Agglomerate size s against the number fraction of particles in agglomerates of size
    s (s * count / particles; singletons at s = 1), log axes, one series per entry (e.g.
    per time): markers per size, or with log_bins the fraction per bin [2^k, 2^(k+1))
    joined by lines.  dists_with_labels: list of (label, size_distribution) as
    agglomerates.agglomerate_stats gives it ({size: count}); None (a dry dump) is listed
    in the legend as "no bridge data" without a curve."""
    fig, ax = plt.subplots(figsize=(6, 4), dpi=120)
    cmap = plt.get_cmap("viridis")
    n = len(dists_with_labels)
    for k, (label, dist) in enumerate(dists_with_labels):
        if not dist:
            ax.plot([], [], " ", label="%s: no bridge data" % label)
            continue
        x, y = size_fractions(dist, log_bins)
        ax.plot(x, y, "o-" if log_bins else "o", ms=3.5, lw=1.0, alpha=0.85,
                color=cmap(0.9 * k / max(1, n - 1)), label=label)
    ax.set_xscale("log")
    ax.set_yscale("log")
    ax.set_xlabel("agglomerate size [particles]" + (" (bins of 2^k to 2^(k+1))" if log_bins else ""))
    ax.set_ylabel("fraction of particles")
    ax.grid(alpha=0.3, which="both")
    ax.legend(fontsize=7, loc="best")
    if title:
        ax.set_title(title, fontsize=9)
    fig.tight_layout()
    fig.savefig(path)
    plt.close(fig)


def read_csv(path):
    with open(path) as f:
        rows = [r for r in csv.DictReader(f)]
    return {k: np.array([float(r[k]) if r[k] not in ("", "nan") else np.nan for r in rows])
            for k in (rows[0].keys() if rows else [])}


def time_series(runs, columns, path, xlabel="time [s]", ylabels=None, hlines=None, t_gas=None, title=None):
    """runs: list of (label, dict of arrays with key 't'); one panel per column; t_gas: the
    time the gas is switched on, marked on every panel; title above the first panel"""
    fig, axes = plt.subplots(len(columns), 1, figsize=(7, 2.2 * len(columns)), dpi=120,
                             sharex=True, squeeze=False)
    for ax, col in zip(axes[:, 0], columns):
        for label, data in runs:
            if col in data and len(data[col]):
                ax.plot(data["t"], data[col], label=label, lw=1.2)
        if hlines and col in hlines:
            for y, lab in hlines[col]:
                ax.axhline(y, color="k", ls="--", lw=0.8, label=lab)
        if t_gas is not None:
            ax.axvline(t_gas, color="0.4", ls=":", lw=1.0, label="gas on")
        ax.set_ylabel((ylabels or {}).get(col, col))
        ax.grid(alpha=0.3)
        ax.legend(fontsize=7, loc="best")
    axes[-1, 0].set_xlabel(xlabel)
    if title:
        # many runs' labels make a long title: wrapped to the figure's width, not cut off
        axes[0, 0].set_title("\n".join(textwrap.wrap(title, 90)), fontsize=9)
    fig.tight_layout()
    fig.savefig(path)
    plt.close(fig)
