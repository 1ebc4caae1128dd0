#!/usr/bin/python3
"""The wet-bed regime map: which reading of the printed bridge model gives which bed.

The quickstart's bed (4,000 spheres of 1 mm, 2500 kg/m3, in a 32 x 8 x 200 mm column with
4 mm cells, DEM dt 2e-6 s, couplingInterval 50) settled for 0.15 s, then fluidized at
1.6 m/s for 0.4 s (the quickstart's --short run), for every
    liquid content  phi = 1e-5, 1e-4, 1e-3, 1e-2
    convention      printed      eqs. (14)-(22) as printed: force f(0) while the surfaces overlap,
                                 h^ = h/R, wall bridges with eq. (21) as printed, phi = liquid
                                 volume / particle volume
                    no-overlap   no capillary force while the surfaces overlap (the bridge
                                 forms at contact and acts from h = 0+ until rupture)
                    bounded-wall eq. (21) with -0.012 ln V^: wall bridge at contact 0.92 x the
                                 sphere-plate limit 4 pi R gamma
                    dry-walls    bridges between particles only
                    group-code   the conventions reported for a public code of the paper's
                                 group: no force at overlap, the half gap h/(2R), liquid as
                                 weight fraction of the particle (phi here = liquid mass /
                                 particle mass; bridge volume = 2.5 phi V_p with water)
    settling        dry          settled dry, wetted when the gas comes on
                    wet          settled with the bridges (cohesive packing); the contact
                                 history is not carried over: bridges form again at contact
and the dry bed as the reference.  For each run: the mixing time (M > 0.8 to the end) or
'not reached', M at the end (mean of the last 0.1 s, and its scatter there), dP / (W/A) and the mean bed height
(second half of the run), the largest agglomerate's share and the number of agglomerates
(>= 2 particles) at the end, the solver's CPU time, the drag's smoothing length (from the
run's couplingProperties: the quickstart's, 0 = each particle's cell's values); the regime
named by the rules below.

    wet_regime.py [--jobs 2] [--only CONV ...] [--phi ...] [--settling dry wet]
                  [--work DIR] [--gas-time 0.4]
    wet_regime.py --realisations K [--only ... --phi ... --settling ...]   (K perturbed copies
                  of those cells and of the dry bed: wet-regime-realisations.csv/.png)
    wet_regime.py --markdown | --summary | --plot [--table CSV]   (run nothing: the table
                  as Markdown, a row per run or the grid; redraw the figure)
Writes tests/benchmarks/results/wet-regime.csv (one row per run, rows of earlier calls
with other selections kept) and wet-regime.png (final M against phi, one line per
convention and settling, the dry bed as a reference line).
"""
import argparse
import csv
import math
import os
import re
import subprocess
import sys
import threading
import time
from concurrent.futures import ThreadPoolExecutor

import numpy as np

ROOT = os.environ.get("CFDDEM_ROOT") or os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
sys.path.insert(0, os.path.join(ROOT, "tools"))
from cfddem.post import plots                      # noqa: E402
from cfddem.post.report import mixing_time          # noqa: E402

RESULTS = os.path.join(ROOT, "tests", "benchmarks", "results")
CSV = os.path.join(RESULTS, "wet-regime.csv")
COLUMNS = ["phi", "convention", "settling", "mixing_time_s", "lacey_final", "dp_over_wa", "bed_height_mm",
           "largest_agglomerate_share", "agglomerates", "cpu_s", "regime", "liquid_volume_fraction",
           "gas_time_s", "settled_height_mm", "particles_end", "lacey_final_sd", "smoothing_length_m"]

# the quickstart's bed, from its caseParameters, with the --short settling (0.15 s) and
# fewer VTK files (every 0.1 s: output only)
def _quickstart_bed():
    from cfddem.case import parameters
    p = parameters.load(os.path.join(ROOT, "cases", "quickstart"))
    sh = dict(line.split("=", 1) for line in parameters.shell(p).splitlines())
    keys = ("BED_N", "BED_D", "BED_RHO", "BED_LX", "BED_LY", "BED_LZ", "BED_DT", "BED_BLOCK", "BED_DUMP")
    bed = {k: sh[k].strip("'") for k in keys}
    bed.update(BED_TSETTLE="0.15", BED_VTK=str(round(0.1 / p["demTimeStep"])))
    rho_gas = 1.205                                     # cases/quickstart/constant/transportProperties
    w_a = (p["nParticles"] * p["particleDensity"] * math.pi * p["particleDiameter"] ** 3 / 6 * 9.81
           * (1 - rho_gas / p["particleDensity"]) / (p["bedSize"][0] * p["bedSize"][1]))
    return bed, w_a


BED, W_A = _quickstart_bed()
# the readings, as cases/common/bedcase.sh's bed_convention names them (it sets the
# contact file and the plugin keywords); group-code gives the liquid as mass fraction
CONVENTIONS = ["printed", "no-overlap", "bounded-wall", "dry-walls", "group-code"]
BY_WEIGHT = {"group-code"}
PHIS = ["1e-5", "1e-4", "1e-3", "1e-2"]
lock = threading.Lock()


def log(msg):
    with lock:
        print(msg, flush=True)


# the realisations beyond the map's own run: one particle's start velocity set to 1e-9 m/s
# (the settled bed's velocities are round-off), the atoms and components of
# cases/fluidization-curve/realisations.py
PERTURBATIONS = [(500, "vx"), (700, "vy"), (100, "vx"), (900, "vy")]


def run_name(conv, phi, settling, realisation=0):
    name = "dry" if conv == "dry" else f"{conv}_phi{phi}_settle-{settling}"
    return name + (f"_r{realisation}" if realisation else "")


def run_one(work, conv, phi, settling, tgas, realisation=0):
    """one coupled run (bedcase.sh functions, the quickstart's case as the template);
    realisation k > 0: the same run with PERTURBATIONS[k - 1] after the settled bed is read"""
    name = run_name(conv, phi, settling, realisation)
    run = os.path.join(work, name)
    perturb = ""
    if realisation:
        atom, comp = PERTURBATIONS[realisation - 1]
        perturb = f"""
"$BED_PY" - "{run}/DEM/in.fluidize" <<'PY'
import sys
path = sys.argv[1]
text = open(path).read()
marker = 'if "${{cfdDemRestart}} == 1" then "read_restart ${{cfdDemRestartFile}}" else "read_restart ${{restart}}"\\n'
if marker not in text:
    sys.exit(path + ": no read_restart line to perturb after")
open(path, "w").write(text.replace(marker, marker + "set atom {atom} {comp} 1e-9\\n", 1))
PY"""
    env = dict(os.environ, **BED, BED_SETTLED_ROOT=os.path.join(work, "settled"))
    wet = ""
    if conv != "dry":
        wet = f'bed_convention {conv}; contact=$BED_CONTACT'
        if settling == "wet":
            wet += f'; export BED_SETTLE_CONTACT=$BED_CONTACT BED_SETTLE_PHI={phi}'
    script = f"""set -euo pipefail
. "{ROOT}/cases/common/bedcase.sh"
contact=contact.liggghts
{wet}
settled=$(bed_settle_dir)
mkdir -p "$(dirname "$settled")"
exec 9>"$settled.lock"; flock 9          # one settling per bed, shared by the runs
bed_settle "$settled"
flock -u 9
bed_prepare "{ROOT}/cases/quickstart" "{run}" "$contact" {phi if conv != 'dry' else 0} "$settled/settled.restart" {tgas}{perturb}
bed_run "{run}" "{name}" "$("$BED_PY" -c "print($BED_TSETTLE + {tgas})")"
"""
    t0 = time.time()
    log(f"[regime] start {name}")
    with open(os.path.join(work, f"{name}.log"), "w") as f:
        rc = subprocess.run(["bash", "-c", script], env=env, stdout=f, stderr=subprocess.STDOUT).returncode
    log(f"[regime] {name}: exit {rc}, {time.time() - t0:.0f} s wall")
    return name, run, rc


def evaluate(run, tgas, rc):
    path = os.path.join(run, "postProcessing", "particles.csv")
    if rc != 0 or not os.path.exists(path):
        return None
    d = plots.read_csv(path)
    t_gas = float(BED["BED_TSETTLE"])
    t, M = d["t"], d["lacey"]
    tm = mixing_time(t, M)
    end = t >= t[-1] - 0.1 + 1e-9
    half = t >= t_gas + tgas / 2
    cpu = re.findall(r"ExecutionTime = ([0-9.eE+-]+) s", open(os.path.join(run, "log.cfdDemFoam")).read())
    # the drag the run used: smoothed over this length, or (0) each particle's cell's values
    smoothing = re.findall(r"^\s*smoothingLength\s+([^;\s]+)\s*;",
                           open(os.path.join(run, "constant", "couplingProperties")).read(), re.M)

    def last(k):
        v = d.get(k)
        return float(v[-1]) if v is not None and len(v) and np.isfinite(v[-1]) else None
    return dict(mixing_time_s=None if tm is None else tm - t_gas,
                lacey_final=float(np.nanmean(M[end])) if np.isfinite(M[end]).any() else None,
                # its scatter over that window (the dumps every 0.01 s): how far one reading
                # of a chaotic bed can be trusted
                lacey_final_sd=float(np.nanstd(M[end])) if np.isfinite(M[end]).sum() > 1 else None,
                dp_over_wa=float(np.nanmean(d["dp_bed"][half]) / W_A),
                bed_height_mm=float(1e3 * np.nanmean(d["bed_height"][half])),
                largest_agglomerate_share=last("largest_agglomerate_share"),
                agglomerates=None if last("agglomerates") is None else int(last("agglomerates")),
                cpu_s=float(cpu[-1]) if cpu else None, particles_end=int(d["particles"][-1]),
                height_start_mm=float(1e3 * d["bed_height"][0]),
                smoothing_length_m=float(smoothing[-1]) if smoothing else 0.0)


def table_row(r, **fields):
    """a table row: the given fields and the evaluated run's figures (r, or None for a failed
    run) in the table's columns, to 4 significant digits"""
    row = dict(fields)
    if r is not None:
        row.update({k: r[k] for k in r if k in COLUMNS})
        for k in ("mixing_time_s", "lacey_final", "lacey_final_sd", "dp_over_wa", "bed_height_mm",
                  "largest_agglomerate_share", "cpu_s"):
            if row.get(k) is not None:
                row[k] = "%.4g" % row[k]
    return row


def regime(r, dry, settled_height_mm):
    """the regime of a wet run, against the dry bed (the rules the README states):
       plug              the bed moves as one body: particles leave the column, or the
                         largest agglomerate holds >= 50 % of the bed while dP < 0.7 W/A
                         (the gas lifts a body it does not fluidize: a fluidized bed
                         carries its weight, dP = W/A), or it holds the whole bed
                         (>= 99.5 %) while the mean height is above 5 x the settled one
                         (one body lifted high in the column; added with the map of
                         2026-12-25, where dry walls held such a body at 120-140 mm with
                         dP 1.2 W/A; it changes no class of the map of 2026-12-15)
       defluidized       dP >= 1.3 W/A (the bridges hold the bed, the gas flows through it)
                         or the bed does not expand (mean height < 1.2 x settled)
       mixes like dry    final M >= 0.8 x the dry bed's
       agglomerates that mix slowly   otherwise: fluidized, M below 0.8 x the dry bed's"""
    if r is None:
        return "failed"
    share = r["largest_agglomerate_share"] or 0
    if (r["particles_end"] < 0.9 * int(BED["BED_N"]) or (share >= 0.5 and r["dp_over_wa"] < 0.7)
            or (share >= 0.995 and r["bed_height_mm"] > 5 * settled_height_mm)):
        return "plug"
    if r["dp_over_wa"] >= 1.3 or r["bed_height_mm"] < 1.2 * settled_height_mm:
        return "defluidized"
    if r["lacey_final"] is not None and dry["lacey_final"] is not None and r["lacey_final"] >= 0.8 * dry["lacey_final"]:
        return "mixes like dry"
    return "agglomerates that mix slowly"


def read_rows(path=CSV):
    if not os.path.exists(path):
        return []
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def write_rows(rows, path=CSV, columns=COLUMNS):
    """the dry bed first, then by reading, settling, liquid content (and realisation)"""
    os.makedirs(RESULTS, exist_ok=True)
    key = lambda r: (r["convention"] != "dry", r["convention"], r["settling"], float(r["phi"] or 0),   # noqa: E731
                     int(r.get("realisation") or 0))
    with open(path, "w", newline="") as f:
        w = csv.DictWriter(f, columns)
        w.writeheader()
        for r in sorted(rows, key=key):
            w.writerow({k: ("" if r.get(k) is None else r.get(k)) for k in columns})


def merge_rows(rows, key, path=CSV, columns=COLUMNS, replace_all=False, then=None):
    """rows into the table at path as it is now (another invocation may have added rows
    meanwhile), under its lock: its rows with a key of rows replaced (replace_all: all of
    them); then(), if given, still under the lock (a figure reads a whole table)"""
    import fcntl
    os.makedirs(RESULTS, exist_ok=True)
    with open(path + ".lock", "w") as lk:
        fcntl.flock(lk, fcntl.LOCK_EX)
        mine = {key(r) for r in rows}
        kept = [] if replace_all else [r for r in read_rows(path) if key(r) not in mine]
        write_rows(kept + rows, path, columns)
        if then is not None:
            then()


def table_dry(rows, missing):
    """the dry reference of a table's rows (M at the end, mean height, settled height);
    SystemExit(missing) when it has none"""
    old = [r for r in rows if r["convention"] == "dry"]
    if not old:
        raise SystemExit(missing)
    dry = {k: (float(old[0][k]) if old[0][k] not in ("", None) else None) for k in ("lacey_final", "bed_height_mm")}
    dry["height_start_mm"] = float(old[0]["settled_height_mm"]) if old[0].get("settled_height_mm") else None
    return dry


def leaves_column(r):
    """fewer particles in the column at the last dump than the bed has"""
    return bool(r.get("particles_end")) and int(float(r["particles_end"])) < int(BED["BED_N"])


def figure(rows, path):
    """M at the end (top) and dP / (W/A) (bottom) against phi: a line per reading and
    settling, markers by regime, the dry bed as reference lines"""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, (ax, ax2) = plt.subplots(2, 1, figsize=(10, 7.2), dpi=120, sharex=True,
                                  gridspec_kw=dict(height_ratios=[3, 2]))
    dry = [r for r in rows if r["convention"] == "dry"]
    markers = {"mixes like dry": "o", "agglomerates that mix slowly": "s", "defluidized": "x", "plug": "^", "failed": "."}
    styles = {"dry": "-", "wet": "--"}
    for conv in CONVENTIONS:
        for settling in ("dry", "wet"):
            sel = sorted((r for r in rows if r["convention"] == conv and r["settling"] == settling
                          and r["lacey_final"] not in ("", None)), key=lambda r: float(r["phi"]))
            if not sel:
                continue
            x = [float(r["phi"]) for r in sel]
            line, = ax.plot(x, [float(r["lacey_final"]) for r in sel], styles[settling], lw=1.2,
                            label=f"{conv}, settled {settling}")
            ax2.plot(x, [float(r["dp_over_wa"]) for r in sel], styles[settling], lw=1.2, color=line.get_color())
            for r in sel:
                m = markers.get(r["regime"], ".")
                ax.plot(float(r["phi"]), float(r["lacey_final"]), m, color=line.get_color(), ms=7, mfc="none")
                ax2.plot(float(r["phi"]), float(r["dp_over_wa"]), m, color=line.get_color(), ms=7, mfc="none")
    if dry and dry[0]["lacey_final"] not in ("", None):
        ax.axhline(float(dry[0]["lacey_final"]), color="k", lw=1.5, label="dry bed")
        ax.axhline(0.8 * float(dry[0]["lacey_final"]), color="k", lw=0.8, ls=":", label="0.8 x dry")
        ax2.axhline(float(dry[0]["dp_over_wa"]), color="k", lw=1.5)
    for y in (0.7, 1.3):
        ax2.axhline(y, color="0.5", lw=0.8, ls=":")
    for reg, m in markers.items():
        if reg != "failed":
            ax.plot([], [], m, color="0.3", mfc="none", label=reg)
    ax.set_xscale("log")
    ax2.set_xlabel("liquid content phi (liquid volume / particle volume; group-code: liquid mass / particle mass)")
    ax.set_ylabel("Lacey index M at the end")
    ax2.set_ylabel("dP / (W/A), second half")
    ax2.set_yscale("log")
    # ticks at the regime rules' lines and between: a log axis over 0.3-3 has one decade tick
    from matplotlib.ticker import FixedLocator, NullLocator, ScalarFormatter
    ax2.yaxis.set_major_locator(FixedLocator([0.3, 0.5, 0.7, 1.0, 1.3, 2.0, 3.0]))
    ax2.yaxis.set_minor_locator(NullLocator())
    ax2.yaxis.set_major_formatter(ScalarFormatter())
    gt = rows[0].get("gas_time_s", "") if rows else ""
    ax.set_title(f"Wet-bed regime map: the quickstart bed (4,000 spheres), 1.6 m/s, {gt} s of gas\n"
                 + drag_label(rows), fontsize=10)
    # beside the axes: inside, it covers the runs that mix like dry at the top
    ax.legend(fontsize=7, loc="upper left", bbox_to_anchor=(1.01, 1.0), borderaxespad=0)
    for a_ in (ax, ax2):
        a_.grid(True, which="both", alpha=0.3)
    fig.tight_layout()
    fig.savefig(path)
    plt.close(fig)


def drag_label(rows):
    """the drag the table's runs used, for the figure: one smoothing length, cell values, or mixed"""
    ls = {None if r.get("smoothing_length_m") in ("", None) else float(r["smoothing_length_m"]) for r in rows}
    if ls == {None}:
        return "drag setting not recorded in the table"
    if len(ls) > 1:
        return "runs with different drag settings: see smoothing_length_m in the table"
    length = ls.pop()
    return f"drag smoothed over {1e3 * length:g} mm" if length > 0 else "drag from each particle's cell (no smoothing)"


SHORT = {"mixes like dry": "like dry", "agglomerates that mix slowly": "**agglomerates, slow mixing**",
         "defluidized": "at rest", "plug": "plug", "failed": "failed"}


WHAT = {"printed": "eqs. (14)-(22) as printed: f(h = 0) while overlapping, h^ = h/R, eq. (21)",
        "no-overlap": "no capillary force while the surfaces overlap",
        "bounded-wall": "eq. (21) with -0.012 ln V^ (wall bridge 0.92 x the limit)",
        "dry-walls": "bridges between particles only",
        "group-code": "no force at overlap, half gap h/(2R), liquid as mass fraction (2.5 x the volume)"}


def print_summary(rows):
    """the map as a grid (docs/paper.md): a row per reading and settling, a column per phi"""
    phis = sorted({r["phi"] for r in rows if r["phi"]}, key=float)
    print("| reading (`--convention`) | what it changes | settled | " + " | ".join(f"phi = {p}" for p in phis) + " |")
    print("|---|---|---|" + "---|" * len(phis))
    for conv in CONVENTIONS:
        for settling in ("dry", "wet"):
            cells = []
            for p in phis:
                r = next((r for r in rows if (r["convention"], r["phi"], r["settling"]) == (conv, p, settling)), None)
                if r is None:
                    cells.append("-")
                    continue
                m = "%.2f" % float(r["lacey_final"]) if r["lacey_final"] else "-"
                cells.append(f"{SHORT.get(r['regime'], r['regime'])}: M {m}, dP {float(r['dp_over_wa']):.2f}"
                             + (", leaves the column" if leaves_column(r) else ""))
            head = f"| `{conv}` | {WHAT[conv]} |" if settling == "dry" else "|  |  |"
            print(f"{head} {settling} | " + " | ".join(cells) + " |")
    d = next((r for r in rows if r["convention"] == "dry"), None)
    if d:
        print(f"| dry bed | | dry | M {float(d['lacey_final']):.2f}, dP {float(d['dp_over_wa']):.2f}, "
              f"H {float(d['bed_height_mm']):.0f} mm |" + " |" * (len(phis) - 1))


def print_markdown(rows):
    """the table's rows as a Markdown table, sorted by reading, settling and liquid content"""
    print("| reading | phi | settled | M at the end (scatter) | dP / (W/A) | mean height [mm] | largest agglomerate "
          "| agglomerates | CPU [s] | regime |")
    print("|---|---|---|---|---|---|---|---|---|---|")
    order = {c: i for i, c in enumerate(["dry"] + CONVENTIONS)}
    for r in sorted(rows, key=lambda r: (order.get(r["convention"], 99), r["settling"],
                                         float(r["phi"]) if r["phi"] else 0.0)):
        share = r["largest_agglomerate_share"]
        share = "%.0f %%" % (100 * float(share)) if share else "-"
        m = r["lacey_final"] or "-"
        sd = r["lacey_final_sd"] or "-"
        print(f"| {r['convention']} | {r['phi'] or '-'} | {r['settling']} | {m} ({sd}) | {r['dp_over_wa'] or '-'} "
              f"| {r['bed_height_mm'] or '-'} | {share} | {r['agglomerates'] or '-'} | {r['cpu_s'] or '-'} | {r['regime']}"
              + (f" ({r['particles_end']} of {BED['BED_N']} particles in the column at the last dump)"
                 if leaves_column(r) else "") + " |")


REAL_CSV = os.path.join(RESULTS, "wet-regime-realisations.csv")


def realisations(a):
    """K perturbed copies of the selected cells (and of the dry bed): how far one run of a
    cell can be trusted; the map's own run is realisation 0"""
    cells = ([] if a.no_dry else [("dry", "", "dry")]) + [(c, p, s_) for c in a.only for p in a.phi for s_ in a.settling]
    tasks = [cell + (k,) for cell in cells for k in range(1, a.realisations + 1)]
    with ThreadPoolExecutor(max_workers=a.jobs) as pool:
        done = list(pool.map(lambda t: (t, run_one(a.work, t[0], t[1], t[2], a.gas_time, t[3])), tasks))
    table = read_rows()
    dry = table_dry(table, f"wet_regime --realisations: {CSV} has no dry reference row (run the map first)")
    settled_h = dry["height_start_mm"]
    rows = []
    for (conv, phi, settling, k), (_, run, rc) in done:
        r = evaluate(run, a.gas_time, rc)
        atom, comp = PERTURBATIONS[k - 1]
        row = table_row(r, phi=phi, convention=conv, settling=settling, gas_time_s=a.gas_time, realisation=k,
                        perturbation=f"atom {atom} {comp} 1e-9 m/s at the start")
        row["regime"] = "reference" if conv == "dry" else regime(r, dry, settled_h)
        rows.append(row)
    merge_rows(rows, lambda r: (r["convention"], r["phi"], r["settling"], str(r["realisation"])),
               REAL_CSV, COLUMNS + ["realisation", "perturbation"])
    summarise_realisations(table, dry)
    print(f"[regime] {REAL_CSV} and its .png written")
    return 0


def summarise_realisations(table, dry):
    """every cell's runs, the map's own (realisation 0) and the perturbed ones: printed, and
    drawn into wet-regime-realisations.png"""
    allrows = read_rows(REAL_CSV)
    summary = []
    for conv, phi, settling in sorted({(r["convention"], r["phi"], r["settling"]) for r in allrows}):
        own = [r for r in table if (r["convention"], r["phi"], r["settling"]) == (conv, phi, settling)]
        runs = own + [r for r in allrows if (r["convention"], r["phi"], r["settling"]) == (conv, phi, settling)]
        M = [float(r["lacey_final"]) for r in runs if r.get("lacey_final") not in ("", None)]
        regimes = [r["regime"] for r in runs]
        sd = float(np.std(M, ddof=1)) if len(M) > 1 else float("nan")
        summary.append((conv, phi, settling, M, regimes))
        log(f"[regime] {conv:13s} phi {phi or '-':5s} settled {settling}: M at the end "
            + ", ".join("%.3f" % m for m in M) + f" (mean {np.mean(M):.3f}, sd {sd:.3f}); regimes: "
            + ", ".join(regimes))
    realisations_figure(summary, dry, os.path.splitext(REAL_CSV)[0] + ".png")


def realisations_figure(summary, dry, path):
    """M at the end of every run of each cell (the map's own filled), the 0.8 x dry line"""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(figsize=(max(5, 1.3 * len(summary) + 2), 4.5), dpi=120)
    drys = [M for conv, _, _, M, _ in summary if conv == "dry"]
    if drys:
        ax.axhspan(0.8 * min(drys[0]), 0.8 * max(drys[0]), color="0.85", label="0.8 x the dry runs' range")
    ax.axhline(0.8 * dry["lacey_final"], color="k", lw=0.8, ls=":", label="0.8 x the map's dry run (the rule)")
    for i, (conv, phi, settling, M, regimes) in enumerate(summary):
        for j, m in enumerate(M):
            colour = "C0" if conv != "dry" else "k"
            ax.plot(i, m, "o", color=colour, mfc=colour if j == 0 else "none", ms=7)
    ax.set_xticks(range(len(summary)))
    ax.set_xticklabels([("dry bed" if c == "dry" else f"{c}\nphi {p}, settled {s_}") for c, p, s_, _, _ in summary],
                       fontsize=7)
    ax.set_ylabel("Lacey index M at the end (mean of the last 0.1 s)")
    ax.set_title("Wet regime map: realisations of single cells (filled: the map's own run)", fontsize=10)
    ax.legend(fontsize=7, loc="best")
    ax.grid(True, alpha=0.3)
    fig.tight_layout()
    fig.savefig(path)
    plt.close(fig)


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--jobs", type=int, default=2)
    ap.add_argument("--only", nargs="*", default=CONVENTIONS, choices=CONVENTIONS)
    ap.add_argument("--phi", nargs="*", default=PHIS)
    ap.add_argument("--settling", nargs="*", default=["dry", "wet"], choices=["dry", "wet"])
    ap.add_argument("--work", default=os.path.join(os.getcwd(), "wet-regime"))
    ap.add_argument("--gas-time", type=float, default=0.4)
    ap.add_argument("--no-dry", action="store_true", help="reuse the dry reference of the table")
    ap.add_argument("--realisations", type=int, default=0, choices=range(0, len(PERTURBATIONS) + 1), metavar="K",
                    help="run nothing of the map: K more realisations of the selected cells and of the dry bed, "
                         "each with one particle's start velocity set to 1e-9 m/s, into "
                         "wet-regime-realisations.csv/.png beside the map's own runs")
    ap.add_argument("--reclassify", action="store_true",
                    help="run nothing: evaluate every run of the table again from its folder in --work")
    ap.add_argument("--markdown", action="store_true",
                    help="run nothing: print the table as Markdown (docs/paper.md), one row per run")
    ap.add_argument("--summary", action="store_true",
                    help="run nothing: print the map as a grid in Markdown (reading and settling x phi)")
    ap.add_argument("--plot", action="store_true", help="run nothing: redraw wet-regime.png from wet-regime.csv")
    ap.add_argument("--table", help="with --markdown, --summary or --plot: another table of this script's columns "
                                    "(--plot draws it beside it, as the same name with .png)")
    a = ap.parse_args(argv)
    table = a.table or CSV
    if a.table and not (a.markdown or a.plot or a.summary):
        ap.error("--table goes with --markdown, --summary or --plot (a run writes wet-regime.csv)")
    if a.table and not os.path.isfile(a.table):
        ap.error(f"--table {a.table}: no such file")
    if a.markdown:
        print_markdown(read_rows(table))
        return 0
    if a.summary:
        print_summary(read_rows(table))
        return 0
    if a.plot and os.path.abspath(table) == os.path.abspath(REAL_CSV):
        rows = read_rows()
        summarise_realisations(rows, table_dry(rows, f"wet_regime --plot: {CSV} has no dry reference row"))
        print(f"[regime] {os.path.splitext(REAL_CSV)[0]}.png redrawn from {REAL_CSV} and {CSV}")
        return 0
    if a.plot:
        png = os.path.splitext(table)[0] + ".png"
        figure(read_rows(table), png)
        print(f"[regime] {png} redrawn from {table}")
        return 0
    os.makedirs(a.work, exist_ok=True)
    if a.realisations:
        return realisations(a)
    if a.reclassify:
        tasks = [(r["convention"], r["phi"], r["settling"]) for r in read_rows()]
        rows = []
        def finished(run):
            """0 when the run's log ends as a finished cfdDemFoam does (its exit code is not
            kept), 1 otherwise: a run stopped part way is not classified as complete"""
            log = os.path.join(run, "log.cfdDemFoam")
            if not os.path.exists(log):
                return 1
            text = open(log, errors="replace").read()
            return 0 if "\nEnd\n" in text and "FOAM FATAL" not in text else 1
        done = []
        for t in tasks:
            run = os.path.join(a.work, run_name(*t))
            done.append((t, (None, run, finished(run))))
    else:
        tasks = [] if a.no_dry else [("dry", "", "dry")]
        tasks += [(c, p, s) for c in a.only for p in a.phi for s in a.settling]
        rows = [r for r in read_rows() if (r["convention"], r["phi"], r["settling"]) not in
                {(c, p if c != "dry" else "", s) for c, p, s in tasks}]
        with ThreadPoolExecutor(max_workers=a.jobs) as pool:
            done = list(pool.map(lambda t: (t, run_one(a.work, t[0], t[1], t[2], a.gas_time)), tasks))
    results = {}
    for (conv, phi, settling), (name, run, rc) in done:
        results[(conv, phi, settling)] = evaluate(run, a.gas_time, rc)
    dry = results.get(("dry", "", "dry"))
    if dry is None:
        dry = table_dry(rows, "wet_regime: no dry reference (run without --no-dry)")
    # the settled (dry) bed's height: the dry run's first dump, when the gas comes on
    settled_h = dry.get("height_start_mm") or 0.0
    for (conv, phi, settling), r in results.items():
        row = table_row(r, phi=phi, convention=conv, settling=settling, gas_time_s=a.gas_time,
                        liquid_volume_fraction="" if conv == "dry" else
                        (float(phi) * 2500 / 1000 if conv in BY_WEIGHT else float(phi)))
        row["regime"] = "reference" if conv == "dry" else regime(r, dry, settled_h)
        if conv == "dry" and r is not None:
            row["settled_height_mm"] = "%.4g" % r["height_start_mm"]
        rows.append(row)
        log(f"[regime] {conv:13s} phi {phi:5s} settled {settling}: {row['regime']}  "
            + ", ".join(f"{k} {row.get(k)}" for k in ("lacey_final", "mixing_time_s", "dp_over_wa", "bed_height_mm",
                                                      "largest_agglomerate_share", "agglomerates", "cpu_s")))
    # the rows of this invocation's runs (rows also holds the table's others, as read at the
    # start); --reclassify: the table is these rows
    cell = lambda r: (r["convention"], r["phi"], r["settling"])   # noqa: E731
    merge_rows([r for r in rows if cell(r) in results], cell, replace_all=a.reclassify,
               then=lambda: figure(read_rows(), os.path.join(RESULTS, "wet-regime.png")))
    print(f"[regime] {CSV} and wet-regime.png written")
    return 0


if __name__ == "__main__":
    sys.exit(main())
