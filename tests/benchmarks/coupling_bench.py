#!/usr/bin/python3
"""Coupling benchmark (not a test): the paper's dry bed (settled, then gas at 1.6 m/s), 25,000 spheres, 16 x 2 x 200
cells (cases/templates/bed-64x8x800), a fixed number of DEM steps coupled
(cfdDemFoam + couplingModel liggghts, couplingInterval 100) against LIGGGHTS alone
on the same particles (the same restart) in the same invocation.
Writes tests/benchmarks/results/coupling.json and coupling.png.

The machine is shared: each run is repeated (default 3) and the best kept.  The
primary figure is CPU time (user + sys of the run's processes, all ranks, from
getrusage) of the stepping alone: the CPU of a run of `steps` DEM steps minus that
of a run of one coupling interval (start-up: mesh, restart, LIGGGHTS set-up),
for both codes alike.  Wall-clock ratios (LIGGGHTS' loop time against the coupled
run's own timer) are reported beside it.
At np 2 the coupled run is measured with both exchanges (couplingProperties `exchange
manyToMany`, the default, and `exchange allreduce`, the old one) in the same invocation,
each against the same LIGGGHTS-alone runs.
usage: coupling_bench.py [steps [repeats [nps]]]   (default 5000 DEM steps, 3, nps 1,2;
    nps is 1, 2 or 1,2: the np 2 run's DEM grid is 2 1 1 (more ranks: ./cfddem bench
    scaling); with one of them alone the other's entries of the existing
    results/coupling.json are kept)
    (env CFDDEM_BUILD)"""
import argparse
import json
import os
import re
import shutil
import subprocess
import sys
import time
import resource

root = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))
sys.path.insert(0, os.path.join(root, "tools"))
from cfddem.case import casekit as ck

build = os.environ.get("CFDDEM_BUILD", os.path.join(root, "build"))
ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
ap.add_argument("steps", nargs="?", type=int, default=5000, help="DEM steps coupled (default 5000)")
ap.add_argument("repeats", nargs="?", type=int, default=3, help="repeats, the best kept (default 3)")
ap.add_argument("nps", nargs="?", type=lambda v: [int(p) for p in v.split(",")], default=[1, 2],
                help="ranks: 1, 2 or 1,2 (default 1,2)")
args = ap.parse_args()
steps, repeats, nps = args.steps, args.repeats, args.nps
if steps % 100 or steps <= 100:
    # the CPU time covers the steps after the first coupling interval (100 DEM steps)
    ap.error(f"steps {steps}: a multiple of the coupling interval, 100, above it (default 5000)")
if not nps or not set(nps) <= {1, 2} or len(set(nps)) != len(nps):
    ap.error(f"nps {','.join(map(str, nps))}: 1, 2 or 1,2 (the np 2 run splits the DEM 2 1 1; "
             "more ranks: ./cfddem bench scaling)")
out = os.path.join(root, "tests/benchmarks/results/coupling.json")
kept = [k for k, n in (("np1", 1), ("np2", 2), ("np2_allreduce", 2)) if n not in nps]
if kept:
    # the runs not made now are kept from the last full run: it must have them
    try:
        earlier_doc = json.load(open(out))
        earlier = earlier_doc["runs"]
        results = {k: earlier[k] for k in kept}
    except (OSError, ValueError, KeyError) as e:
        ap.error(f"nps {','.join(map(str, nps))} keeps {', '.join(kept)} of {out}, which cannot be read "
                 f"({e.__class__.__name__}: {e}): run with nps 1,2")
    # kept runs must be of the same steps and repeats as the new ones
    for k in kept:
        was = (results[k].get("dem_steps"), results[k].get("repeats"))
        if was != (steps, repeats):
            ap.error(f"nps {','.join(map(str, nps))} keeps {k} of {out}, measured with steps, repeats {was}, "
                     f"not {steps}, {repeats}: give those, or run with nps 1,2")
    kept_from = {"runs": kept, "date": earlier_doc.get("kept_from_earlier", {}).get("date") or earlier_doc.get("date")}
else:
    results = {}
    kept_from = None
interval, dt, N = 100, 1e-6, 25000
work = os.path.join(build, "bench-coupling")
shutil.rmtree(work, ignore_errors=True)
os.makedirs(work)
env = dict(os.environ, PATH=f"{build}/bin:" + os.environ["PATH"])
lmp = os.path.join(build, "bin", "liggghts-mikami")
if not os.path.exists(lmp):
    lmp = "liggghts"

# --- the particles: the paper's settled bed (cases/common/settled/, made by the paper
# cases' Allrun or here with the same script, from cases/fluidized-bed-dry/caseParameters), so both codes step a bed in its real state
# (a packed bed that starts to fluidize), not a falling dilute cloud
common = """units si
atom_style granular
atom_modify map array
boundary f f f
newton off
communicate single vel yes
processors {procs}
"""
materials = open(os.path.join(root, "cases/common/DEM/materials.liggghts")).read()
contact = open(os.path.join(root, "cases/common/DEM/contact.liggghts")).read().replace("${Lx}", "0.064").replace("${Ly}", "0.008")
settled = subprocess.run(["bash", "-c", f". {root}/etc/cfddem.sh; . {root}/cases/common/bedcase.sh; "
                          f". {root}/cases/common/paperbed.sh; bed_params {root}/cases/fluidized-bed-dry >&2; "
                          f"d=$(bed_settle_dir); bed_settle \"$d\" >&2; echo $d"],
                         stdout=subprocess.PIPE, check=True, text=True).stdout.split()[-1]
shutil.copy(os.path.join(settled, "settled.restart"), os.path.join(work, "bed.restart"))


def cpu_run(cmd, cwd, log):
    """Run cmd; return (output, CPU seconds of it and its children)."""
    r0 = resource.getrusage(resource.RUSAGE_CHILDREN)
    _, out = ck.run(cmd, cwd, log, env=env)
    r1 = resource.getrusage(resource.RUSAGE_CHILDREN)
    return out, (r1.ru_utime - r0.ru_utime) + (r1.ru_stime - r0.ru_stime)


def dem_script(procs, coupled, nsteps=None):
    nsteps = steps if nsteps is None else nsteps
    s = common.format(procs=procs)
    s += f"""read_restart bed.restart
neighbor 0.0002 bin
neigh_modify delay 0
{materials}
{contact}
timestep {dt}
fix gravi all gravity 9.81 vector 0.0 0.0 -1.0
fix integr all nve/sphere
thermo 1000
"""
    if coupled:
        s += f"fix cfd all couple/cfd couple_every {interval} mpi\nfix cfd2 all couple/cfd/force\n"
    else:
        s += f"run {nsteps}\n"
    return s


timer = re.compile(r"cfdDem timing \[s\]: total (\S+) dem (\S+) exchange (\S+) locate (\S+) voidage (\S+) "
                   r"force (\S+) cfd (\S+) couplings (\d+) particles (\d+) demSteps (\d+)")
for np_ in nps:
    procs = "* 1 *" if np_ == 1 else "2 1 1"   # np 2: the DEM split across the 64 mm width (z would leave the bed on one rank)
    mpi = [] if np_ == 1 else ["mpirun", "-np", "2", "--oversubscribe"]
    # coupled case (the template, run for `steps` or for one interval)
    case = f"{work}/coupled-np{np_}"
    shutil.copytree(os.path.join(root, "cases/templates/bed-64x8x800"), case)
    exchanges = ["manyToMany", "allreduce"] if np_ > 1 else ["manyToMany"]
    ck.coupling_properties(case, demScript="../in.coupled", couplingInterval=interval,
                           voidage="centre", modelType="B")
    cp0 = open(f"{case}/constant/couplingProperties").read()
    ck.write(f"{work}/in.coupled", dem_script(procs, True).replace("read_restart bed.restart", "read_restart ../bed.restart"))
    ck.run(["blockMesh"], case, "log.blockMesh", env=env)
    cmd = ["cfdDemFoam"]
    if np_ > 1:
        ck.run(["decomposePar", "-force"], case, "log.decomposePar", env=env)
        cmd = mpi + cmd + ["-parallel"]
    cd0 = open(f"{case}/system/controlDict").read()

    def coupled(n, exchange):
        open(f"{case}/constant/couplingProperties", "w").write(cp0.replace("modelType B;", f"modelType B;\nexchange {exchange};"))
        # every run from time 0: no time folders of the previous run
        for d in [case] + [f"{case}/{p}" for p in os.listdir(case) if p.startswith("processor")]:
            for t in os.listdir(d):
                if re.fullmatch(r"[0-9.eE+-]+", t) and t != "0":
                    shutil.rmtree(f"{d}/{t}")
        cd = re.sub(r"startFrom\s+[^;]+;", "startFrom startTime;", cd0)
        cd = re.sub(r"endTime\s+[^;]+;", f"endTime {n * dt};", cd)
        cd = re.sub(r"writeInterval\s+[^;]+;", f"writeInterval {n * dt};", cd)
        open(f"{case}/system/controlDict", "w").write(cd)
        out, cpu = cpu_run(cmd, case, "log.cfdDemFoam")
        return timer.search(out), cpu

    def alone(n):
        ck.write(f"{work}/in.alone", dem_script(procs, False, n))
        out, cpu = cpu_run(mpi + [lmp, "-in", "in.alone"], work, f"log.alone.np{np_}")
        return float(re.findall(r"Loop time of ([0-9.eE+-]+)", out)[-1]), cpu

    best = {e: {} for e in exchanges}
    split, nsteps, npart = {}, {}, {}
    for rep in range(repeats):
        t_alone, c_alone = alone(steps)
        _, c_alone0 = alone(interval)
        for e in exchanges:
            m, c_cpl = coupled(steps, e)
            _, c_cpl0 = coupled(interval, e)
            tot = float(m.group(1))
            cand = {"alone_wall": t_alone, "alone_cpu": c_alone - c_alone0,
                    "coupled_wall": tot, "coupled_cpu": c_cpl - c_cpl0}
            print(f"np {np_} {e} repeat {rep + 1}: " + ", ".join(f"{k} {v:.3f} s" for k, v in cand.items()), flush=True)
            for k, v in cand.items():
                best[e][k] = min(best[e].get(k, 1e300), v)
            if tot == best[e]["coupled_wall"]:
                split[e] = dict(zip(("dem", "exchange", "locate", "voidage", "force", "cfd"),
                                    (float(m.group(i)) for i in range(2, 8))))
                nsteps[e], npart[e] = int(m.group(10)), int(m.group(9))
    nst = steps - interval          # the steps the CPU differences cover
    for e in exchanges:
        b = best[e]
        # LIGGGHTS alone: the best over all repeats (shared by both exchanges)
        b["alone_wall"] = min(best[x]["alone_wall"] for x in exchanges)
        b["alone_cpu"] = min(best[x]["alone_cpu"] for x in exchanges)
        r = {
            "exchange": e,
            "particles": npart[e], "dem_steps": nsteps[e], "coupling_interval": interval, "repeats": repeats,
            "dem_alone_wall_seconds": b["alone_wall"], "coupled_wall_seconds": b["coupled_wall"],
            "dem_alone_cpu_seconds": b["alone_cpu"], "coupled_cpu_seconds": b["coupled_cpu"],
            "cpu_seconds_cover_steps": nst,
            "dem_alone_particle_steps_per_s": npart[e] * steps / b["alone_wall"],
            "coupled_particle_steps_per_s": npart[e] * nsteps[e] / b["coupled_wall"],
            "dem_alone_particle_steps_per_cpu_s": npart[e] * nst / b["alone_cpu"],
            "coupled_particle_steps_per_cpu_s": npart[e] * nst / b["coupled_cpu"],
            "split_seconds": split[e],
        }
        r["coupled_over_dem_cpu"] = r["coupled_particle_steps_per_cpu_s"] / r["dem_alone_particle_steps_per_cpu_s"]
        r["coupled_over_dem_wall"] = r["coupled_particle_steps_per_s"] / r["dem_alone_particle_steps_per_s"]
        results[f"np{np_}" + ("" if e == "manyToMany" else "_allreduce")] = r
        print(f"np {np_} {e}: LIGGGHTS alone {r['dem_alone_particle_steps_per_cpu_s']:.3g} p-steps/CPU-s, coupled "
              f"{r['coupled_particle_steps_per_cpu_s']:.3g}: ratio (CPU) {r['coupled_over_dem_cpu']:.3f}, "
              f"(wall) {r['coupled_over_dem_wall']:.3f}; split of the best coupled run {split[e]}", flush=True)

summary = {
    "benchmark": "coupling: paper's dry bed (settled 0.5 s, gas 1.6 m/s from rest), 25000 spheres, 16x2x200 cells, couplingInterval 100",
    "measure": "coupled_over_dem*: particle-steps per CPU second (user+sys, all ranks) of the stepping, "
               "best of the repeats; *_wall: the same from wall-clock loop times",
    "coupled_over_dem": results["np1"]["coupled_over_dem_cpu"],
    "coupled_over_dem_np2": results["np2"]["coupled_over_dem_cpu"],
    "coupled_over_dem_wall": results["np1"]["coupled_over_dem_wall"],
    "coupled_over_dem_np2_wall": results["np2"]["coupled_over_dem_wall"],
    "coupled_over_dem_np2_allreduce": results["np2_allreduce"]["coupled_over_dem_cpu"],
    "coupled_over_dem_np2_allreduce_wall": results["np2_allreduce"]["coupled_over_dem_wall"],
    "exchange": "np1 and np2: manyToMany (the default); np2_allreduce: the old exchange, same invocation",
    "target": 0.70,
    "date": time.strftime("%Y-%m-%d %H:%M"),
    **({"kept_from_earlier": kept_from} if kept_from else {}),
    "runs": results,
}
json.dump(summary, open(out, "w"), indent=2)
print("wrote", out)
try:
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(1, 2, figsize=(9, 3.5))
    labels = ["np1", "np2", "np2_allreduce"]
    xs = list(range(len(labels)))
    ax[0].bar(xs, [results[k]["dem_alone_particle_steps_per_cpu_s"] for k in labels], 0.35, label="LIGGGHTS alone")
    ax[0].bar([x + 0.35 for x in xs], [results[k]["coupled_particle_steps_per_cpu_s"] for k in labels], 0.35, label="coupled")
    for x, k in zip([x + 0.35 for x in xs], labels):
        ax[0].text(x, results[k]["coupled_particle_steps_per_cpu_s"], f"{results[k]['coupled_over_dem_cpu']:.2f}",
                   ha="center", va="bottom", fontsize=8)
    ax[0].set_xticks([x + 0.17 for x in xs]); ax[0].set_xticklabels(labels, fontsize=7); ax[0].set_ylabel("particle-steps / CPU s (all ranks)")
    ax[0].axhline(0, color="k", lw=0.5); ax[0].legend(fontsize=7)
    bottom = [0] * len(labels)
    for part in ("dem", "exchange", "locate", "voidage", "force", "cfd"):
        v = [results[k]["split_seconds"][part] for k in labels]
        ax[1].bar(xs, v, bottom=bottom, label=part)
        bottom = [a + b for a, b in zip(bottom, v)]
    ax[1].set_xticks(xs); ax[1].set_xticklabels(labels, fontsize=7); ax[1].set_ylabel("coupled run, wall s (best)"); ax[1].legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(out.replace(".json", ".png"), dpi=100)
except Exception as e:
    print("no plot:", e)
