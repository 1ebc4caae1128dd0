#!/usr/bin/python3
"""Fluidization curve checks (run by Allrun after the cases):
  fixed bed (U <= 0.85 U_mf,ref): dP against the Di Felice sum at the measured eps (2 %)
      and Ergun at the measured layer eps (printed, reference only);
  fluidized (U >= 1.15 U_mf,ref), averaged over whole cycles of the bed height where it
      slugs (else over the window), with
      the bottom wall's (distributor's) force on the particles F_wall and the fluid force
      on them F_fluid measured in the DEM over the same window (DEM/forces.dat):
      - DEM momentum balance: F_fluid + F_wall = the particles' weight m g (1 %: the
        wall force measured is all the support the fluid does not give);
      - gas-particle closure, model B and A: dP A = F_fluid - rho_f g V_s (0.5 %: the gas
        loses what the particles get);
      - fully fluidized (F_wall < 1 % of W): dP = W/A (2 %), model B and A; a level
        with more wall support is reported with it, not compared with W/A; each model
        needs at least one fully fluidized level;
  U_mf from the curve (fixed-bed fit a U + b U^2 meets the measured plateau) against the
      fixed-bed Di Felice force balance at the measured eps (10 %); Wen & Yu printed;
  --np2: serial and np 2 give the same time-averaged dP and mean bed height (2 %) over the
      bed's statistically steady state, and the window resolves 2 %: dP by 2.5 standard
      errors of the difference (batch means), the bed height by 2.5 standard deviations
      of the difference of two runs, measured on this window by realisations.py
      (results/np2-same-bed.csv); the serial level's closure (0.5 %) and, if fully
      fluidized, dP = W/A (2 %).
Writes fluidization.csv and fluidization.png (--np2 also np2.png: both runs against time)."""
import csv
import math
import os
import statistics
import sys
here = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(os.environ.get("CFDDEM_ROOT") or os.path.join(here, "..", ".."), "tools"))
from cfddem.case import casekit as ck

np2 = "--np2" in sys.argv


def np2_plot(U, a, b, nb, series):
    """np2.png: bed height and dP of both runs against time, the compared window and the
    batch means that give the standard errors.  series: {name: (t, dP, z)}."""
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError as e:
        print("no np2 plot:", e)
        return
    fig, axes = plt.subplots(2, 1, figsize=(8, 5.5), sharex=True)
    for name, colour in (("B-np1", "tab:blue"), ("B-np2", "tab:orange")):
        t, dp_t, z_t = series[name]
        label = "serial" if name == "B-np1" else "np 2"
        for ax, x, scale in ((axes[0], z_t, 1e3), (axes[1], dp_t, 1.0)):
            ax.plot(t, [v * scale for v in x], color=colour, lw=0.4, alpha=0.6, label=label)
            for lo, hi, m in ck.batches(t, x, a, b, nb):
                ax.plot([lo, hi], [m * scale] * 2, color=colour, lw=2)
    for ax in axes:
        ax.axvspan(a, b, color="0.92", zorder=0)
    axes[0].set_ylabel("mean particle height [mm]")
    axes[1].set_ylabel("bed dP [Pa]")
    axes[1].axhline(W, color="k", lw=0.8, ls="--", label=f"W/A {W:.1f} Pa")
    axes[1].set_xlabel("time of gas [s]")
    axes[0].legend(fontsize=8, loc="upper right")
    axes[1].legend(fontsize=8, loc="lower right")
    axes[0].set_title(f"U = {U} m/s: serial vs np 2; grey: the compared window, bars: its {nb} batch means")
    fig.tight_layout()
    fig.savefig(os.path.join(here, "np2.png"), dpi=110)
    print("wrote np2.png")


def height_resolution(a, b, z_serial, z_np2):
    """The --np2 window resolves 2 % in the mean bed height: 2.5 standard deviations of the
    difference of two runs, from the runs of one bed in results/np2-same-bed.csv
    (realisations.py), measured on the same window a-b.  Printed: whether that ensemble's
    unperturbed runs are these two (the runs are deterministic: the same build on the same
    bed gives the same heights)"""
    path = os.path.join(here, "results", "np2-same-bed.csv")
    with open(path) as f:
        rows = list(csv.DictReader(f))
    measured = {(float(r["window_from_s"]), float(r["window_to_s"])) for r in rows}
    same = measured == {(a, b)}
    if not chk.true(f"the compared window {a:g}-{b:g} s is the one whose scatter between runs {path} measured",
                    same, "" if same else f"(it measured {sorted(measured)}: run realisations.py after ./Allrun --np2 and copy its np2-same-bed.csv into results/)"):
        return

    r0 = {r["ranks"]: float(r["height_mm"]) for r in rows if r["realisation"] == "0"}
    this = abs(r0.get("1", 0) - z_serial) < 1e-3 and abs(r0.get("2", 0) - z_np2) < 1e-3
    print(f"      {path}: its unperturbed runs {'are' if this else 'are not'} these two"
          f" ({r0.get('1')}, {r0.get('2')} mm against {z_serial:.4f}, {z_np2:.4f} mm)"
          + ("" if this else ": its scatter was measured with another build or on another settled bed;"
             " realisations.py measures this one's"))
    spread = [statistics.stdev(float(r["height_mm"]) for r in rows if r["ranks"] == k) for k in ("1", "2")]
    diff = math.hypot(*spread)
    chk.true(f"the window resolves a 2 % difference in the mean bed height (2.5 standard deviations of the"
             f" difference of two runs, {len(rows)} runs of one bed: serial {spread[0]:.3f}, np 2 {spread[1]:.3f}"
             f" mm) <= 2 %", 2.5 * diff <= 0.02 * z_serial, f"({2.5 * diff / z_serial * 100:.2f} %)")

chk = ck.Checks()
cases = [l.split() for l in open(os.path.join(here, "cases.txt"))]
first = os.path.join(here, cases[0][0])

# --- independent references at the measured eps (the settled bed, centre binning) --------
W = ck.bed_weight_per_area(first)
Wp = W * ck.RHO_P / (ck.RHO_P - ck.RHO_F)     # the particles' own weight m g per area
P, eps_i, eps, n, h, A = ck.bed_cells(first)
zs = [p[2] for p in P]
H_bed = 2 * sum(zs) / len(zs)
eps_bulk = 1 - sum(4 / 3 * math.pi * p[3] ** 3 for p in P) / (A * H_bed)
U_mf_ref = ck.bisect(lambda U: ck.difelice_bed_dp(first, U) - W, 0.05, 3.0)
U_mf_ergun = ck.bisect(lambda U: ck.ergun_bed_dp(first, U) - W, 0.05, 3.0)
d, g = 0.001, ck.G
Ar = ck.RHO_F * (ck.RHO_P - ck.RHO_F) * g * d ** 3 / ck.MU_F ** 2
U_wy = (math.sqrt(33.7 ** 2 + 0.0408 * Ar) - 33.7) * ck.MU_F / (ck.RHO_F * d)
# the same force balance at eps = 0.40 (reference: 0.581 m/s, Ergun 0.560 m/s)
Vp = 4 / 3 * math.pi * (d / 2) ** 3
w04 = (1 - 0.4) * (ck.RHO_P - ck.RHO_F) * g          # buoyant weight per bed volume
U_04 = ck.bisect(lambda U: ck.difelice_bed_dpdl(U, 0.4, d) - w04, 0.05, 3.0)
U_04e = ck.bisect(lambda U: ck.ergun_dpdl(U, 0.4, d) - w04, 0.05, 3.0)
print(f"bed: {len(P)} particles, 2 x mean height {H_bed * 1e3:.2f} mm, bulk eps {eps_bulk:.4f}, "
      f"mean eps of the particles' cells {sum(eps_i) / len(eps_i):.4f}")
print(f"buoyant weight / area W/A = {W:.2f} Pa")
print(f"U_mf references: Di Felice force balance at the measured eps {U_mf_ref:.4f} m/s, Ergun {U_mf_ergun:.4f} m/s;"
      f" at eps 0.40: Di Felice {U_04:.4f} m/s (reference 0.581), Ergun {U_04e:.4f} (0.560);"
      f" Wen & Yu {U_wy:.4f} m/s (0.537)")

rows = []
series = {}
for name, nprocs in cases:
    case = os.path.join(here, name)
    # the DEM is periodic across the mesh's width: every particle is in the mesh at every
    # coupling (LIGGGHTS' unwrapped positions between re-neighbourings are mapped back)
    outside = [int(l.split()[0]) for l in open(f"{case}/log.cfdDemFoam") if "outside the CFD mesh" in l]
    chk.true(f"[{name}] no particle outside the CFD mesh (periodic DEM)", max(outside, default=0) == 0,
             f"(largest count reported {max(outside, default=0)})")
    model = open(f"{case}/reference.txt").read().split("modelType")[1].split()[0]
    levels = ck.bed_levels(case, cycles=True, details=True, forces=True)
    Umax = max(l[0] for l in levels)
    seen_max, pts = False, []
    for U, dp, zm, (a, b, ncyc), (Fw, Ff) in levels:
        direction = "falling" if seen_max else "rising"
        seen_max = seen_max or U == Umax
        ref = ck.difelice_bed_dp(case, U) if U < 1.5 * U_mf_ref else float("nan")
        erg = ck.ergun_bed_dp(case, U) if U < 1.5 * U_mf_ref else float("nan")
        wall, fluid = Fw / A, Ff / A                    # per base area [Pa]
        rows.append((name, model, int(nprocs), direction, U, dp, zm, a, b, ncyc, ref, erg, W, wall, fluid))
        pts.append((direction, U, dp, zm, ncyc, wall, fluid))
        print(f"[{name}] {direction:7s} U = {U:.3f} m/s: dP = {dp:8.3f} Pa (dP/(W/A) {dp / W:.4f}), mean z "
              f"{zm * 1e3:.3f} mm, averaged {a:.3f}-{b:.3f} s ({ncyc} whole cycles); Di Felice sum {ref:.3f} Pa, "
              f"Ergun {erg:.3f} Pa; per area: wall {wall:.3f} Pa ({wall / W * 100:.2f} % of W), fluid {fluid:.3f} Pa,"
              f" dP/(fluid - rho_f g V_s/A) - 1 = {(dp / (fluid - (Wp - W)) - 1) * 100:+.2f} %")
    series[name] = (model, pts)

SUPPORTED = 0.01      # wall support above this fraction of W: not fully fluidized
if not np2:
    for name, (model, pts) in series.items():
        full = 0
        for direction, U, dp, zm, ncyc, wall, fluid in pts:
            if direction == "rising" and U <= 0.85 * U_mf_ref:
                chk.rel(f"[{name}] fixed bed U = {U} m/s: dP against the Di Felice sum at the measured eps",
                        dp, ck.difelice_bed_dp(os.path.join(here, name), U), 0.02)
                chk.rel(f"[{name}] fixed bed U = {U} m/s: gas-particle closure, dP A against the fluid force"
                        f" on the particles - rho_f g V_s", dp, fluid - (Wp - W), 0.005)
            if U >= 1.15 * U_mf_ref:
                tag = f"[{name}] fluidized U = {U} m/s ({direction})"
                # a slugging bed is averaged over whole cycles (its momentum the same at both
                # ends); a bed expanded steadily has no cycle: the plain window.  Either way
                # the DEM momentum balance below shows the window holds no net acceleration.
                print(f"      {tag}: " + (f"averaged over {ncyc} whole slug cycles" if ncyc else
                                          "no slug cycle in the window (steadily expanded): window average"))
                # LIGGGHTS' gravity acts with rho_p: the fluid force (model B: eq. (9); model A:
                # drag and -V_p grad P, which holds the buoyancy) and the wall carry m g
                chk.rel(f"{tag}: DEM momentum balance, fluid + wall force against the particles' weight",
                        fluid + wall, Wp, 0.01)
                # gas: dP A = F_fluid - rho_f g V_s (dP is net of the whole gas column's weight)
                # (model A: the particles' -V_p grad P from the face pressures of the gas's balance,
                # coupling/pressureGradient)
                closure = fluid - (Wp - W)
                chk.rel(f"{tag}: gas-particle closure, dP A against the fluid force on the particles"
                        f" - rho_f g V_s", dp, closure, 0.005)
                if wall < SUPPORTED * W:
                    full += 1
                    chk.rel(f"{tag}: fully fluidized (wall {wall / W * 100:.2f} % of W): dP against W/A", dp, W, 0.02)
                else:
                    print(f"      {tag}: partly wall-supported, the distributor carries {wall / W * 100:.2f} % of W"
                          f" (>= {SUPPORTED * 100:g} %): dP/(W/A) - 1 = {(dp / W - 1) * 100:+.2f} %, "
                          f"dP/((W - F_wall)/A) - 1 = {(dp / (W - wall) - 1) * 100:+.2f} % (reported, not compared with W/A)")
        chk.true(f"[{name}] at least one fluidized level fully fluidized (wall < {SUPPORTED * 100:g} % of W)",
                 full >= 1, f"({full})")
        # U_mf from the curve: fixed-bed branch (rising, dP < 0.9 plateau) fitted with a U + b U^2
        rise = [(U, dp) for dr, U, dp, *_ in pts if dr == "rising"]
        plateau = [dp for dr, U, dp, _, _, wall, _ in pts if U >= 1.15 * U_mf_ref and wall < SUPPORTED * W]
        # a ladder with two rising velocities below U_mf (by design; the short run gives model A
        # one, for its closure checks) must give the fit: fewer fixed-bed points is a failure
        designed = sum(1 for U, _ in rise if U < 0.9 * U_mf_ref)
        if designed < 2:
            print(f"[{name}] {designed} rising velocity below U_mf in this ladder: no U_mf fit")
            continue
        if not chk.true(f"[{name}] fully fluidized levels above 1.15 U_mf for the plateau", len(plateau) >= 1,
                        f"({len(plateau)})"):
            continue
        Pm = sum(plateau) / len(plateau)
        fix = [(U, dp) for U, dp in rise if dp < 0.9 * Pm]
        if not chk.true(f"[{name}] the {designed} rising velocities below U_mf are fixed-bed points "
                        f"(dP < 0.9 plateau) for the U_mf fit", len(fix) >= designed, f"({len(fix)})"):
            continue
        s11 = sum(U ** 2 for U, _ in fix); s12 = sum(U ** 3 for U, _ in fix); s22 = sum(U ** 4 for U, _ in fix)
        r1 = sum(U * dp for U, dp in fix); r2 = sum(U * U * dp for U, dp in fix)
        det = s11 * s22 - s12 * s12
        a_, b_ = (r1 * s22 - r2 * s12) / det, (s11 * r2 - s12 * r1) / det
        U_mf = (-a_ + math.sqrt(a_ * a_ + 4 * b_ * Pm)) / (2 * b_)
        print(f"[{name}] fixed-bed fit dP = {a_:.2f} U + {b_:.2f} U^2 over {len(fix)} points, plateau {Pm:.2f} Pa")
        chk.rel(f"[{name}] U_mf from the curve against the Di Felice force balance at the measured eps",
                U_mf, U_mf_ref, 0.10)
        print(f"[{name}] U_mf from the curve {U_mf:.4f} m/s; Wen & Yu {U_wy:.4f} m/s ({(U_mf / U_wy - 1) * 100:+.1f} %)")
        series[name] = (model, pts, U_mf)
else:
    # the bed after its start-up slugging (skip), statistically steady: the two runs are
    # different realisations, so the window must resolve 2 %: the standard error of each
    # mean from batch means, and 2.5 standard errors of the difference within the tolerance
    # (the bed height is intermittent: rare bursts of the whole 1-D bed)
    runs, series_np2 = {}, {}
    for name in ("B-np1", "B-np2"):
        t, dp_t, z_t, levels = ck.bed_series(os.path.join(here, name))
        (U, d, skip), = levels
        runs[name] = (U, skip, d, ck.batch_means(t, dp_t, skip, d), ck.batch_means(t, z_t, skip, d))
        series_np2[name] = (t, dp_t, z_t)
    U, a, b, (dp1, se_dp1, nb), (z1, se_z1, _) = runs["B-np1"]
    _, _, _, (dp2, se_dp2, _), (z2, se_z2, _) = runs["B-np2"]
    for what, v1, e1, v2, e2, unit in (("dP", dp1, se_dp1, dp2, se_dp2, "Pa"),
                                       ("mean bed height", z1 * 1e3, se_z1 * 1e3, z2 * 1e3, se_z2 * 1e3, "mm")):
        se = math.hypot(e1, e2)
        print(f"U = {U} m/s, {a:g}-{b:g} s ({nb} batches): {what} serial {v1:.4f} +- {e1:.4f} {unit}, "
              f"np 2 {v2:.4f} +- {e2:.4f} {unit} (standard errors); difference {(v2 - v1) / v1 * 100:+.2f} % "
              f"= {(v2 - v1) / se:+.2f} standard errors")
        # 2 % >= 2.5 standard errors: two statistically equal runs differ by more than
        # 2 % with a probability of 1.2 %.  The bed height's batch means understate its
        # scatter when the window holds few of the rare bursts (0.008 mm in a run with one
        # burst, 0.035-0.046 mm between runs of one bed): its resolution is the scatter
        # between runs, measured on this window (realisations.py, the committed ensemble)
        if what == "dP":
            chk.true(f"U = {U} m/s: the window resolves a 2 % difference in the {what} (2.5 standard errors of"
                     f" the difference <= 2 %)", 2.5 * se <= 0.02 * abs(v1), f"({2.5 * se / abs(v1) * 100:.2f} %)")
        else:
            print(f"      (2.5 batch-mean standard errors of the difference: {2.5 * se / abs(v1) * 100:.2f} %;"
                  " not the resolution, see below)")
            height_resolution(a, b, v1, v2)
        chk.rel(f"U = {U} m/s: time-averaged {what}, np 2 (DEM x-split, CFD z-split) against serial", v2, v1, 0.02)
    np2_plot(U, a, b, nb, series_np2)
    (_, _, _, _, (wall1, fluid1)), = ck.bed_levels(os.path.join(here, "B-np1"), details=True, forces=True)
    wall1, fluid1 = wall1 / A, fluid1 / A
    chk.rel(f"U = {U} m/s: serial gas-particle closure, dP A against the fluid force - rho_f g V_s",
            dp1, fluid1 - (Wp - W), 0.005)
    if wall1 < SUPPORTED * W:
        chk.rel(f"U = {U} m/s: serial, fully fluidized (wall {wall1 / W * 100:.2f} % of W): dP against W/A",
                dp1, W, 0.02)
    else:
        print(f"      U = {U} m/s: serial partly wall-supported, the distributor carries {wall1 / W * 100:.2f} %"
              f" of W: dP/(W/A) - 1 = {(dp1 / W - 1) * 100:+.2f} % (reported, not compared with W/A)")

with open(os.path.join(here, "fluidization.csv"), "w") as f:
    f.write("case,modelType,ranks,direction,U_m_s,dP_Pa,mean_z_m,avg_from_s,avg_to_s,whole_cycles,"
            "DiFelice_sum_Pa,Ergun_Pa,W_over_A_Pa,wall_force_per_A_Pa,fluid_force_per_A_Pa\n")
    for r in rows:
        f.write(",".join(f"{v:.6g}" if isinstance(v, float) else str(v) for v in r) + "\n")
try:
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(figsize=(6.5, 4.5))
    Us = [0.02 * k for k in range(1, 76)]
    Uf = [u for u in Us if u <= 1.5 * U_mf_ref]
    ax.plot(Uf, [ck.difelice_bed_dp(first, u) for u in Uf], "k-", lw=1, label="fixed bed: Di Felice sum, measured eps")
    ax.plot(Uf, [ck.ergun_bed_dp(first, u) for u in Uf], "k--", lw=1, label="fixed bed: Ergun, measured eps")
    ax.axhline(W, color="gray", lw=1, label=f"W/A = {W:.1f} Pa")
    ax.axvline(U_mf_ref, color="gray", ls=":", lw=1, label=f"U_mf Di Felice balance {U_mf_ref:.3f} m/s")
    ax.axvline(U_wy, color="gray", ls="-.", lw=1, label=f"U_mf Wen & Yu {U_wy:.3f} m/s")
    style = {"rising": "o", "falling": "v"}
    series_names = list(series)
    for name, s in series.items():
        for direction in ("rising", "falling"):
            q = [(U, dp) for dr, U, dp, *_ in s[1] if dr == direction]
            if q:
                ax.plot(*zip(*q), style[direction], mfc="none" if direction == "falling" else None,
                        label=f"{name} (model {s[0]}) {direction}")
        q = [(U, W - wall) for dr, U, dp, _, _, wall, _ in s[1] if U >= 1.15 * U_mf_ref]
        if q:
            ax.plot(*zip(*q), "k+", ms=7, label="(W - F_wall)/A, wall force measured" if name == series_names[0] else None)
    ax.set_xlabel("superficial gas velocity U [m/s]")
    ax.set_ylabel("bed pressure drop dP [Pa]")
    ax.set_ylim(0, 1.35 * W)
    ax.set_title(f"{len(P)} spheres 1 mm, 8 x 8 mm periodic column")
    ax.legend(fontsize=7, loc="lower right")
    fig.tight_layout()
    fig.savefig(os.path.join(here, "fluidization.png"), dpi=110)
    print("wrote fluidization.csv, fluidization.png")
except Exception as e:
    print("no plot:", e)
chk.done()
