#!/usr/bin/python3
"""Scaling benchmark of the particle exchange (not a test): per-rank figures of
`exchange manyToMany` and `exchange allreduce` at np 1, 2, 4, 8.

The bed: a wider and deeper version of the paper's 64 x 8 x 800 mm bed of 1 mm spheres
(2500 kg/m3): 128 x 16 mm, 116,160 spheres inserted as a simple cubic lattice (1.05 mm
spacing, 64 layers: a 67 mm bed) at the bottom of a 400 mm column, 4 mm cells (32 x 4 x
100), gas at 0.5 m/s, the paper's contact model and walls, DEM dt 1e-6 s,
couplingInterval 10, 4 couplings (plus the start-up exchange).  Only the coupling is
measured, so the bed need not have settled: a few couplings after insertion.

Layouts (the DEM always `processors P 1 1`, slabs across the 128 mm width):
  aligned  CFD simple (P 1 1): the same slabs
  crossed  CFD simple (P/2 2 1) (np 2: (1 2 1)): sub-domains that do not line up
  tall     CFD simple (1 1 P): the tall column cut in height - the bed sits in the lowest
           sub-domain(s), the pitfall docs/scaling.md warns about
Per rank and coupling (postProcessing/exchange.json of each run): particles received,
located (owned), weighed, bytes sent and received, the exchange's memory, the times of
exchange, locate, voidage and force.  On a machine of 2 cores np 4 and np 8 are
oversubscribed: counts and bytes are exact, times only indicative.

Writes tests/benchmarks/results/scaling.json and scaling.png.
usage: scaling_bench.py [nps (default 1,2,4,8) | --plot (only redraw from scaling.json)]
    (a subset of ranks replaces only those ranks' runs of the existing scaling.json; the
    others are kept, with their date)
    (env CFDDEM_BUILD)"""
import argparse
import json
import os
import shutil
import sys
import time

root = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))
sys.path.insert(0, os.path.join(root, "tools"))
from cfddem.case import casekit as ck

build = os.environ.get("CFDDEM_BUILD", os.path.join(root, "build"))
ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
ap.add_argument("nps", nargs="?", type=lambda v: [int(p) for p in v.split(",")], default=[1, 2, 4, 8],
                help="ranks, comma-separated (default 1,2,4,8)")
ap.add_argument("--plot", action="store_true", help="only redraw the figure from results/scaling.json")
args = ap.parse_args()
plot_only = args.plot
nps = [] if plot_only else args.nps
work = os.path.join(build, "bench-scaling")
if not plot_only:
    shutil.rmtree(work, ignore_errors=True)
    os.makedirs(work)
env = dict(os.environ, PATH=f"{build}/bin:" + os.environ["PATH"])

Lx, Ly, Lz, cell = 0.128, 0.016, 0.400, 0.004
d, spacing, layers = 0.001, 0.00105, 64
dt, interval, couplings = 1e-6, 10, 4
materials = open(os.path.join(root, "cases/common/DEM/materials.liggghts")).read()
contact = open(os.path.join(root, "cases/common/DEM/contact.liggghts")).read() \
    .replace("${Lx}", repr(Lx)).replace("${Ly}", repr(Ly))


def layouts(P):
    if P == 1:
        return {"serial": None}
    return {"aligned": f"({P} 1 1)",
            "crossed": f"({P // 2} 2 1)" if P > 2 else "(1 2 1)",
            "tall": f"(1 1 {P})"}


def run(P, layout, grid, exchange):
    case = f"{work}/np{P}-{layout}-{exchange}"
    ck.box_case(case, (0, 0, 0), (Lx, Ly, Lz), (round(Lx / cell), round(Ly / cell), round(Lz / cell)),
                U_in=(0, 0, 0.5), deltaT=dt * interval, endTime=couplings * dt * interval,
                coupling=dict(demScript="in.liggghts", couplingInterval=interval, voidage="centre",
                              modelType="B", exchange=exchange))
    top = layers * spacing
    dem = f"""units si
atom_style granular
atom_modify map array
boundary f f f
newton off
communicate single vel yes
processors {P} 1 1
region domain block 0 {Lx} 0 {Ly} 0 {Lz} units box
create_box 2 domain
neighbor 0.0002 bin
neigh_modify delay 0
{materials}
{contact}
timestep {dt}
fix gravi all gravity 9.81 vector 0.0 0.0 -1.0
fix integr all nve/sphere
lattice custom {spacing} a1 1 0 0 a2 0 1 0 a3 0 0 1 basis 0 0 0 origin 0.5 0.5 0.5
region bed block {d / 2 - 1e-9} {Lx - d / 2} {d / 2 - 1e-9} {Ly - d / 2} 0 {top} units box
create_atoms 1 region bed units box
set group all diameter {d} density 2500
fix cfd all couple/cfd couple_every {interval} mpi
fix cfd2 all couple/cfd/force
"""
    ck.write(f"{case}/in.liggghts", dem)
    ck.run(["blockMesh"], case, "log.blockMesh", env=env)
    cmd = ["cfdDemFoam"]
    if P > 1:
        ck.foam(f"{case}/system/decomposeParDict", "dictionary",
                f"numberOfSubdomains {P};\nmethod simple;\ncoeffs {{ n {grid}; }}\n")
        ck.run(["decomposePar", "-force"], case, "log.decomposePar", env=env)
        cmd = ["nice", "mpirun", "-np", str(P), "--oversubscribe"] + cmd + ["-parallel"]
    t0 = time.time()
    ck.run(cmd, case, "log.cfdDemFoam", env=env)
    wall = time.time() - t0
    r = json.load(open(f"{case}/postProcessing/exchange.json"))
    r["wall_seconds"] = wall
    r["layout"] = layout
    r["cfd_grid"] = grid
    r["dem_grid"] = f"{P} 1 1"
    if not os.environ.get("CFDDEM_KEEP"): shutil.rmtree(case, ignore_errors=True)      # 100k particles x P ranks: keep only the figures
    return r


def stats(v):
    return {"min": min(v), "mean": sum(v) / len(v), "max": max(v)}


runs = []
for P in nps:
    for layout, grid in layouts(P).items():
        for exchange in ("manyToMany", "allreduce"):
            r = run(P, layout, grid, exchange)
            pr = r["perRank"]
            s = {k: stats(v) for k, v in pr.items()}
            t = [a + b + c + e for a, b, c, e in zip(pr["exchangeTime"], pr["locateTime"],
                                                      pr["voidageTime"], pr["forceTime"])]
            s["couplingTime"] = stats(t)
            entry = {"np": P, "layout": layout, "exchange": exchange, "cfd_grid": grid,
                     "dem_grid": r["dem_grid"], "particles": r["particles"], "couplings": r["couplings"],
                     "wall_seconds": r["wall_seconds"], "N_over_P": r["particles"] / P,
                     "received_max_over_N_over_P": s["received"]["max"] / (r["particles"] / P),
                     "perRank": pr, "summary": s}
            runs.append(entry)
            print(f"np {P} {layout:8s} {exchange:10s}: received per rank {s['received']['min']:.0f} / "
                  f"{s['received']['mean']:.0f} / {s['received']['max']:.0f} (N/P {r['particles'] / P:.0f}, "
                  f"max/(N/P) {entry['received_max_over_N_over_P']:.3f}), bytes sent max "
                  f"{s['bytesSent']['max']:.3g}, memory max {s['memoryBytes']['max']:.3g} B, "
                  f"exchange+locate+voidage+force max {1e3 * s['couplingTime']['max']:.2f} ms; "
                  f"wall {r['wall_seconds']:.1f} s", flush=True)

out = os.path.join(root, "tests/benchmarks/results/scaling.json")
kept_from = None
if plot_only:
    summary = json.load(open(out))
    runs = summary["runs"]
elif os.path.exists(out):
    # a subset of ranks: the other ranks' runs of the last invocation stay (the figure needs them)
    earlier = json.load(open(out))
    kept = [r for r in earlier.get("runs", []) if r["np"] not in nps]
    new = {(r["particles"], r["couplings"]) for r in runs}
    other = {(r["particles"], r["couplings"]) for r in kept} - new
    if kept and other:
        sys.exit(f"scaling_bench: the runs kept from {out} are of another bed or length (particles, couplings "
                 f"{sorted(other)} against {sorted(new)}): run every rank count (default 1,2,4,8); nothing written")
    if kept:
        kept_from = {"np": sorted(set(r["np"] for r in kept)), "date": earlier.get("date")}
        print(f"kept the runs at np {', '.join(map(str, kept_from['np']))} of {out} ({kept_from['date']})")
        runs = sorted(kept + runs, key=lambda r: r["np"])
N = runs[0]["particles"]
summary = summary if plot_only else {
    "benchmark": "scaling of the particle exchange: a 128 x 16 mm bed of 1 mm spheres (a wider, deeper paper bed), "
                 f"{N} particles in a 400 mm column, 4 mm cells, couplingInterval {interval}, {couplings} couplings "
                 "+ the start-up exchange, voidage centre, model B, guard on (halo 2 r_max = 1 mm)",
    "machine": "2 cores shared with other jobs; np 4 and np 8 oversubscribed: counts, bytes and memory exact, "
               "times indicative only",
    "per_coupling": "received/located/weighed particles, bytes sent/received (to and from other ranks; allreduce: "
                    "the payload each rank reduces), memory the largest over the run, times [s] per coupling",
    "particles": N,
    "date": time.strftime("%Y-%m-%d %H:%M"),
    **({"kept_from_earlier": kept_from} if kept_from else {}),
    "runs": runs,
}
if not plot_only:
    json.dump(summary, open(out, "w"), indent=1)
    print("wrote", out)

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt
fig, axes = plt.subplots(2, 2, figsize=(10, 7.5))
panels = [("received", "particles received per rank", "particles"),
          ("bytesSent", "bytes sent per rank and coupling", "bytes"),
          ("memoryBytes", "exchange memory per rank", "bytes"),
          ("couplingTime", "exchange+locate+voidage+force per coupling", "time [s]")]
style = {"manyToMany": "-", "allreduce": "--"}
colour = {"serial": "k", "aligned": "C0", "crossed": "C1", "tall": "C2"}
for ax, (key, title, unit) in zip(axes.flat, panels):
    for exchange in ("manyToMany", "allreduce"):
        for layout in ("aligned", "crossed", "tall"):
            pts = sorted((r["np"], r["summary"][key]["max"], r["summary"][key]["mean"]) for r in runs
                         if r["exchange"] == exchange and (r["layout"] == layout or r["np"] == 1)
                         and not (key.startswith("bytes") and r["np"] == 1))    # serial: no traffic
            if len(pts) < 2 or (exchange == "allreduce" and layout != "aligned"):
                continue        # allreduce: the same N-proportional figures in every layout
            ax.plot([p[0] for p in pts], [max(p[1], 1e-12) for p in pts], style[exchange], marker="o",
                    color=colour[layout] if exchange == "manyToMany" else "C7", lw=2 if exchange == "allreduce" else 1.2,
                    label=f"{exchange} {layout} (max)" if exchange == "manyToMany" else "allreduce, any layout (max)")
            if layout == "aligned":
                ax.plot([p[0] for p in pts], [max(p[2], 1e-12) for p in pts], style[exchange], marker="x",
                        color="C3" if exchange == "manyToMany" else "C4", alpha=0.6, label=f"{exchange} {layout} (mean)")
    if key == "received":
        P = sorted(set(r["np"] for r in runs))
        ax.plot(P, [N / p for p in P], ":", color="grey", label="N/P")
        ax.plot(P, [1.3 * N / p for p in P], ":", color="red", label="1.3 N/P")
    ax.set_xscale("log", base=2)
    ax.set_yscale("log")
    ax.set_xlabel("ranks P")
    ax.set_ylabel(unit)
    ax.set_title(title, fontsize=9)
    ax.grid(alpha=0.3)
axes.flat[0].legend(fontsize=6)
fig.suptitle(f"particle exchange, {N} particles (2 shared cores: times indicative)", fontsize=10)
fig.tight_layout()
fig.savefig(out.replace(".json", ".png"), dpi=100)
print("wrote", out.replace(".json", ".png"))
