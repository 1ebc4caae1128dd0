#!/usr/bin/python3
"""Fluidization curve: dP against the inlet superficial velocity U for 1000 of the
paper's spheres (1 mm, 2500 kg/m3; gas 1.205 kg/m3, 1.8e-5 Pa s) in an 8 x 8 mm
column, periodic across x and y (no side walls), gas in 1 mm layers (1-D).
The bed settles with LIGGGHTS alone (DEM/in.settle, 0.15 s), then each coupled
case starts from that restart and steps U up (and down).

usage: setup.py [--short] [--np2]
  (full)   B: rising 0.1 ... 1.1 m/s and falling back to 0.2; A: rising
  --short  B: 0.2, 0.4, 0.5 (fixed bed), 0.9 (fluidized, 3 s: the last 1.5 s averaged);
           A: 0.3, 0.9
  --np2    the fluidized level of B serial and under mpirun -np 2 (LIGGGHTS
           processors 2 1 1 = split in x, OpenFOAM simple (1 1 2) = split in z)
Writes cases.txt: one line per case, "<folder> <ranks>"."""
import os
import sys
here = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(os.environ.get("CFDDEM_ROOT") or os.path.join(here, "..", ".."), "tools"))
from cfddem.case import casekit as ck

BED = dict(N=1000, Lx=0.008, Ly=0.008, H=0.1)
short, np2 = "--short" in sys.argv, "--np2" in sys.argv
fixed = 0.03                    # s per fixed-bed level (the gas settles in a few steps)
fluid = (0.8, 0.15)             # s per fluidized level, the first 0.15 s left out
if np2:
    fluid = (9.5, 1.5)         # 1.5 s of start-up slugging left out, then 8 s: resolves 2 % (check.py)
rising = [(u, fixed) for u in (0.1, 0.2, 0.3, 0.4, 0.5, 0.55)] + [(u,) + fluid for u in (0.7, 0.9, 1.1)]
falling = [(0.9, 0.4, 0.1), (0.7, 0.4, 0.1), (0.6, 0.2, 0.15), (0.5, 0.05), (0.4, fixed), (0.3, fixed),
           (0.2, fixed)]
if np2:
    cases = {"B-np1": ("B", [(0.9,) + fluid], 1), "B-np2": ("B", [(0.9,) + fluid], 2)}
elif short:
    # straight from the fixed bed to 0.9 m/s the 1-D bed slugs for about 1.5 s (the
    # distributor's share of W then scatters around 1 %); the level is averaged after that,
    # over 1.5 s (windows of 0.5 s of the steady bed scatter up to 0.97 %, of 1.5 s 0.72 %)
    settled = (3.0, 1.5)
    cases = {"B": ("B", [(0.2, fixed), (0.4, fixed), (0.5, fixed), (0.9,) + settled], 1),
             "A": ("A", [(0.3, fixed), (0.9,) + settled], 1)}
else:
    cases = {"B": ("B", rising + falling, 1), "A": ("A", rising, 1)}

ck.bed_settle(os.path.join(here, "DEM"), settle=0.15, periodic=True, **BED)
with open(os.path.join(here, "cases.txt"), "w") as f:
    for name, (model, levels, nprocs) in cases.items():
        case = os.path.join(here, name)
        ck.bed_case(case, cell=0.001, lateral=(1, 1), levels=levels, modelType=model, nprocs=nprocs,
                    dem_split="2 1 1", cfd_split="(1 1 2)", restart="../DEM/settled.restart",
                    periodic=True, forces=True, **BED)
        f.write(f"{name} {nprocs}\n")
