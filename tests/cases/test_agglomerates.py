"""Liquid-bridge agglomerates (tools/cfddem/post/agglomerates.py) on synthetic bridge graphs
with hand-counted components: chains joined by a link listed once, a ring listed once per
pair, a star listed from both sides, a pair, isolated particles, a partner id missing
from the dump, an overflowed partner list, walls, a dry dump; the same snapshot built in
memory and read back from a dump file; the vectorised union-find against a plain one;
25,000 particles with ~60,000 bridges in < 1 s; and the agglomerate plots written."""
import json
import os
import sys
import time
import warnings
import numpy as np

root = os.environ.get("CFDDEM_ROOT", "../..")
work = os.environ.get("CFDDEM_TEST_WORK", ".")
sys.path.insert(0, os.path.join(root, "tools"))
from cfddem.post import agglomerates as ag  # noqa: E402
from cfddem.post.agglomerates import components, bridge_pairs, agglomerate_stats  # noqa: E402
from cfddem.post.dumps import Snapshot, read_dump  # noqa: E402

failures = []
checks = 0


def check(name, ok, detail=""):
    global checks
    checks += 1
    shown = "" if isinstance(detail, str) and not detail else "  (%s)" % (detail,)
    print("%-4s %s%s" % ("ok" if ok else "FAIL", name, shown))
    if not ok:
        failures.append(name)


BASE = ["id", "type", "x", "y", "z", "vx", "vy", "vz", "radius"]
SLOTS = 16


def wet_snapshot(ids, partners, counts=None, pw=None, walls=None, slots=SLOTS, rng=None,
                 with_counts=True, step=1000):
    """A wet Snapshot: partners {id: [listed partner ids]} (cut to `slots`), counts {id:
    live pp bridges} (default: listed), pw {id: wall bridges}, walls {id: [wall k...]}
    (f_wallBridges[1..3] columns when given)."""
    rng = rng or np.random.default_rng(0)
    ids = list(ids)
    n = len(ids)
    cols = list(BASE)
    if with_counts:
        cols += ["f_liquidBridges[1]", "f_liquidBridges[2]"]
    cols += ["f_bridgePartners[%d]" % k for k in range(1, slots + 1)]
    if walls is not None:
        cols += ["f_wallBridges[%d]" % k for k in (1, 2, 3)]
    data = np.zeros((n, len(cols)))
    data[:, 0] = ids
    data[:, 1] = 1
    data[:, 2:5] = rng.uniform([0, 0, 0], [0.032, 0.008, 0.05], size=(n, 3))
    data[:, 8] = 0.0005
    for row, i in enumerate(ids):
        listed = list(partners.get(i, []))[:slots]
        c = len(BASE)
        if with_counts:
            data[row, c] = (counts or {}).get(i, len(listed))
            data[row, c + 1] = (pw or {}).get(i, 0)
            c += 2
        data[row, c:c + len(listed)] = listed
        if walls is not None:
            for k in walls.get(i, []):
                data[row, cols.index("f_wallBridges[%d]" % k)] = 1
    box = np.array([[0, 0.032], [0, 0.008], [0, 0.2]])
    return Snapshot(step, box, cols, data)


def both_sides(edges):
    p = {}
    for a, b in edges:
        p.setdefault(a, []).append(b)
        p.setdefault(b, []).append(a)
    return p


# ---------------------------------------------------------------- the hand-counted graph
# chain 1-2-3 and chain 4-5 (both sides), joined by 3-4 listed by 4 only  -> 5 particles
# ring 10..21, each pair listed only by its smaller id                     -> 12
# star: centre 30, leaves 31..37, both sides, centre lists 31 twice        -> 8
# pair 40-41 listed by 41 only                                             -> 2
# isolated 50, 51, 52; 51 lists 999 (left the domain), 52 lists itself     -> 3 x 1
# overflow: centre 60 has 20 live bridges to 61..80 but lists 61..76; 77, 78 list 60
#           back, 79 and 80 list nothing                                   -> 19, 2 x 1
chain = [(1, 2), (2, 3), (4, 5)]
ring = [(i, i + 1) for i in range(10, 21)] + [(10, 21)]
star = [(30, k) for k in range(31, 38)]
partners = both_sides(chain + star)
partners[4].append(3)
for a, b in ring:
    partners.setdefault(a, []).append(b)
    partners.setdefault(b, [])
partners[30].insert(0, 31)
partners[41] = [40]
partners[40] = []
partners[51] = [999]
partners[52] = [52]
partners[50] = []
partners[60] = list(range(61, 81))            # cut to 16 slots by wet_snapshot
for k in range(61, 79):
    partners[k] = [60]
partners[79] = []
partners[80] = []
counts = {60: 20, 79: 1, 80: 1}               # 79, 80: bridged to 60, listed by nobody
walls = {1: [1], 2: [1], 60: [1, 2], 79: [2]}  # wall 3: nobody
pw = {i: len(w) for i, w in walls.items()}
ids = sorted(partners)
order = np.random.default_rng(3).permutation(len(ids))
ids_shuffled = [ids[k] for k in order]         # the dump is in no particular order
N = len(ids)

expected_pairs = sorted([(1, 2), (2, 3), (3, 4), (4, 5)] + ring + star + [(40, 41)]
                        + [(60, k) for k in range(61, 79)])
expected_sizes = {1: 5, 2: 1, 5: 1, 8: 1, 12: 1, 19: 1}
expected = {
    "agglomerates": 5,
    "agglomerates_10": 2,
    "largest_agglomerate_share": 19 / 51,
    "mean_agglomerate_size": (5 ** 2 + 12 ** 2 + 8 ** 2 + 2 ** 2 + 19 ** 2 + 5) / 51,
    "size_distribution": expected_sizes,
    "wall_bridged": {"all_walls": 4, "wall_1": 3, "wall_2": 2, "wall_3": 0},
    "partner_overflow": 1,
}
check("hand graph has 51 particles", N == 51, N)


def check_stats(name, st, exp):
    check("%s: keys" % name, set(st) == set(ag.STAT_KEYS) and set(exp) == set(ag.STAT_KEYS),
          sorted(st))
    for k in ag.STAT_KEYS:
        v, e = st.get(k), exp[k]
        ok = (abs(v - e) < 1e-12) if isinstance(e, float) and v is not None else v == e
        check("%s: %s" % (name, k), ok, "%r, expected %r" % (v, e))
    check("%s: JSON without NaN" % name, bool(json.dumps(st, allow_nan=False)))


snap = wet_snapshot(ids_shuffled, partners, counts=counts, pw=pw, walls=walls)
pairs = bridge_pairs(snap)
check("bridge_pairs: unique i<j pairs, asymmetric/duplicate/missing/self handled",
      [tuple(p) for p in pairs.tolist()] == expected_pairs, "%d pairs" % len(pairs))
ag._overflow_warned = False
with warnings.catch_warnings(record=True) as caught:
    warnings.simplefilter("always")
    st = agglomerate_stats(snap)
    agglomerate_stats(snap)
check_stats("hand graph", st, expected)
check("overflow warned once over two calls",
      len([w for w in caught if "overflow" in str(w.message)]) == 1, [str(w.message) for w in caught])

# components() directly: labels by decreasing size, 0 = the largest (E, 19 particles)
lab = components(snap.col("id"), pairs)
sid = snap.col("id").astype(int)
byid = dict(zip(sid, lab))
check("components: label 0 is the 19-particle agglomerate",
      sorted(i for i in sid if byid[i] == 0) == [60] + list(range(61, 79)))
check("components: ring is label 1, star label 2, chain label 3, pair label 4",
      all(byid[i] == 1 for i in range(10, 22)) and all(byid[i] == 2 for i in range(30, 38))
      and all(byid[i] == 3 for i in range(1, 6)) and byid[40] == byid[41] == 4)
check("components: 10 components", lab.max() + 1 == 10, lab.max() + 1)
lab2 = components([7, 3, 5, 9], [(3, 7), (7, 3), (5, 123), (9, 9), (5, 9)])
check("components: small list (duplicates, missing id, self pair)",
      lab2.tolist() == [0, 0, 1, 1], lab2.tolist())
check("components: no particles", components([], []).size == 0)
check("components: no pairs -> every particle alone",
      sorted(components([4, 2, 8], np.zeros((0, 2))).tolist()) == [0, 1, 2])
try:
    components([1, 2, 2], [(1, 2)])
    check("components: duplicate ids raise", False)
except ValueError as e:
    check("components: duplicate ids raise", True, e)

# exactly 16 bridges fill the list without overflowing it; 17 overflow it
full = both_sides([(1, k) for k in range(2, 18)])
ag._overflow_warned = True
st16 = agglomerate_stats(wet_snapshot(sorted(full), full))
st17 = agglomerate_stats(wet_snapshot(sorted(full), full, counts={1: 17}))
check("16 listed bridges of 16 slots: no overflow; 17 live: one",
      st16["partner_overflow"] == 0 and st17["partner_overflow"] == 1
      and st16["size_distribution"] == st17["size_distribution"] == {17: 1},
      (st16["partner_overflow"], st17["partner_overflow"]))

# walls from f_liquidBridges[2] only: one total
snap_nowall = wet_snapshot(ids_shuffled, partners, counts=counts, pw=pw)
ag._overflow_warned = True
exp_nowall = dict(expected, wall_bridged={"all_walls": 4})
check_stats("no per-wall columns", agglomerate_stats(snap_nowall), exp_nowall)

# partner columns without f_liquidBridges: agglomerates, but overflow and walls unknown
snap_nocount = wet_snapshot(ids_shuffled, partners, with_counts=False)
check_stats("partner columns only", agglomerate_stats(snap_nocount),
            dict(expected, wall_bridged=None, partner_overflow=None))

# a dry dump: everything None (JSON null)
rng = np.random.default_rng(1)
dry = Snapshot(0, np.array([[0, 0.032], [0, 0.008], [0, 0.2]]), list(BASE),
               np.column_stack([np.arange(1, 101), np.ones(100), rng.uniform(0, 0.008, (100, 3)),
                                np.zeros((100, 3)), np.full(100, 0.0005)]))
check("dry dump: bridge_pairs is None", bridge_pairs(dry) is None)
check_stats("dry dump", agglomerate_stats(dry), dict.fromkeys(ag.STAT_KEYS))
# a wet dump with bridge counts but no partner columns (older plugin): no agglomerates
wet_old = Snapshot(0, dry.box, BASE + ["f_liquidBridges[1]", "f_liquidBridges[2]"],
                   np.column_stack([dry.data, np.full(100, 2), (np.arange(100) < 7).astype(float)]))
check_stats("counts without partner columns", agglomerate_stats(wet_old),
            dict(dict.fromkeys(ag.STAT_KEYS), wall_bridged={"all_walls": 7}))
# wet, but no bridge at all; and no particles at all
lonely = wet_snapshot(range(1, 31), {})
check_stats("wet, no bridges", agglomerate_stats(lonely),
            {"agglomerates": 0, "agglomerates_10": 0, "largest_agglomerate_share": 0.0,
             "mean_agglomerate_size": 1.0, "size_distribution": {1: 30},
             "wall_bridged": {"all_walls": 0}, "partner_overflow": 0})
empty = wet_snapshot([], {})
check_stats("wet, no particles", agglomerate_stats(empty),
            {"agglomerates": 0, "agglomerates_10": 0, "largest_agglomerate_share": None,
             "mean_agglomerate_size": None, "size_distribution": {},
             "wall_bridged": {"all_walls": 0}, "partner_overflow": 0})

# ------------------------------------------------- written as a LIGGGHTS dump, read back
def write_dump(f, s):
    f.write("ITEM: TIMESTEP\n%d\nITEM: NUMBER OF ATOMS\n%d\nITEM: BOX BOUNDS ff ff ff\n" % (s.step, len(s)))
    for lo, hi in s.box:
        f.write("%g %g\n" % (lo, hi))
    f.write("ITEM: ATOMS %s\n" % " ".join(s.columns))
    for row in s.data:                         # LIGGGHTS: ints for id/type, %g for the rest
        f.write("%d %d %s\n" % (row[0], row[1], " ".join("%g" % v for v in row[2:])))


path = os.path.join(work, "agglomerates_dump.liggghts")
with open(path, "w") as f:
    write_dump(f, snap)
    write_dump(f, dry)
back = read_dump(path)
check("dump file: two snapshots read back", len(back) == 2 and back[0].step == 1000, len(back))
check_stats("dump file, wet snapshot", agglomerate_stats(back[0]), expected)
check_stats("dump file, dry snapshot", agglomerate_stats(back[1]), dict.fromkeys(ag.STAT_KEYS))
p = ag.main([path])
check("command line prints the stats", p == 0)


# ---------------------------------------- the vectorised union-find against a plain one
def reference_components(ids, pairs):
    parent = {i: i for i in ids}

    def find(i):
        while parent[i] != i:
            parent[i] = parent[parent[i]]
            i = parent[i]
        return i
    for a, b in pairs:
        if a in parent and b in parent:
            ra, rb = find(a), find(b)
            if ra != rb:
                parent[max(ra, rb)] = min(ra, rb)
    return np.array([find(i) for i in ids])


def same_partition(l1, l2):
    k = len(set(zip(l1.tolist(), l2.tolist())))
    return k == len(set(l1.tolist())) == len(set(l2.tolist()))


rng = np.random.default_rng(11)
ok_all = True
for trial in range(30):
    n = int(rng.integers(1, 400))
    tid = rng.choice(np.arange(1, 5 * n + 1), size=n, replace=False)
    m = int(rng.integers(0, 2 * n))
    tp = rng.choice(np.concatenate([tid, [10 ** 7]]), size=(m, 2))   # some ids not present
    ok_all &= same_partition(components(tid, tp), reference_components(tid.tolist(), tp.tolist()))
check("components = plain union-find on 30 random graphs", ok_all)


# ---------------------------- 25,000 particles, ~60,000 bridges: a lattice bed, < 1 s
def lattice_bed(nx=64, ny=8, nz=49, keep=0.84, seed=5):
    """Spheres of 1 mm on a 1 mm cubic lattice (64 x 8 x 49 mm = 25,088), bridges between
    lattice neighbours kept with probability `keep`, listed by both partners, ids shuffled."""
    rng = np.random.default_rng(seed)
    n = nx * ny * nz
    g = np.arange(n).reshape(nx, ny, nz)
    edges = np.vstack([np.column_stack([g[:-1].ravel(), g[1:].ravel()]),
                       np.column_stack([g[:, :-1].ravel(), g[:, 1:].ravel()]),
                       np.column_stack([g[:, :, :-1].ravel(), g[:, :, 1:].ravel()])])
    edges = edges[rng.random(len(edges)) < keep]
    tag = rng.permutation(n) + 1                          # atom ids
    src = np.concatenate([edges[:, 0], edges[:, 1]])
    dst = np.concatenate([edges[:, 1], edges[:, 0]])
    o = np.argsort(src, kind="stable")
    src, dst = src[o], dst[o]
    first = np.searchsorted(src, src)                     # rank of each entry in its row
    slot = np.arange(len(src)) - first
    cols = BASE + ["f_liquidBridges[1]", "f_liquidBridges[2]"] + \
        ["f_bridgePartners[%d]" % k for k in range(1, SLOTS + 1)]
    data = np.zeros((n, len(cols)))
    data[:, 0] = tag
    data[:, 1] = np.where(np.indices((nx, ny, nz))[2].ravel() < nz // 2, 1, 2)
    xyz = np.indices((nx, ny, nz)).reshape(3, -1).T * 1e-3 + 5e-4
    data[:, 2:5] = xyz
    data[:, 8] = 5e-4
    data[:, 9] = np.bincount(src, minlength=n)
    data[:, 10] = (xyz[:, 0] < 1e-3) | (xyz[:, 0] > (nx - 1) * 1e-3)   # side walls
    data[src, 11 + slot] = tag[dst]
    box = np.array([[0, nx * 1e-3], [0, ny * 1e-3], [0, 0.1]])
    return Snapshot(0, box, cols, data), tag[edges]


big, big_edges = lattice_bed()
best = float("inf")
for _ in range(3):
    t0 = time.perf_counter()
    big_pairs = bridge_pairs(big)
    big_stats = agglomerate_stats(big)
    best = min(best, time.perf_counter() - t0)
print("     lattice bed: %d particles, %d bridges, %d agglomerates, largest %.3f, "
      "mean size by particle %.1f" % (len(big), len(big_pairs), big_stats["agglomerates"],
                                      big_stats["largest_agglomerate_share"],
                                      big_stats["mean_agglomerate_size"]))
check("lattice bed: 25,088 particles, ~60,000 bridges",
      len(big) == 25088 and 55000 < len(big_pairs) < 65000, len(big_pairs))
check("lattice bed: bridge_pairs + agglomerate_stats < 1 s", best < 1.0, "best of 3: %.3f s" % best)
ref = reference_components(big.col("id").astype(int).tolist(), big_edges.tolist())
check("lattice bed: same components as plain union-find",
      same_partition(components(big.col("id"), big_pairs), ref))
sizes = np.bincount(np.unique(ref, return_inverse=True)[1])
check("lattice bed: stats agree with plain union-find",
      big_stats["agglomerates"] == int(np.sum(sizes >= 2))
      and big_stats["agglomerates_10"] == int(np.sum(sizes >= 10))
      and abs(big_stats["largest_agglomerate_share"] - sizes.max() / len(big)) < 1e-12
      and abs(big_stats["mean_agglomerate_size"] - np.sum(sizes.astype(float) ** 2) / len(big)) < 1e-9)

# worst case for the rounds of the vectorised union-find: one chain through all 25,000
# in random id order, each link listed once
rng = np.random.default_rng(8)
cid = rng.permutation(25000) + 1
t0 = time.perf_counter()
lab = components(cid, np.column_stack([cid[:-1], cid[1:]]))
t_chain = time.perf_counter() - t0
check("25,000-particle chain in random order: one component, < 1 s",
      lab.max() == 0 and t_chain < 1.0, "%.3f s" % t_chain)

# -------------------------------------------------------------------------------- plots
from cfddem.post import plots  # noqa: E402
small, _ = lattice_bed(nx=32, ny=4, nz=40, keep=0.45, seed=2)
sparse, _ = lattice_bed(nx=32, ny=4, nz=40, keep=0.25, seed=3)
drysmall = Snapshot(0, small.box, BASE, small.data[:, :len(BASE)].copy())
out = {}
t0 = time.perf_counter()
out["agglomerate strip"] = os.path.join(work, "agglomerates-strip.png")
plots.agglomerate_strip([(small, "t = 0.50 s"), (sparse, "t = 1.00 s"), (drysmall, "dry")],
                        small.box, out["agglomerate strip"], zmax=0.05)
out["layer strip"] = os.path.join(work, "layers-strip.png")
plots.snapshot_strip([(small, "t = 0.50 s"), (drysmall, "dry")], small.box, out["layer strip"],
                     zmax=0.05, suptitle="lower layer blue, upper layer amber")
out["size distribution"] = os.path.join(work, "agglomerate-sizes.png")
plots.size_distribution_plot([("t = 0.50 s", agglomerate_stats(small)["size_distribution"]),
                              ("t = 1.00 s", agglomerate_stats(sparse)["size_distribution"]),
                              ("dry", None)], out["size distribution"], title="synthetic")
out["size distribution, log bins"] = os.path.join(work, "agglomerate-sizes-binned.png")
plots.size_distribution_plot([("t = 0.50 s", agglomerate_stats(small)["size_distribution"]),
                              ("t = 1.00 s", agglomerate_stats(sparse)["size_distribution"])],
                             out["size distribution, log bins"], log_bins=True)
print("     plots written in %.1f s" % (time.perf_counter() - t0))
for name, p in out.items():
    check("plot: %s written" % name, os.path.exists(p) and os.path.getsize(p) > 5000, p)
c, caption = plots.agglomerate_colours(drysmall)
check("agglomerate colours of a dry dump: all singleton grey",
      caption == "no bridge data" and set(c) == {plots.SINGLETON_COLOUR})
c, caption = plots.agglomerate_colours(snap, n_largest=2)
cid = dict(zip(snap.col("id").astype(int), c))
check("agglomerate colours: two largest coloured, other agglomerates dark, singletons light",
      cid[60] == plots.AGGLOMERATE_COLOURS[0] and cid[10] == plots.AGGLOMERATE_COLOURS[1]
      and cid[30] == cid[1] == plots.OTHER_AGGLOMERATE_COLOUR
      and cid[50] == cid[79] == plots.SINGLETON_COLOUR, caption)
x, y = plots.size_fractions(expected_sizes)
check("size fractions per size (hand graph)", x.tolist() == [1, 2, 5, 8, 12, 19]
      and np.allclose(y * 51, [5, 2, 5, 8, 12, 19]), y * 51)
x, y = plots.size_fractions(expected_sizes, log_bins=True)
check("size fractions in bins 1, 2-3, 4-7, 8-15, 16-31 (hand graph)",
      np.allclose(x, 2 ** (np.arange(5) + 0.5)) and np.allclose(y * 51, [5, 2, 5, 20, 19]), y * 51)
check("scale bar: 10 mm in a 32 mm bed, 2 mm in a 5 mm one",
      plots._bar_length(0.032, 0.01) == 0.01 and abs(plots._bar_length(0.005, 0.01) - 0.002) < 1e-15)

print("%d passed, %d failed" % (checks - len(failures), len(failures)))
sys.exit(1 if failures else 0)
