#!/usr/bin/python3
"""A bridged pair at rest under the two readings of the bridge at overlap, against the DEM step.

    ./cfddem bench bridge-chatter [--out DIR]

Two of the paper's wet spheres (phi 1e-3, R 0.5 mm, the cases' spring-dashpot with friction
0.3 and restitution 0.9, LIGGGHTS' tangential history), no gravity, started 0.5 um into
contact at rest, so that their bridge forms at once; 20 ms, the second 10 ms measured:
  - mikami_overlap hold (the printed reading): the capillary force stays at its contact value
    while the surfaces overlap, so the pair comes to rest where the spring balances it;
  - mikami_overlap none (the cases' no-overlap reading): no capillary force at overlap, its
    largest value at contact; the pair's force jumps at the contact point, where a pair held
    by its bridge sits;
  - mikami_overlap ramp (the no-overlap reading made continuous): the contact force f(0)
    falling linearly to zero at the overlap depth D = f(0)/(n k_n) (n = 1: the overlap at
    which the spring alone carries it; readings ramp, ramp10, ramp20); the pair rests at
    f(0) D/(k_n D + f(0)) = f(0)/((n + 1) k_n), its contact 11 k_n stiff for n = 10.
For DEM dt 1e-5, 5e-6, 2e-6 and 1e-6 s and k_n 640 and 800 N/m: the share of steps with the
surfaces apart, the contact's breaks per ms, the pair's rms relative normal velocity and the
gap's range. LIGGGHTS' tangential history model zeroes a pair's friction spring whenever
the surfaces separate (its surfacesClose), so each break starts the pair's friction over.

Writes tests/benchmarks/results/bridge-chatter.csv and bridge-chatter.png.
"""
import argparse
import csv
import math
import os
import sys

ROOT = os.environ.get("CFDDEM_ROOT") or os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))
sys.path.insert(0, os.path.join(ROOT, "tests", "plugin"))
import liggghts_run as L       # noqa: E402
import mikami_reference as M   # noqa: E402

R = L.R
T = 0.02                # [s]
D0 = 5e-7               # [m] the start's overlap
SPRINGS = ((640.0, 2096.3), (800.0, 2343.7))    # k_n [N/m], gamma_n as the cases' run-parameters (e = 0.9)
STEPS = (1e-5, 5e-6, 2e-6, 1e-6)
READINGS = ("none", "hold", "ramp", "ramp10", "ramp20")
F0 = M.force(0.0, 1e-3 * M.sphere_volume(R), R)   # [N] the pair's capillary force at contact, eq. (14)


def ramp_n(overlap):
    """n of a ramp reading ('ramp': 1, 'ramp10': 10), None for hold and none"""
    return int(overlap[4:] or 1) if overlap.startswith("ramp") else None


def keywords(overlap, kn):
    """the reading's keywords; the ramp's depth f(0)/(n k_n)"""
    if ramp_n(overlap):
        return "mikami_overlap ramp mikami_overlap_depth %.6g" % (F0 / (ramp_n(overlap) * kn))
    return "mikami_overlap %s" % overlap


def rest_overlap(overlap, kn):
    """[m] where the spring balances the capillary force (none: no such overlap)"""
    if ramp_n(overlap):
        return F0 / ((ramp_n(overlap) + 1) * kn)
    return F0 / kn if overlap == "hold" else float("nan")


def pair_run(dt, kn, gn, overlap, name):
    """the thermo rows of one run (every step)"""
    # the cases' spring and their normal and tangential damping
    lines = L.header(ntypes=1, phi=(1e-3,), keywords=keywords(overlap, kn), dt=dt,
                     friction=0.3, restitution=0.9, kn=kn, damping=gn)
    lines += L.atoms([(-(R - D0 / 2), 0, 0), (R - D0 / 2, 0, 0)])
    lines += ["fix integ all nve/sphere"]
    lines += L.monitor(2, every=1)
    lines += ["run %d" % int(round(T / dt))]
    runs, _ = L.run(lines, name)
    return runs[-1]


def measure(dt, kn, gn, overlap):
    rows = pair_run(dt, kn, gn, overlap, "chatter")
    gap = [r["x2"] - r["x1"] - 2 * R for r in rows]
    vn = [r["vx2"] - r["vx1"] for r in rows]
    half, vh = gap[len(gap) // 2:], vn[len(vn) // 2:]
    breaks = sum(1 for a, b in zip(half, half[1:]) if a <= 0.0 < b)
    return dict(reading=overlap, normal_stiffness=kn, dem_dt=dt,
                apart_share=sum(1 for g in half if g > 0.0) / len(half),
                breaks_per_ms=breaks / (0.5 * T * 1e3),
                rms_normal_velocity_mm_s=1e3 * math.sqrt(sum(v * v for v in vh) / len(vh)),
                gap_min_nm=1e9 * min(half), gap_max_nm=1e9 * max(half),
                rest_gap_expected_nm=-1e9 * rest_overlap(overlap, kn),
                bridges_at_end=int(rows[-1]["nb"]) // 2)


def plot(rows, path):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, axes = plt.subplots(1, 3, figsize=(14, 4.2), dpi=110)
    for reading, ls in zip(READINGS, ("-", "--", ":", "-.", (0, (1, 3)))):
        for (kn, _), c in zip(SPRINGS, ("C0", "C1")):
            sel = [r for r in rows if r["reading"] == reading and r["normal_stiffness"] == kn]
            dts = [r["dem_dt"] for r in sel]
            lab = "%s, k_n %g N/m" % (("no force at overlap" if reading == "none" else "force held at overlap" if reading == "hold"
                                     else "force ramped to zero at overlap f(0)/(%d k_n)" % ramp_n(reading)), kn)
            axes[0].plot(dts, [max(r["rms_normal_velocity_mm_s"], 1e-6) for r in sel], linestyle=ls, color=c, marker="o", label=lab)
            axes[1].plot(dts, [r["breaks_per_ms"] for r in sel], linestyle=ls, color=c, marker="o", label=lab)
            axes[2].plot(dts, [r["apart_share"] for r in sel], linestyle=ls, color=c, marker="o", label=lab)
    for ax, lab in zip(axes, ("rms relative normal velocity [mm/s]", "contact breaks per ms",
                              "share of steps with the surfaces apart")):
        ax.set_xscale("log")
        ax.set_xlabel("DEM dt [s]")
        ax.set_ylabel(lab)
        ax.grid(alpha=0.3, which="both")
    axes[0].set_yscale("log")
    axes[1].legend(fontsize=7)
    fig.suptitle("a bridged pair at rest (phi 1e-3, R 0.5 mm, no gravity): the second 10 ms of 20 ms", fontsize=10)
    fig.tight_layout(rect=(0, 0, 1, 0.94))
    fig.savefig(path)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--out", default=os.path.join(ROOT, "tests", "benchmarks", "results"))
    a = ap.parse_args()
    if not os.path.exists(L.LAUNCHER):
        raise SystemExit(f"bridge_chatter: no {L.LAUNCHER} (set CFDDEM_BUILD, or run ./cfddem bench bridge-chatter)")
    work = os.path.join(os.environ.get("CFDDEM_BUILD", os.path.join(ROOT, "build")), "bridge-chatter")
    os.makedirs(work, exist_ok=True)
    L.WORK = work
    rows = []
    for overlap in READINGS:
        for kn, gn in SPRINGS:
            for dt in STEPS:
                rows.append(measure(dt, kn, gn, overlap))
                r = rows[-1]
                print("%-4s k_n %3g dt %g: apart %.3f, breaks %.1f/ms, rms v %.3g mm/s, gap %.3g..%.3g nm, bridges %d"
                      % (overlap, kn, dt, r["apart_share"], r["breaks_per_ms"], r["rms_normal_velocity_mm_s"],
                         r["gap_min_nm"], r["gap_max_nm"], r["bridges_at_end"]), flush=True)
    os.makedirs(a.out, exist_ok=True)
    path = os.path.join(a.out, "bridge-chatter.csv")
    with open(path, "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=list(rows[0]))
        w.writeheader()
        for r in rows:
            w.writerow({k: ("%.4g" % v if isinstance(v, float) else v) for k, v in r.items()})
    plot(rows, os.path.join(a.out, "bridge-chatter.png"))
    print("wrote " + path + " and bridge-chatter.png")
    return 0


if __name__ == "__main__":
    sys.exit(main())
