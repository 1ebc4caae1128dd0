#!/usr/bin/python3
"""Packed bed: measured dP against the Di Felice sum at the measured eps (2 %) and Ergun (15 %)."""
import os
import sys
here = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(os.environ.get("CFDDEM_ROOT") or os.path.join(here, "..", ".."), "tools"))
from cfddem.case import casekit as ck

case = os.path.join(here, "bed")
chk = ck.Checks()
P, eps_i, eps, n, h, A = ck.bed_cells(case)
bulk = [e for e in eps.values()]
print(f"packed bed: {len(P)} particles, cell eps in the bed {min(bulk):.3f} ... {max(bulk):.3f}")
for U, dp, _ in ck.bed_levels(case):
    ref = ck.difelice_bed_dp(case, U)
    erg = ck.ergun_bed_dp(case, U)
    print(f"U = {U} m/s: dP = {dp:.3f} Pa, Di Felice sum {ref:.3f} Pa, Ergun {erg:.3f} Pa")
    chk.rel(f"U = {U} m/s: dP against the Di Felice sum at the measured eps", dp, ref, 0.02)
    chk.rel(f"U = {U} m/s: dP against Ergun at the measured eps", dp, erg, 0.15)
chk.done()
