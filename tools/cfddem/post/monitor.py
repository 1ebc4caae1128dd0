#!/usr/bin/python3
"""Watch a running cfdDem case: turn each new LIGGGHTS dump into a row of
postProcessing/particles.csv (Lacey index, bed height, kinetic energy, ...), join the
pressure drop the solver writes, and print progress (simulated time, wall time, ETA,
mixing index, pressure drop).  Stops when the watched process ends (--pid) and the last
dump is processed; without --pid it processes what is there and exits.

    monitor.py CASE --t-start 0.5 --t-end 2.5 --block 0.008 0.008 0.008 [--pid PID]
"""
import argparse
import csv
import glob
import json
import math
import os
import re
import sys
import time
import numpy as np

sys.path.insert(0, os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__)))))  # tools/
from cfddem.post.dumps import read_dump, dump_files, TruncatedDump         # noqa: E402
from cfddem.post.lacey import lacey_index, LaceyError        # noqa: E402
from cfddem.post.bed import bed_height, mean_kinetic_energy  # noqa: E402
from cfddem.post.agglomerates import agglomerate_stats, CONTRACT_KEYS  # noqa: E402

# agglomerate columns (wet runs whose dumps carry the bridge partners; empty otherwise):
# agglomerates of >= 2 and >= 10 particles, the largest one's share of the bed, the mean
# agglomerate size by particle (cfddem/post/agglomerates.py)
COLUMNS = ["t", "lacey", "lacey_samples", "particles_per_sample", "bed_height",
           "mean_ke", "particles", "dp_bed", "bridges"] + list(CONTRACT_KEYS)


def live_bridges(snap):
    """Live liquid bridges of a wet run's dump: pp bridges (each counted by both
    particles in f_liquidBridges[1]) plus particle-wall bridges; nan for a dry dump."""
    try:
        return float(np.sum(snap.col("f_liquidBridges[1]")) / 2 + np.sum(snap.col("f_liquidBridges[2]")))
    except KeyError:
        return float("nan")


def gravity(case):
    """|g| [m/s2] from the case's constant/g (value (gx gy gz)); 9.81 when the case has none"""
    path = os.path.join(case, "constant", "g")
    try:
        with open(path) as f:
            m = re.search(r"^\s*value\s*\(([^)]*)\)", f.read(), re.M)
        return math.sqrt(sum(float(v) ** 2 for v in m.group(1).split()))
    except (OSError, AttributeError, ValueError):
        return 9.81


def read_pressure_drop(case, rho_gas, gas_column, t_offset=0.0):
    """(t, dp_bed [Pa]) from the solver's `inletPressure` function object (surfaceFieldValue,
    areaAverage of the kinematic p on the inlet; the outlet is at p = 0):
        dp_bed = rho_gas * p_inlet - rho_gas * g * gas_column
    i.e. the pressure drop less the weight of the gas column (gas_column = domain height
    minus the solid volume per base area).  A continued run writes its own file, in
    postProcessing/inletPressure/<start time>/ (surfaceFieldValue_<start>.dat when that
    folder exists already): taken in the order they were started, each file supersedes
    what earlier ones hold after its start time - the samples a killed run wrote after
    the checkpoint its successor started from."""
    files = []
    for path in glob.glob(os.path.join(case, "postProcessing", "inletPressure", "*",
                                       "surfaceFieldValue*.dat")):
        try:
            start = float(os.path.basename(os.path.dirname(path)))
        except ValueError:
            continue
        files.append((start, os.path.getmtime(path), path))
    samples = {}
    for start, _, path in sorted(files):
        samples = {t: p for t, p in samples.items() if t <= start + 1e-12}
        with open(path) as f:
            for line in f:
                if line.startswith("#") or not line.strip():
                    continue
                try:
                    t, p = (float(v) for v in line.split()[:2])
                except ValueError:
                    continue
                samples[t] = p
    g = gravity(case)
    return [(t + t_offset, rho_gas * p - rho_gas * g * gas_column) for t, p in sorted(samples.items())]


def interval_mean(series, t0, t1):
    """Mean of the samples in (t0, t1]; the nearest sample when there are none.  A dump's
    time (t_start + steps x dt) and a sample's (gas time + t_start) at the same instant can
    differ in the last bit (0.19999999999999998 and 0.2): the bounds hold that round-off"""
    if not series:
        return float("nan")
    tol = 1e-9 * max(1.0, abs(t1))
    vals = [v for (t, v) in series if t0 + tol < t <= t1 + tol]
    if vals:
        return sum(vals) / len(vals)
    t_near, v_near = min(series, key=lambda p: abs(p[0] - t1))
    return v_near if abs(t_near - t1) <= (t1 - t0 if t1 > t0 else 0.0) + 1e-12 else float("nan")


def read_rows(path):
    """The rows of an existing particles.csv (numbers as written: ints stay ints)"""
    def number(v):
        if v == "":
            return None
        try:
            return int(v)
        except ValueError:
            return float(v)
    with open(path, newline="") as f:
        r = csv.reader(f)
        header = next(r, None)
        if header != COLUMNS:
            raise SystemExit("monitor: %s has columns %s, expected %s: cannot continue it" % (path, header, COLUMNS))
        return [[number(v) for v in row] for row in r if row]


def dump_step(path):
    """The DEM step in a dump file's name (DEM/post/dump<step>.liggghts)"""
    m = re.findall(r"(\d+)", os.path.basename(path))
    return int(m[-1]) if m else -1


def cells(row):
    """a row as written: floats with 6 digits, None (not defined: a dry run's agglomerates) empty"""
    return ["" if v is None else "%.6g" % v if isinstance(v, float) else v for v in row]


def write_rows(path, rows):
    with open(path, "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(COLUMNS)
        for row in rows:
            w.writerow(cells(row))


def write_series(case, t_start, step0, dt, t_gas):
    """DEM/post/particles.vtk.series: the legacy VTK particle files as one ParaView time
    series (ParaView's file-series format: a .pvd holds XML datasets only, which LIGGGHTS'
    particles_*.vtk are not), on the gas (OpenFOAM) time base, so that they play together
    with the case's <case>.foam. Rewritten after each dump, so a running or killed run has it"""
    files = sorted((p for p in glob.glob(os.path.join(case, "DEM", "post", "particles_*.vtk"))
                    if re.fullmatch(r"particles_\d+\.vtk", os.path.basename(p))), key=dump_step)
    if not files:
        return None
    path = os.path.join(case, "DEM", "post", "particles.vtk.series")
    series = {"file-series-version": "1.0",
              "files": [{"name": os.path.basename(p),
                         "time": float("%.10g" % (t_start + (dump_step(p) - step0) * dt - t_gas))} for p in files]}
    with open(path + ".tmp", "w") as f:
        json.dump(series, f, indent=1)
        f.write("\n")
    os.replace(path + ".tmp", path)
    return path


def alive(pid):
    if pid is None:
        return False
    try:
        os.kill(pid, 0)
        return True
    except OSError:
        return False


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("case")
    ap.add_argument("--dumps", default="DEM/post/dump*.liggghts", help="glob of dump files, relative to CASE")
    ap.add_argument("--dt", type=float, default=1e-6, help="DEM time step [s]")
    ap.add_argument("--t-start", type=float, default=0.0, help="simulated time of dump step STEP0 [s]")
    ap.add_argument("--step0", type=int, default=0,
                    help="DEM step at --t-start (a run restarted with another dt counts on from there)")
    ap.add_argument("--t-end", type=float, required=True, help="simulated end time [s] (for the ETA)")
    ap.add_argument("--block", type=float, nargs=3, required=True, help="Lacey sample block size [m]")
    ap.add_argument("--box", type=float, nargs=6, help="sampled box xmin xmax ymin ymax zmin zmax [m] (default: dump box)")
    ap.add_argument("--min-particles", type=int, default=40)
    ap.add_argument("--min-samples", type=int, default=20)
    ap.add_argument("--density", type=float, default=2500.0)
    ap.add_argument("--rho-gas", type=float, default=1.205, help="gas density [kg/m3]")
    ap.add_argument("--gas-column", type=float, default=0.0,
                    help="height of the gas column whose weight is subtracted from dP [m]")
    ap.add_argument("--t-gas", type=float, default=0.0,
                    help="simulated time at which the solver's time is 0 (the end of settling) [s]")
    ap.add_argument("--pid", type=int, help="process to follow")
    ap.add_argument("--poll", type=float, default=2.0)
    ap.add_argument("--label", default="")
    ap.add_argument("--resume-step", type=int, default=None,
                    help="the run continues a checkpoint at this DEM step: keep the rows of "
                         "particles.csv up to it, process the dumps after it")
    a = ap.parse_args(argv)

    out_dir = os.path.join(a.case, "postProcessing")
    os.makedirs(out_dir, exist_ok=True)
    out_path = os.path.join(out_dir, "particles.csv")
    done = set()
    rows = []
    if a.resume_step is not None and os.path.exists(out_path):
        t_resume = a.t_start + (a.resume_step - a.step0) * a.dt
        rows = [r for r in read_rows(out_path) if r[0] <= t_resume + 0.5 * a.dt]
        # each kept row's time as the run computed it from its dump's step (the CSV holds 6
        # digits): the pressure samples are joined to the same intervals as in the run. A
        # time 6 digits cannot place within a quarter step (long runs at a small dt) is kept
        for r in rows:
            t = a.t_start + round((r[0] - a.t_start) / a.dt) * a.dt
            if abs(t - r[0]) < 0.25 * a.dt:
                r[0] = t
        # the dumps up to the checkpoint that made a kept row (a killed monitor may not
        # have read the newest ones: they are read now, in order)
        kept = {round(r[0] / a.dt) for r in rows}
        done = {p for p in dump_files(os.path.join(a.case, a.dumps))
                if dump_step(p) <= a.resume_step
                and round((a.t_start + (dump_step(p) - a.step0) * a.dt) / a.dt) in kept}
        print("[%s] continuing from DEM step %d (t = %.4f s): %d rows of %s kept"
              % (a.label or os.path.basename(os.path.abspath(a.case)), a.resume_step, t_resume,
                 len(rows), out_path), flush=True)
    write_rows(out_path, rows)
    lacey_why = None
    wall0 = time.time()
    t_first = None
    status = 0
    while True:
        running = alive(a.pid)
        files = [p for p in dump_files(os.path.join(a.case, a.dumps)) if p not in done]
        # while the run goes on the newest file may be half written: leave it for later
        if running and files:
            files = files[:-1]
        for path in files:
            try:
                snaps = read_dump(path)
            except TruncatedDump as e:
                if running:
                    continue                       # being written: read it next time
                print("monitor: WARNING: %s" % e, file=sys.stderr)
                snaps, status = e.complete, 3
            for snap in snaps:
                t = a.t_start + (snap.step - a.step0) * a.dt
                xyz, r = snap.xyz(), snap.col("radius")
                box = snap.box if a.box is None else [a.box[0:2], a.box[2:4], a.box[4:6]]
                try:
                    M, ns, nps = lacey_index(xyz, snap.col("type") == 1,
                                             [b[0] for b in box], [b[1] for b in box], a.block,
                                             a.min_particles, a.min_samples)
                except LaceyError as e:
                    M, ns, nps = float("nan"), 0, float("nan")
                    if len(snap) and str(e) != lacey_why:
                        lacey_why = str(e)
                        print("monitor: the Lacey index is undefined from t = %.4f s: %s" % (t, e), flush=True)
                t_prev = rows[-1][0] if rows else t
                row = [t, M, ns, nps, bed_height(xyz[:, 2], r),
                       mean_kinetic_energy(snap.vel(), r, a.density), len(snap),
                       interval_mean(read_pressure_drop(a.case, a.rho_gas, a.gas_column, a.t_gas), t_prev, t),
                       live_bridges(snap)]
                agg = agglomerate_stats(snap)
                row += [agg[k] for k in CONTRACT_KEYS]
                rows.append(row)
                if len(rows) > 1 and rows[-2][0] > t:
                    # an earlier dump than the kept rows' last (continued run): in time order
                    rows.sort(key=lambda r: r[0])
                    write_rows(out_path, rows)
                else:
                    with open(out_path, "a", newline="") as f:
                        csv.writer(f).writerow(cells(row))
                if t_first is None:
                    t_first = t
                wall = time.time() - wall0
                frac = (t - t_first) / max(1e-30, a.t_end - t_first)
                eta = wall * (1 - frac) / frac if frac > 0 else float("nan")
                label = a.label or os.path.basename(os.path.abspath(a.case))
                eta_s = "%6.0f s" % eta if math.isfinite(eta) else "   ?  "
                # no pressure sample before the gas's first step (the settled bed): said so
                dp_s = "%.1f Pa" % row[7] if math.isfinite(row[7]) else "(no gas sample yet)"
                if len(snap) == 0:
                    print("[%s] t = %.4f s  wall %6.0f s  ETA %s  no particles in the bed  dP = %s"
                          % (label, t, wall, eta_s, dp_s), flush=True)
                else:
                    print("[%s] t = %.4f s  wall %6.0f s  ETA %s  M = %s  dP = %s  H = %.1f mm  N = %d%s"
                          % (label, t, wall, eta_s, "%.3f" % M if math.isfinite(M) else "undefined",
                             dp_s, row[4] * 1e3, len(snap),
                             "" if math.isnan(row[8]) else "  bridges %d" % row[8])
                          + ("" if agg["agglomerates"] is None else
                             "  agglomerates %d (largest %.0f %%)" % (agg["agglomerates"], 100 * agg["largest_agglomerate_share"])),
                          flush=True)
            done.add(path)
        if files:
            write_series(a.case, a.t_start, a.step0, a.dt, a.t_gas)
        if not running:
            # the solver's pressure output is complete now: join it again, as the mean over
            # each interval between dumps
            dp = read_pressure_drop(a.case, a.rho_gas, a.gas_column, a.t_gas)
            for k, row in enumerate(rows):
                row[7] = interval_mean(dp, rows[k - 1][0] if k else row[0], row[0])
            write_rows(out_path, rows)
            write_series(a.case, a.t_start, a.step0, a.dt, a.t_gas)
            break
        time.sleep(a.poll)
    return status


if __name__ == "__main__":
    try:
        sys.exit(main())
    except KeyboardInterrupt:       # Ctrl-C on the Allrun: it says how to go on
        sys.exit(130)
