#!/usr/bin/python3
"""Which layer the particles near the distributor come from: for each LIGGGHTS dump, the
particles whose centres lie below a height, and the share of them from the lower layer of
the settled bed (atom type 1; the upper layer is type 2), beside the whole bed's share.

A mixed bed has the whole bed's share everywhere; a layer that stays unmixed keeps its own.

    layer_share.py DUMP [DUMP ...] [--below 0.005] [--json F]
"""
import argparse
import json
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", ".."))
from cfddem.post.dumps import read_dump  # noqa: E402


def layer_share(snapshot, below):
    """(particles below `below` [m], their lower-layer share, the whole bed's lower-layer share)"""
    z, lower = snapshot.col("z"), snapshot.col("type") == 1
    near = z < below
    n = int(near.sum())
    return n, (float(lower[near].mean()) if n else float("nan")), float(lower.mean())


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("dumps", nargs="+", metavar="DUMP")
    ap.add_argument("--below", type=float, default=0.005, help="the height [m] (default 0.005)")
    ap.add_argument("--json", help="write the rows here too")
    a = ap.parse_args(argv)
    if not a.below > 0:
        ap.error(f"--below {a.below}: a positive height [m]")
    rows = []
    for path in a.dumps:
        if not os.path.isfile(path):
            ap.error(f"{path}: no such dump")
        for s in read_dump(path):
            n, share, bed = layer_share(s, a.below)
            rows.append({"dump": path, "step": s.step, "below_m": a.below,
                         "particles_below": n, "lower_layer_share_below": share, "lower_layer_share_bed": bed})
            print(f"{os.path.basename(path)} step {s.step}: {n} particles below {a.below * 1e3:g} mm, "
                  f"{100 * share:.1f} % of them from the lower layer (the bed: {100 * bed:.1f} %)")
    if a.json:
        with open(a.json, "w") as f:
            json.dump(rows, f, indent=1)
            f.write("\n")


if __name__ == "__main__":
    main()
