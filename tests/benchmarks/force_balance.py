#!/usr/bin/python3
"""Where the bed's weight goes: the vertical forces on the particles of a finished run of
a paper case, over a window of its fluidization, measured by continuing the run from one
of its checkpoints with the forces recorded.

Newton's second law for all the particles, time-averaged over the window (t0, t1]:

    <F_gas,z> + <F_walls,z> - W = (P_z(t1) - P_z(t0)) / (t1 - t0)

F_gas is the coupling's force on the particles (couple/cfd/force/implicit: the explicit
part plus Ksl (u_gas - v), summed every DEM step; v is the step's final velocity, where the
fix used the half-step one, which moves the window's mean by about 1e-5 W), F_walls the five
walls' force on them (contact and friction, and the wall bridges, which pull along the wall's
normal: vertical only on the bottom; LIGGGHTS' store_force, every DEM step), W = m g, P_z the
particles' vertical momentum (m vcm_z at the window's ends). Between the particles every
force is internal, so the balance must close; what is left is the integrator's end-point
term (the forces at the window's ends, half a step each: up to 1e-4 W over 0.02 s, falling
as 1/length) and the term above. On the gas side the pressure drop carries the gas force on
the particles and the gas's own shear on the walls (the shipped cases' walls are no-slip):

    <dP_bed> A = <F_gas,z> + F_shear

dP_bed is what the cases report (the inlet pressure, sampled here every CFD step, less the
gas column's weight). So dP_bed A / W = 1 - F_walls / W + dP_z/dt / W + F_shear / W: a bed
whose mean pressure drop is short of its weight is carried by its walls by that much, or
its momentum is lower at the window's end than at its start, or the gas's wall shear is
negative (it is not).

The continued copy must be the run itself: the recording changes no force, and the copy
writes the run's checkpoints (each one sets LIGGGHTS up afresh). Its LIGGGHTS restarts and
gas fields at every checkpoint inside the window (full precision) must be the run's byte for
byte, and its particle dump at each window's end the run's (6 digits; byte for byte, or the
same values in another order where the run was continued from that step later).

    force_balance.py --run LABEL RUNDIR [--run ...] --from T0 --to T1 [--work DIR] [--jobs N]
                     [--json F] [--csv F] [--plot F] [--series F] [--series-plot F] [--reuse]
RUNDIR: a run folder of cases/fluidized-bed-dry or -wet (a checkpoint at T0 s of gas, the
run's dumps up to T1). Each copy runs serially; two at a time (--jobs).
"""
import argparse
import concurrent.futures
import filecmp
import functools
import glob
import json
import math
import os
import re
import shutil
import subprocess
import sys
import time

import numpy as np

ROOT = os.environ.get("CFDDEM_ROOT") or os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
sys.path.insert(0, os.path.join(ROOT, "tools"))
from cfddem.case.foamdict import DictError, read as read_dict  # noqa: E402
from cfddem.post import monitor  # noqa: E402
from cfddem.post.dumps import gas_start_step  # noqa: E402

WALLS = ["x0", "x1", "y0", "y1", "z0"]


def fail(msg):
    sys.exit("force_balance.py: " + msg)


def edit(path, pattern, replacement, count):
    s, n = re.subn(pattern, replacement, open(path).read())
    if n != count:
        fail(f"{path}: {n} matches of {pattern!r}, {count} expected (the shipped scripts changed?)")
    open(path, "w").write(s)


@functools.lru_cache(maxsize=None)
def run_inputs(run):
    """the run's inputs.json (read once: every window of a series asks for it)"""
    with open(os.path.join(run, "inputs.json")) as f:
        return json.load(f)


@functools.lru_cache(maxsize=None)
def recorded(work, rho_g, col):
    """what the copy recorded: the forces' averages (step, walls x0 x1 y0 y1 z0, gas), the
    momentum by step, the pressure drop samples (read once for all windows of a series)"""
    f = np.loadtxt(os.path.join(work, "DEM", "post", "forces.txt"), ndmin=2)
    pz = {int(a): b for a, b in np.loadtxt(os.path.join(work, "DEM", "post", "momentum.txt"), ndmin=2)}
    return f, pz, monitor.read_pressure_drop(work, rho_g, col)


def dem_step(run, t):
    """the DEM step at t s of gas of a run (the coupled run starts where the settling ended)"""
    inp = run_inputs(run)
    return gas_start_step(inp) + round(t / inp["demTimeStep"])


def dump_name(step):
    return "dump%010d.liggghts" % step


def same_dump(a, b):
    """'bytes' when two particle dumps are identical; 'the same, in another order' when they
    hold the same header and the same values for every particle id, listed in another order
    and with each particle's bridge partners in another order (a run continued from a
    checkpoint writes the dump of that step again, after LIGGGHTS was set up afresh: its
    particles sorted anew, the same partners in its new neighbour order); None otherwise"""
    if filecmp.cmp(a, b, shallow=False):
        return "bytes"

    def table(path):
        with open(path) as f:
            lines = f.read().splitlines()
        head = next((i for i, line in enumerate(lines) if line.startswith("ITEM: ATOMS")), None)
        if head is None:
            return None, None
        cols = lines[head].split()[2:]
        part = {i for i, c in enumerate(cols) if c.startswith("f_bridgePartners[")}
        rows = {}
        for line in lines[head + 1:]:
            v = line.split()
            rows[v[0]] = ([x for i, x in enumerate(v) if i not in part], sorted(v[i] for i in part))
        return lines[:head + 1], rows

    ha, ra = table(a)
    hb, rb = table(b)
    return "the same, in another order" if ha is not None and ha == hb and ra == rb else None


def same_checkpoints(run, work, t0, t1):
    """{checkpoint time: its LIGGGHTS restart and gas fields identical in run and copy} for
    the checkpoints in (t0, t1]. Not compared: the clock and the time averages. OpenFOAM
    restarts its clock at the checkpoint folder's name (1.6, where the run had summed its steps
    to 1.59999999999985: uniform/time differs), and the coupling rebuilds its time averages
    from their written means and averaging time (cfdDemState), so the *Mean fields differ
    from the run's at about 1e-13"""
    out = {}
    for d in sorted(os.listdir(work)):
        try:
            t = float(d)
        except ValueError:
            continue
        cp = os.path.join(work, d)
        if not (t0 + 1e-9 < t <= t1 + 1e-9 and os.path.isfile(os.path.join(cp, "liggghts.restart"))):
            continue
        files = [f for f in os.listdir(cp) if os.path.isfile(os.path.join(cp, f)) and f != "cfdDemState" and not f.endswith("Mean")]
        out[d] = all(os.path.isfile(os.path.join(run, d, f))
                     and filecmp.cmp(os.path.join(cp, f), os.path.join(run, d, f), shallow=False) for f in files)
    return out


def copy_run(run, work, t0, t1):
    """the run folder at its checkpoint t0, with the forces recorded, ending at t1"""
    inp = run_inputs(run)
    for t in (t0, t1):
        if (dem_step(run, t) - dem_step(run, 0)) % round(inp["dumpSteps"]):
            fail(f"--from/--to {t:g}: not a particle dump's time of {run} (every {inp['dumpSteps']} DEM steps)")
    last = os.path.join(run, "DEM", "post", dump_name(dem_step(run, t1)))
    if not os.path.isfile(last):
        fail(f"{run}: no particle dump at {t1:g} s of gas ({last}): the window must end where the run has a dump")
    cp = os.path.join(run, "%g" % t0)
    if not os.path.isfile(os.path.join(cp, "liggghts.restart")):
        have = sorted((d for d in os.listdir(run) if re.fullmatch(r"[0-9.eE+-]+", d) and d != "0"
                       and os.path.isfile(os.path.join(run, d, "liggghts.restart"))), key=float)
        par = " (a parallel run keeps them in processor*/: reconstructPar first)" if glob.glob(
            os.path.join(run, "processor*")) else ""
        fail(f"{run}: no checkpoint at {t0:g} s of gas ({cp}/liggghts.restart); it has "
             f"{', '.join(have) or 'none'}{par}")
    shutil.rmtree(work, ignore_errors=True)
    os.makedirs(os.path.join(work, "DEM", "post"))
    for f in ("0", "constant", "system", "%g" % t0):
        shutil.copytree(os.path.join(run, f), os.path.join(work, f))
    for f in glob.glob(os.path.join(run, "DEM", "*")):
        if os.path.isfile(f):
            shutil.copy(f, os.path.join(work, "DEM"))
    for f in ("caseParameters", "inputs.json"):
        if os.path.isfile(os.path.join(run, f)):
            shutil.copy(os.path.join(run, f), work)
    pars = open(os.path.join(work, "DEM", "run-parameters.liggghts")).read()
    m = re.search(r"(?m)^variable contact\s+string\s+(\S+)", pars)
    if not m:
        fail(f"{run}/DEM/run-parameters.liggghts: no 'variable contact string <file>' (not written by Allrun?)")
    contact = m.group(1)
    # every wall stores its force on each particle (LIGGGHTS' property force_<wall fix>)
    edit(os.path.join(work, "DEM", contact),
         r"(?m)^(fix\s+wall_(?:x0|x1|y0|y1|z0) all wall/gran .* primitive type 1 [xyz]plane \S+)", r"\1 store_force yes", 5)
    diag = ("compute         fwall all reduce sum %s\n" % " ".join(f"f_force_wall_{w}[3]" for w in WALLS)
            + "variable        fgasz atom f_dragforce[3]+f_Ksl*(f_uf[3]-vz)\n"
            + "compute         fgas all reduce sum v_fgasz\n"
            + "fix             forceave all ave/time 1 ${dumpEvery} ${dumpEvery} %s c_fgas file DEM/post/forces.txt\n"
            % " ".join(f"c_fwall[{i + 1}]" for i in range(len(WALLS)))
            + "variable        pz equal mass(all)*vcm(all,z)\n"
            + "fix             pzave all ave/time ${dumpEvery} 1 ${dumpEvery} v_pz file DEM/post/momentum.txt\n")
    edit(os.path.join(work, "DEM", "in.fluidize"), r"(?m)^(compute\s+ke all ke)$", diag.replace("\\", "\\\\") + r"\1", 1)
    cd = os.path.join(work, "system", "controlDict")
    edit(cd, r"(?m)^endTime\s+[^;]+;", "endTime         %g;" % t1, 1)
    # the inlet pressure every CFD step (the cases sample every 10th)
    edit(cd, r"(writeControl\s+timeStep;\s*writeInterval\s+)\d+;", r"\g<1>1;", 1)
    # the checkpoints stay the run's: after writing one the coupling sets LIGGGHTS up afresh
    # (neighbour lists, ghosts, atom order: demEngine::writeCheckpoint), so the pair forces
    # are summed in another order, and a copy with other checkpoints is another realisation


def run_copy(work):
    t = time.time()
    with open(os.path.join(work, "log.cfdDemFoam"), "w") as log:
        r = subprocess.run(["cfdDemFoam"], cwd=work, stdout=log, stderr=subprocess.STDOUT)
    if r.returncode != 0:
        fail(f"cfdDemFoam failed in {work} (see its log.cfdDemFoam)")
    return time.time() - t


def gas_density(case):
    """the gas density [kg/m3] of a case: constant/transportProperties' rho, plain or with
    its dimensions ('rho [1 -3 0 0 0 0 0] 1.205;'), read by the project's dictionary reader"""
    path = os.path.join(case, "constant", "transportProperties")
    try:
        entry = read_dict(path).get("rho")
    except (OSError, DictError) as e:
        fail(f"{path}: cannot read it ({e})")
    try:
        rho = float(entry.value[-1]) if entry is not None else None
    except (ValueError, IndexError):
        rho = None
    if rho is None or not rho > 0 or not math.isfinite(rho):
        fail(f"{path}: entry 'rho': {entry.value if entry is not None else 'missing'}, not a positive gas density [kg/m3]")
    return rho


def balance(label, run, work, t0, t1):
    inp = run_inputs(run)
    N, d, rho_p = inp["nParticles"], inp["particleDiameter"], inp["particleDensity"]
    Lx, Ly, Lz = (float(v) for v in str(inp["bedSize"]).split())
    dt = inp["demTimeStep"]
    s0, s1 = dem_step(run, t0), dem_step(run, t1)
    A = Lx * Ly
    W = N * rho_p * math.pi / 6 * d ** 3 * monitor.gravity(work)
    col = Lz - N * math.pi / 6 * d ** 3 / A
    rho_g = gas_density(work)

    for f in ("forces.txt", "momentum.txt"):
        if not os.path.isfile(os.path.join(work, "DEM", "post", f)):
            fail(f"{work}: no DEM/post/{f}: the recorded copy did not run (leave out --reuse to run it)")
    f, pz, dp_all = recorded(work, rho_g, col)
    rows = (f[:, 0] > s0) & (f[:, 0] <= s1)
    every = round(inp["dumpSteps"])
    if rows.sum() * every != s1 - s0:
        fail(f"{work}: forces.txt holds {rows.sum()} averages of {every} steps in ({s0}, {s1}]")
    F = f[rows, 1:].mean(axis=0)          # the walls x0 x1 y0 y1 z0, the gas
    if s0 not in pz or s1 not in pz:
        fail(f"{work}: momentum.txt has no row at step {s0} or {s1}")
    inertia = (pz[s1] - pz[s0]) / (t1 - t0)
    dp = [p for t, p in dp_all if t0 + 1e-9 < t <= t1 + 1e-9]
    cfd_steps = round((t1 - t0) / (dt * inp["couplingInterval"]))
    if len(dp) != cfd_steps:
        fail(f"{work}: {len(dp)} inlet pressure samples in ({t0:g}, {t1:g}], {cfd_steps} expected")
    walls, bottom, gas = F[:4].sum(), F[4], F[5]
    dpA = float(np.mean(dp)) * A
    # the continued copy is the run: its last dump against the run's
    name = dump_name(s1)
    same = same_dump(os.path.join(work, "DEM", "post", name), os.path.join(run, "DEM", "post", name))
    checkpoints = same_checkpoints(run, work, t0, t1)
    r = {"label": label, "run": os.path.relpath(os.path.abspath(run), ROOT), "t0_gas_s": t0, "t1_gas_s": t1,
         "weight_N": W, "dp_bed_A_over_W": dpA / W,
         "gas_force_over_W": gas / W, "side_walls_over_W": walls / W, "bottom_wall_over_W": bottom / W,
         # the side walls by pair: x (the bed's width apart), y (its depth apart)
         "x_walls_over_W": (F[0] + F[1]) / W, "y_walls_over_W": (F[2] + F[3]) / W,
         "walls_over_W": (walls + bottom) / W, "momentum_rate_over_W": inertia / W,
         "dem_residual_over_W": (gas + walls + bottom - W - inertia) / W,
         "gas_wall_shear_over_W": (dpA - gas) / W,
         "dump_identical_to_run": same is not None and all(checkpoints.values()), "dump_match": same,
         "dump_compared": name, "checkpoints_identical": checkpoints}
    return r


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--run", nargs=2, action="append", metavar=("LABEL", "RUNDIR"), required=True,
                    help="a finished run folder and its label (letters, digits, - _ .: it names the copy's folder)")
    ap.add_argument("--from", dest="t0", type=float, required=True, help="the run's checkpoint to start from [s of gas]")
    ap.add_argument("--to", dest="t1", type=float, required=True, help="the end of the window [s of gas]")
    ap.add_argument("--work", default=os.path.join(ROOT, "build", "force-balance"),
                    help="where the recorded copies run (default build/force-balance)")
    ap.add_argument("--jobs", type=int, default=2, help="copies run at the same time (default 2)")
    ap.add_argument("--json", default=os.path.join(ROOT, "tests", "benchmarks", "results", "force-balance.json"),
                    help="the results (default tests/benchmarks/results/force-balance.json)")
    ap.add_argument("--csv", help="the results as a table, one row per run")
    ap.add_argument("--plot", help="a bar chart of the forces per run (PNG)")
    ap.add_argument("--series", help="the same balance over every dump interval of the window (CSV)")
    ap.add_argument("--series-plot", help="that series as a figure, one panel per run (PNG)")
    ap.add_argument("--reuse", action="store_true", help="the copies ran already: only evaluate them")
    a = ap.parse_args(argv)
    if not a.t1 > a.t0:
        fail("--to must be after --from")
    labels = [label for label, _ in a.run]
    if len(set(labels)) != len(labels):
        fail("--run: each run needs its own label (it names the copy's folder)")
    for label, run in a.run:
        if not re.fullmatch(r"[A-Za-z0-9_.-]+", label):
            fail(f"--run {label!r}: a label of letters, digits and - _ . (it names the copy's folder)")
        if not os.path.isfile(os.path.join(run, "inputs.json")):
            fail(f"--run {label} {run}: not a run folder made by a case's Allrun (no inputs.json)")
    works = {label: os.path.join(a.work, label) for label, _ in a.run}
    if not a.reuse:
        for label, run in a.run:
            copy_run(run, works[label], a.t0, a.t1)
        with concurrent.futures.ThreadPoolExecutor(a.jobs) as ex:
            secs = dict(zip(works, ex.map(run_copy, works.values())))
        for k, s in secs.items():
            print(f"[force-balance] {k}: {s:.0f} s of wall time")
    rows = [balance(label, run, works[label], a.t0, a.t1) for label, run in a.run]
    cols = ["dp_bed_A_over_W", "gas_force_over_W", "side_walls_over_W", "x_walls_over_W", "y_walls_over_W",
            "bottom_wall_over_W", "momentum_rate_over_W", "dem_residual_over_W", "gas_wall_shear_over_W"]
    print("| run | dP A / W | F_gas / W | side walls / W | x walls / W | y walls / W | bottom / W | dP_z/dt / W "
          "| DEM residual / W | gas wall shear / W | last dump = run's |")
    print("|---|" + "---|" * (len(cols) + 1))
    for r in rows:
        print(f"| {r['label']} | " + " | ".join("%+.4f" % r[c] for c in cols)
              + f" | {r['dump_match'] or 'NO'} |")
    with open(a.json, "w") as f:
        json.dump({"window_gas_s": [a.t0, a.t1], "runs": rows}, f, indent=1)
        f.write("\n")
    if a.csv:
        with open(a.csv, "w") as f:
            f.write("label,t0_gas_s,t1_gas_s," + ",".join(cols) + ",dump_identical_to_run\n")
            for r in rows:
                f.write(f"{r['label']},{a.t0:g},{a.t1:g}," + ",".join("%.6f" % r[c] for c in cols)
                        + f",{int(r['dump_identical_to_run'])}\n")
    if a.plot:
        plot(rows, a.plot, a.t0, a.t1)
    if a.series or a.series_plot:
        series = {label: interval_series(label, run, works[label], a.t0, a.t1) for label, run in a.run}
        if a.series:
            with open(a.series, "w") as f:
                f.write("label,t0_gas_s,t1_gas_s," + ",".join(cols) + ",dump_identical_to_run\n")
                for label, rs in series.items():
                    for r in rs:
                        f.write(f"{label},{r['t0_gas_s']:.6g},{r['t1_gas_s']:.6g},"
                                + ",".join("%.6f" % r[c] for c in cols) + f",{int(r['dump_identical_to_run'])}\n")
        if a.series_plot:
            plot_series(series, a.series_plot)
        rows += [r for rs in series.values() for r in rs]
    bad = sorted({r["label"] for r in rows if not r["dump_identical_to_run"]})
    if bad:
        fail("the recorded copy is not the run (a dump at a window's end or a checkpoint differs, see "
             "dump_match and checkpoints_identical in the JSON): " + ", ".join(bad))


def interval_series(label, run, work, t0, t1):
    """balance() over each dump interval of (t0, t1]"""
    inp = run_inputs(run)
    dti = inp["dumpSteps"] * inp["demTimeStep"]
    n = round((t1 - t0) / dti)
    return [balance(label, run, work, round(t0 + k * dti, 9), round(t0 + (k + 1) * dti, 9)) for k in range(n)]


def plot_series(series, path):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, axes = plt.subplots(len(series), 1, figsize=(8, 2.6 * len(series)), sharex=True, squeeze=False)
    for ax, (label, rs) in zip(axes[:, 0], series.items()):
        t = [0.5 * (r["t0_gas_s"] + r["t1_gas_s"]) for r in rs]
        for key, name, c in [("dp_bed_A_over_W", "dP_bed A", "k"), ("gas_force_over_W", "gas on the particles", "tab:blue"),
                             ("side_walls_over_W", "side walls", "tab:orange"), ("bottom_wall_over_W", "bottom wall", "tab:brown"),
                             ("momentum_rate_over_W", "dP_z/dt", "tab:gray")]:
            ax.plot(t, [r[key] for r in rs], color=c, lw=1.2 if c == "k" else 1.0, label=name)
        ax.axhline(0, color="k", lw=0.5)
        ax.axhline(1, color="k", lw=0.5, ls=":")
        ax.set_ylabel("force / W")
        ax.set_title(label, fontsize=10, loc="left")
    axes[0, 0].legend(fontsize=7, ncol=5, loc="upper right")
    axes[-1, 0].set_xlabel("gas time [s] (each point: one dump interval)")
    fig.tight_layout()
    fig.savefig(path, dpi=120)


def plot(rows, path, t0, t1):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    parts = [("gas_force_over_W", "gas on the particles", "tab:blue"),
             ("bottom_wall_over_W", "bottom wall", "tab:brown"),
             ("side_walls_over_W", "side walls (friction)", "tab:orange"),
             ("momentum_rate_over_W", "- dP_z/dt (momentum lower at the end)", "tab:gray")]
    fig, ax = plt.subplots(figsize=(9.5, 4))
    x = np.arange(len(rows))
    for i, r in enumerate(rows):
        # the upward parts stacked from 0, then each downward part hatched, hanging from the
        # top of the stack: the top of the last one is the weight when the balance closes
        vals = [(-r[key] if key == "momentum_rate_over_W" else r[key], name, c) for key, name, c in parts]
        top = 0.0
        for v, name, c in sorted(vals, key=lambda p: p[0] < 0):
            ax.bar(i, v, bottom=top, color=c, width=0.6, hatch="//" if v < 0 else None,
                   label=name if i == 0 else None)
            top += v
        ax.plot([i - 0.3, i + 0.3], [r["dp_bed_A_over_W"]] * 2, "k--", label="dP_bed A" if i == 0 else None)
        ax.text(i, 1.005, "walls %.1f %%\ndP A %.3f W" % (100 * r["walls_over_W"], r["dp_bed_A_over_W"]),
                ha="center", va="bottom", fontsize=8)
    ax.axhline(1.0, color="k", lw=0.8)
    # the lowest edge drawn: the gas's bar, or a downward part hanging below it
    low = min([0.7] + [min(r["gas_force_over_W"], r["dp_bed_A_over_W"], 1 + min(0.0, r["side_walls_over_W"]),
                           1 + min(0.0, r["bottom_wall_over_W"]), 1 - max(0.0, r["momentum_rate_over_W"]))
                       for r in rows])
    ax.set_ylim(0.7 if low >= 0.7 else low - 0.02, 1.07)
    ax.set_xticks(x)
    ax.set_xticklabels([r["label"] for r in rows])
    ax.set_ylabel("time-averaged vertical force / weight\n(the axis does not start at 0)")
    ax.set_title(f"What carries the bed, {t0:g}-{t1:g} s of gas", fontsize=10)
    ax.legend(fontsize=8, loc="upper left", bbox_to_anchor=(1.01, 1.0))
    fig.tight_layout()
    fig.savefig(path, dpi=120)


if __name__ == "__main__":
    main()
