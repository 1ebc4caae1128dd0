#!/usr/bin/python3
"""Agglomerates of a wet run: connected sets of particles joined by live liquid bridges.

An agglomerate is a connected set of >= 2 particles joined by live particle-particle
bridges; a particle without pp bridges is a singleton (an agglomerate of size 1 in the
size distribution, but not counted as an agglomerate).  Particles bridged to a wall are
counted per wall beside it (a wall does not join its particles into one agglomerate).

Per-atom columns of a wet run's LIGGGHTS `dump custom` (the plugin's contract):
    id, f_liquidBridges[1]            live pp bridges of the atom
        f_liquidBridges[2]            live particle-wall bridges of the atom
        f_bridgePartners[1..K]        ids of the atom's live pp-bridge partners, 0 = empty
                                      (K = 16; more than K bridges: the list overflowed)
        f_wallBridges[1..W]           optional: 1 = bridged to wall k this step
A dump without f_bridgePartners columns is a dry run (or one without bridge data): the
agglomerate keys are then None, never NaN.

Ids are read from the dump as floats; LIGGGHTS' default "%g" format keeps them exact up
to 999,999 (the paper's bed has 25,000).  For larger ids give the partner columns an
integer format (dump_modify format).

    agglomerates.py DUMP...     prints agglomerate_stats of every snapshot as JSON lines
"""
import json
import os
import re
import sys
import warnings
import numpy as np

PARTNER = re.compile(r"^f_bridgePartners\[(\d+)\]$")
WALL = re.compile(r"^f_wallBridges\[(\d+)\]$")
PP_COUNT = "f_liquidBridges[1]"
PW_COUNT = "f_liquidBridges[2]"

# the keys that become columns of postProcessing/particles.csv (names are a contract)
CONTRACT_KEYS = ("agglomerates", "agglomerates_10", "largest_agglomerate_share",
                 "mean_agglomerate_size")
STAT_KEYS = CONTRACT_KEYS + ("size_distribution", "wall_bridged", "partner_overflow")

_overflow_warned = False


def _index_columns(columns, pattern):
    """[(k, column name)] of the columns matching pattern, in the order of k."""
    found = [(int(m.group(1)), c) for c in columns for m in [pattern.match(c)] if m]
    return sorted(found)


def _roots(n, a, b):
    """Root (smallest index of its component) of each of n nodes joined by edges a-b.

    Vectorised union-find: every round hooks the larger of the two roots of each edge
    that still joins two trees onto the smaller one, then compresses all paths by pointer
    jumping (parent = parent[parent]) until every node points at its root.  Parents only
    ever point to smaller indices, so there are no cycles and the root of a component is
    its smallest index.  Every round hooks every root that shares an edge with a smaller
    root, so the number of roots drops each round; edges whose ends share a root are
    dropped for good.  A chain in random order takes O(log n) rounds."""
    parent = np.arange(n)
    while a.size:
        ra, rb = parent[a], parent[b]
        joins = ra != rb
        if not joins.any():
            break
        a, b, ra, rb = a[joins], b[joins], ra[joins], rb[joins]
        # any of the smaller roots is a valid target for a root hooked by several edges
        parent[np.maximum(ra, rb)] = np.minimum(ra, rb)
        while True:
            pp = parent[parent]
            if np.array_equal(pp, parent):
                break
            parent = pp
    return parent


def components(ids, pairs):
    """Component label of every particle, from an edge list of id pairs.

    ids:   (N,) particle ids (unique).
    pairs: (M, 2) id pairs (either order; duplicates allowed).  Pairs with an id not in
           `ids` (a partner that has left the domain) and self pairs are ignored.
    Returns an (N,) int array of labels 0..C-1, numbered by decreasing component size
    (label 0 = the largest component; ties in the order of their first particle in ids).
    Singletons are components of size 1."""
    ids = np.asarray(ids).astype(np.int64).ravel()
    n = ids.size
    if n == 0:
        return np.zeros(0, dtype=np.int64)
    order = np.argsort(ids, kind="stable")
    sids = ids[order]
    if np.any(sids[1:] == sids[:-1]):
        raise ValueError("components: duplicate particle ids (e.g. %d)"
                         % sids[1:][sids[1:] == sids[:-1]][0])
    pairs = np.asarray(pairs, dtype=np.int64).reshape(-1, 2)

    def index_of(v):
        pos = np.minimum(np.searchsorted(sids, v), n - 1)
        return order[pos], sids[pos] == v

    a, a_ok = index_of(pairs[:, 0])
    b, b_ok = index_of(pairs[:, 1])
    keep = a_ok & b_ok & (a != b)
    root = _roots(n, a[keep], b[keep])
    roots, inverse, sizes = np.unique(root, return_inverse=True, return_counts=True)
    rank = np.lexsort((roots, -sizes))          # by size descending, then first particle
    label = np.empty(rank.size, dtype=np.int64)
    label[rank] = np.arange(rank.size)
    return label[inverse]


def has_partner_columns(snap):
    return bool(_index_columns(snap.columns, PARTNER))


def bridge_pairs(snap):
    """Unique live pp bridges of a snapshot as an (M, 2) int array of ids, i < j, sorted.

    From the f_bridgePartners[k] columns: a pair listed by both atoms (the normal case) or
    by only one of them counts once; empty slots (0), self entries and partners not in the
    dump (left the domain) are ignored.  None when the dump has no partner columns (dry)."""
    cols = _index_columns(snap.columns, PARTNER)
    if not cols:
        return None
    ids = np.rint(snap.col("id")).astype(np.int64)
    slots = np.rint(snap.data[:, [snap.columns.index(c) for _, c in cols]]).astype(np.int64)
    i = np.repeat(ids, slots.shape[1])
    j = slots.ravel()
    listed = (j > 0) & (j != i)
    i, j = i[listed], j[listed]
    present = np.isin(j, ids)
    i, j = i[present], j[present]
    if not i.size:
        return np.zeros((0, 2), dtype=np.int64)
    lo, hi = np.minimum(i, j), np.maximum(i, j)
    base = np.int64(hi.max()) + 1
    key = np.unique(lo * base + hi)
    return np.column_stack([key // base, key % base])


def agglomerate_labels(snap):
    """(labels, sizes) of a snapshot: labels as components() (0 = the largest), sizes[c] =
    the particles of component c; None for a dump without partner columns."""
    pairs = bridge_pairs(snap)
    if pairs is None:
        return None
    labels = components(np.rint(snap.col("id")).astype(np.int64), pairs)
    return labels, np.bincount(labels, minlength=labels.max() + 1 if labels.size else 0)


def wall_bridged(snap):
    """Particles bridged to each wall: {"all_walls": n, "wall_1": n1, ...}.  Per wall from
    the f_wallBridges[k] columns (all_walls = bridged to at least one of them); without
    them only the total, from f_liquidBridges[2] > 0.  None without either."""
    cols = _index_columns(snap.columns, WALL)
    if cols:
        flags = snap.data[:, [snap.columns.index(c) for _, c in cols]] > 0.5
        out = {"all_walls": int(np.count_nonzero(flags.any(axis=1)))}
        for (k, _), n in zip(cols, np.count_nonzero(flags, axis=0)):
            out["wall_%d" % k] = int(n)
        return out
    if PW_COUNT in snap.columns:
        return {"all_walls": int(np.count_nonzero(snap.col(PW_COUNT) > 0.5))}
    return None


def partner_overflow(snap):
    """Particles with more live pp bridges (f_liquidBridges[1]) than partner slots; their
    lists are cut, the agglomerates use what is listed.  Warns once per process.  None
    without partner or count columns."""
    global _overflow_warned
    slots = len(_index_columns(snap.columns, PARTNER))
    if not slots or PP_COUNT not in snap.columns:
        return None
    n = int(np.count_nonzero(np.rint(snap.col(PP_COUNT)) > slots))
    if n and not _overflow_warned:
        _overflow_warned = True
        warnings.warn("bridge partner lists overflowed: %d particles (step %s) have more than "
                      "%d live pp bridges; agglomerates use the listed partners only "
                      "(counted in partner_overflow; warned once)" % (n, snap.step, slots),
                      RuntimeWarning, stacklevel=3)
    return n


def agglomerate_stats(snap):
    """Agglomerate statistics of one snapshot, as a dict with the keys:

    agglomerates               number of agglomerates (connected sets of >= 2 particles)
    agglomerates_10            number of agglomerates of >= 10 particles
    largest_agglomerate_share  particles of the largest agglomerate / particles in the dump
                               (0.0 when there is no agglomerate)
    mean_agglomerate_size      mean agglomerate size BY PARTICLE: the sum over particles of
                               the size of the agglomerate holding it, singletons counting
                               1, divided by the number of particles (= sum of size^2 /
                               N; 1.0 with no bridges, N when all are one agglomerate)
    size_distribution          {size: number of components of that size}, sizes ascending,
                               singletons included as size 1 (sum of size * count = N)
    wall_bridged               {"all_walls": n[, "wall_k": n_k...]}: particles bridged to
                               the walls (see wall_bridged()), beside the agglomerates
    partner_overflow           particles whose partner list overflowed (see
                               partner_overflow())

    The first four are the particles.csv columns.  For a dump without partner columns (a
    dry run) they and size_distribution are None (JSON null, never NaN); wall_bridged and
    partner_overflow are None when their columns are missing.  With no particles the
    share and the mean are None.  Values are Python ints/floats (JSON-ready)."""
    out = dict.fromkeys(STAT_KEYS)
    out["wall_bridged"] = wall_bridged(snap)
    out["partner_overflow"] = partner_overflow(snap)
    lab = agglomerate_labels(snap)
    if lab is None:
        return out
    labels, sizes = lab
    n = labels.size
    agg = sizes[sizes >= 2]
    out["agglomerates"] = int(agg.size)
    out["agglomerates_10"] = int(np.count_nonzero(agg >= 10))
    if n:
        out["largest_agglomerate_share"] = float(agg.max()) / n if agg.size else 0.0
        out["mean_agglomerate_size"] = float(np.sum(sizes.astype(np.float64) ** 2)) / n
    values, counts = np.unique(sizes, return_counts=True)
    out["size_distribution"] = {int(s): int(c) for s, c in zip(values, counts)}
    return out


def main(argv=None):
    sys.path.insert(0, os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__)))))  # tools/
    from cfddem.post.dumps import read_dump
    for path in (argv if argv is not None else sys.argv[1:]):
        for snap in read_dump(path):
            print(json.dumps(dict(file=path, step=snap.step, particles=len(snap),
                                  **agglomerate_stats(snap))))
    return 0


if __name__ == "__main__":
    sys.exit(main())
