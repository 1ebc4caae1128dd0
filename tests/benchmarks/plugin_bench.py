#!/usr/bin/python3
"""Benchmark (not a test): cost of cohesion mikami on the paper's settled bed.

25,000 spheres (d = 1 mm, 2500 kg/m3) settled in the paper's 64 x 8 mm base,
linear spring k = 800 N/m (model hooke/stiffness, restitution 0.9, friction
0.3), dt = 1e-6 s, five primitive walls.  One LIGGGHTS run reads the settled
bed and runs the same number of steps with
    cohesion off                      (the baseline),
    cohesion mikami                   (this plugin, liquidContent 1e-3),
    cohesion easo/capillary/viscous   (LIGGGHTS' stock capillary model),
the cycle repeated REPEATS times; the best loop time of each model counts.
Writes tests/benchmarks/results/plugin.json (particle-steps per second, the
ratios mikami_over_dry = time(mikami)/time(dry) and mikami_over_easo) and
plugin.png.  The settled bed is made once and kept in the work folder.

usage: plugin_bench.py [--steps N] [--repeats N]
  env CFDDEM_BUILD (default <repo>/build), CFDDEM_BENCH_WORK (default <build>/benchmarks/plugin)
"""
import argparse
import json
import os
import platform
import re
import statistics
import subprocess
import sys
import time

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
BUILD = os.environ.get("CFDDEM_BUILD", os.path.join(ROOT, "build"))
WORK = os.environ.get("CFDDEM_BENCH_WORK", os.path.join(BUILD, "benchmarks", "plugin"))
LAUNCHER = os.path.join(BUILD, "bin", "liggghts-mikami")
RESULTS = os.path.join(ROOT, "tests", "benchmarks", "results")

N_PARTICLES = 25000
KN, DT = 800.0, 1e-6
GAMMAN = 2344.0        # 1/s: restitution 0.9 for k = 800 N/m, m_eff = m/2 (hooke/stiffness, relative damping)

COMMON = """atom_style sphere
atom_modify map array
boundary f f f
newton off
communicate single vel yes
units si
processors 1 1 1
"""

PROPERTIES = """neighbor 0.0002 bin
neigh_modify delay 0
fix m1 all property/global kn peratomtypepair 1 {kn}
fix m2 all property/global kt peratomtypepair 1 {kt}
fix m3 all property/global gamman peratomtypepair 1 {gn}
fix m4 all property/global gammat peratomtypepair 1 {gn}
fix m5 all property/global coefficientFriction peratomtypepair 1 0.3
fix m6 all property/global surfaceTension scalar 0.073
fix m7 all property/global contactAngle peratomtype 0.0
fix m8 all property/global liquidContent peratomtype 1e-3
fix m9 all property/global surfaceLiquidContentInitial scalar 0.0075
fix m10 all property/global fluidViscosity scalar 1e-3
fix m11 all property/global minSeparationDistanceRatio scalar 1.01
fix m12 all property/global maxSeparationDistanceRatio scalar 1.1
fix gravi all gravity 9.81 vector 0.0 0.0 -1.0
""".format(kn=KN, kt=KN * 2 / 7, gn=GAMMAN)

WALLS = """fix wx0 all wall/gran {m} primitive type 1 xplane 0.0
fix wx1 all wall/gran {m} primitive type 1 xplane 0.064
fix wy0 all wall/gran {m} primitive type 1 yplane 0.0
fix wy1 all wall/gran {m} primitive type 1 yplane 0.008
fix wz0 all wall/gran {m} primitive type 1 zplane 0.0
"""

# (name, pair models, wall models).  The stock easo model crashes on walls in
# LIGGGHTS 3.8 (its surfacesClose reads atom->v[j] with the wall's negative
# index), so its walls are dry; mikami runs with wet walls, as the cases do.
DRY = "model hooke/stiffness tangential history"
# mikami_dry_walls: wet pairs, dry walls (the walls' rupture distance sets the
# neighbour range of all pairs, see README).
REPORT_ONLY = False
MODELS = [("dry", DRY, DRY),
          ("mikami", DRY + " cohesion mikami", DRY + " cohesion mikami"),
          ("mikami_dry_walls", DRY + " cohesion mikami", DRY),
          ("easo", DRY + " cohesion easo/capillary/viscous", DRY)]


def run_liggghts(script, name):
    path = os.path.join(WORK, "in." + name)
    with open(path, "w") as f:
        f.write(script)
    log = os.path.join(WORK, "log." + name)
    p = subprocess.run([LAUNCHER, "-in", path, "-log", log, "-screen", os.path.join(WORK, "screen." + name)],
                       cwd=WORK, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, universal_newlines=True)
    text = open(log, errors="replace").read() if os.path.exists(log) else ""
    if p.returncode != 0:
        sys.stderr.write(text[-3000:] + p.stdout[-2000:])
        sys.exit("plugin_bench: %s failed (exit %d), see %s" % (name, p.returncode, log))
    return text


def settle():
    """loose simple-cubic packing, falls and settles under gravity (dt 5e-6 s, enough for k = 800 N/m)"""
    restart = os.path.join(WORK, "settled.restart")
    # 60 x 7 columns at 1.05 mm; 25,000 spheres take 60 layers
    script = COMMON + """region box block 0 0.064 0 0.008 0 0.1 units box
create_box 1 box
""" + PROPERTIES + """lattice sc 0.00105 origin 0.5 0.5 0.5
region bed block 0.0 0.063 0.0 0.00735 0.0 0.0735 units box
create_atoms 1 region bed
group extra id > {n}
delete_atoms group extra
set group all diameter 0.001 density 2500
displace_atoms all random 2e-5 2e-5 2e-5 4928461 units box
pair_style gran model hooke/stiffness tangential history
pair_coeff * *
""".format(n=N_PARTICLES) + WALLS.format(m="model hooke/stiffness tangential history") + """timestep 5e-6
fix integr all nve/sphere
compute ke all ke
thermo_style custom step atoms c_ke
thermo 2000
run 30000
write_restart {restart}
""".format(restart=restart)
    # a bed settled earlier is reused only if it was settled by this very script (the
    # particles, properties and walls of this version)
    import hashlib
    key = hashlib.md5(script.encode()).hexdigest()
    keyfile = restart + ".key"
    if os.path.exists(restart) and os.path.exists(keyfile) and open(keyfile).read().strip() == key:
        return restart
    for f in (restart, keyfile):
        if os.path.exists(f):
            os.remove(f)
    text = run_liggghts(script, "settle")
    atoms = re.findall(r"Created (\d+) atoms", text)
    print("settled bed: created %s atoms, kept %d" % (atoms[-1] if atoms else "?", N_PARTICLES))
    open(keyfile, "w").write(key + "\n")
    return restart


# CPU time (utime + stime of the LIGGGHTS process) around each run: on a shared
# machine the loop's wall time also measures the other jobs; its CPU time does not
CPU_SH = """#!/bin/sh
p=$PPID
while [ "$p" -gt 1 ]; do
  case $(cat /proc/$p/comm) in liggghts*) break;; esac
  p=$(awk '{print $4}' /proc/$p/stat)
done
awk -v l="$1" -v hz="$(getconf CLK_TCK)" '{print l, ($14 + $15)/hz}' /proc/$p/stat >> cpu_times.txt
"""


def benchmark(restart, steps, repeats):
    with open(os.path.join(WORK, "cpu.sh"), "w") as f:
        f.write(CPU_SH)
    script = COMMON + "read_restart %s\n" % restart + PROPERTIES + "timestep %g\nfix integr all nve/sphere\n" % DT
    script += "thermo_style custom step atoms\nthermo %d\n" % steps
    order = []
    for r in range(repeats):
        for name, pair, wall in MODELS:
            # the contact distance factor only grows within a LIGGGHTS run: reset it,
            # the models of the next run register theirs
            script += "neigh_modify contact_distance_factor 1.0\n"
            script += "pair_style gran %s\npair_coeff * *\n" % pair
            script += WALLS.format(m=wall)
            script += "shell sh cpu.sh %s_%d_start\nrun %d\nshell sh cpu.sh %s_%d_end\n" % (name, r, steps, name, r)
            script += "".join("unfix %s\n" % w for w in ("wx0", "wx1", "wy0", "wy1", "wz0"))
            order.append(name)
    if REPORT_ONLY:
        text = open(os.path.join(WORK, "log.bench"), errors="replace").read()
    else:
        if os.path.exists(os.path.join(WORK, "cpu_times.txt")):
            os.remove(os.path.join(WORK, "cpu_times.txt"))
        text = run_liggghts(script, "bench")
    loops = [(float(t), int(n), int(a)) for t, n, a in
             re.findall(r"Loop time of ([0-9.eE+-]+) on \d+ procs for (\d+) steps with (\d+) atoms", text)]
    if len(loops) != len(order):
        sys.exit("plugin_bench: expected %d runs in log.bench, found %d" % (len(order), len(loops)))
    wall, cpu = {}, {}
    for name, (t, n, a) in zip(order, loops):
        wall.setdefault(name, []).append(a * n / t)
    # the steps the log's runs made (--report-only re-reads a log of its own --steps)
    if any(n != loops[0][1] for _, n, _ in loops):
        sys.exit("plugin_bench: the runs in log.bench made different numbers of steps")
    steps = loops[0][1]
    stamps = {}
    for line in open(os.path.join(WORK, "cpu_times.txt")):
        label, secs = line.split()
        stamps[label] = float(secs)
    for r in range(repeats):
        for name, _, _ in MODELS:
            t = stamps["%s_%d_end" % (name, r)] - stamps["%s_%d_start" % (name, r)]
            cpu.setdefault(name, []).append(loops[0][2] * steps / t)
    whitelist = "not located in any whitelist" in text
    neighs = [float(n) for n in re.findall(r"Ave neighs/atom = ([0-9.eE+-]+)", text)]
    per_model = {}
    for name, nb in zip(order, neighs):
        per_model[name] = nb
    return ({k: max(v) for k, v in cpu.items()}, cpu, {k: max(v) for k, v in wall.items()}, wall,
            loops[0][2], whitelist, per_model)


def plot(rates, all_rates, path):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    names = ["dry", "mikami", "mikami_dry_walls", "easo"]
    fig, ax = plt.subplots(figsize=(5.5, 3.4))
    x = range(len(names))
    ax.bar(x, [rates[n] / 1e6 for n in names], color=["0.6", "tab:blue", "tab:cyan", "tab:orange"],
                  label="best repeat")
    for k, n in enumerate(names):
        ax.plot([k] * len(all_rates[n]), [v / 1e6 for v in all_rates[n]], "k.", ms=4,
                label="each repeat" if k == 0 else None)
        ax.text(k, rates[n] / 1e6, "cost %.2fx" % (rates["dry"] / rates[n]), ha="center", va="bottom", fontsize=8)
    ax.set_xticks(list(x))
    ax.set_xticklabels(["off", "mikami", "mikami,\ndry walls", "easo/capillary/\nviscous\n(dry walls)"])
    ax.set_ylabel("million particle-steps / CPU s")
    ax.set_xlabel("cohesion model")
    ax.set_title("25,000-sphere settled bed, k = 800 N/m, dt = 1e-6 s, 1 core", fontsize=9)
    ax.legend(fontsize=7, loc="upper right")
    fig.tight_layout()
    fig.savefig(path, dpi=120)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--steps", type=int, default=1000)
    ap.add_argument("--repeats", type=int, default=5)
    ap.add_argument("--report-only", action="store_true",
                    help="re-read the last run's log.bench and cpu_times.txt instead of running")
    args = ap.parse_args()
    global REPORT_ONLY
    REPORT_ONLY = args.report_only
    if not os.access(LAUNCHER, os.X_OK):
        sys.exit("plugin_bench: %s not found: build the target liggghts-mikami first" % LAUNCHER)
    os.makedirs(WORK, exist_ok=True)
    os.makedirs(RESULTS, exist_ok=True)
    t0 = time.time()
    restart = settle()
    rates, all_rates, wall, all_wall, natoms, unoptimized, neighs = benchmark(restart, args.steps, args.repeats)
    ratios = {"mikami_over_dry": [d / m for d, m in zip(all_rates["dry"], all_rates["mikami"])],
              "mikami_over_easo": [e / m for e, m in zip(all_rates["easo"], all_rates["mikami"])],
              "mikami_dry_walls_over_dry": [d / m for d, m in zip(all_rates["dry"], all_rates["mikami_dry_walls"])]}
    res = {
        "benchmark": "plugin_bench: cohesion mikami vs cohesion off vs easo/capillary/viscous",
        "particles": natoms, "steps_per_run": args.steps, "repeats": args.repeats, "dt_s": DT, "kn_N_per_m": KN,
        # per CPU second of the LIGGGHTS process (best of the repeats); the ratios use these
        "particle_steps_per_s": rates,
        "particle_steps_per_s_all_repeats": all_rates,
        # per wall second of the loop (LIGGGHTS' "Loop time"; shared machine: other jobs included)
        "particle_steps_per_wall_s": wall,
        "particle_steps_per_wall_s_all_repeats": all_wall,
        "load_average_1min_at_end": os.getloadavg()[0],
        # cost ratios (CPU time per step, best repeat of each model); <= 1.25 and <= 1 are the targets
        "mikami_over_dry": rates["dry"] / rates["mikami"],
        "mikami_over_easo": rates["easo"] / rates["mikami"],
        "mikami_dry_walls_over_dry": rates["dry"] / rates["mikami_dry_walls"],
        "neighbours_per_atom": neighs,
        "easo_over_dry": rates["dry"] / rates["easo"],
        # the same ratios repeat by repeat (adjacent runs) and their medians
        "ratios_per_repeat": ratios,
        "median_mikami_over_dry": statistics.median(ratios["mikami_over_dry"]),
        "median_mikami_over_easo": statistics.median(ratios["mikami_over_easo"]),
        "median_mikami_dry_walls_over_dry": statistics.median(ratios["mikami_dry_walls_over_dry"]),
        "targets": {"mikami_over_dry": 1.25, "mikami_over_easo": 1.0},
        "liggghts_unoptimized_style_warning": unoptimized,
        "machine": platform.node(), "cores_used": 1, "wall_time_s": round(time.time() - t0, 1),
    }
    if REPORT_ONLY and os.path.exists(os.path.join(RESULTS, "plugin.json")):
        # figures of the run itself, not of this re-reading
        old = json.load(open(os.path.join(RESULTS, "plugin.json")))
        for key in ("load_average_1min_at_end", "wall_time_s"):
            if key in old:
                res[key] = old[key]
    with open(os.path.join(RESULTS, "plugin.json"), "w") as f:
        json.dump(res, f, indent=2)
    plot(rates, all_rates, os.path.join(RESULTS, "plugin.png"))
    print(json.dumps(res, indent=2))


if __name__ == "__main__":
    main()
