#!/usr/bin/python3
"""Fixed packed bed: 2000 of the paper's spheres settle (DEM alone, 0.25 s) in a
1-D column of 1 mm cell layers (one cell across), then the DEM is frozen (no integration) and gas
enters at superficial velocities 0.1, 0.2, 0.3 m/s.   usage: setup.py [--short]"""
import os
import sys
here = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(os.environ.get("CFDDEM_ROOT") or os.path.join(here, "..", ".."), "tools"))
from cfddem.case import casekit as ck

short = "--short" in sys.argv
levels = ((0.1, 0.01), (0.3, 0.01)) if short else ((0.1, 0.02), (0.2, 0.02), (0.3, 0.02))
ck.bed_case(os.path.join(here, "bed"), frozen=True, levels=levels, avg_from=0.5, lateral=(1, 1), cell=0.001)
