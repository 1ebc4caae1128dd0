#!/usr/bin/python3
"""Where a coupled run's time goes: a `perf record` of cfdDemFoam summed by phase.

    perf record -F 999 -g -p $(pgrep cfdDemFoam) -o perf.data -- sleep 60
    profile_summary.py perf.data [--json out.json]

Self time per symbol (`perf report --no-children --sort dso,symbol`), grouped into the
phases of docs/performance.md: LIGGGHTS' pair force, neighbour lists, walls, integration,
the implicit coupling force, the coupling library (locate, voidage, smoothing, guard,
exchange) and the gas solver (OpenFOAM). Debian's libraries carry no frame pointers,
so call chains are not used.
"""
import json
import re
import subprocess
import sys

# (phase, regular expression on "dso symbol"), first match wins
PHASES = [
    ("DEM: pair force", r"PairStyles::Granular|surfacesIntersect|surfacesClose|PairGran|compute_force.*Pair|NormalModel|TangentialModel|CohesionModel"),
    ("DEM: neighbour lists", r"Neighbor::|NeighList|bin_atoms|coord2bin|check_distance|FixContactHistory|FixNeighlist"),
    ("DEM: walls", r"FixWallGran|PrimitiveWall|Walls::Granular"),
    ("DEM: integration", r"FixNVESphere"),
    ("DEM: gravity", r"FixGravity"),
    ("DEM: implicit coupling force", r"FixCfdCouplingForceImplicit"),
    ("DEM: other fixes, communication, output", r"libliggghts|Comm|Dump|Thermo|Fix"),
    ("coupling: guard", r"couplingGuard"),
    ("coupling: locate", r"particleLocator|findInLattice|insideOneBox|findCell|findTetrahedron|cellPointWeight|tetIndices|TetDecomposition|tetWeights|tetrahedron<"),
    ("coupling: voidage and smoothing", r"Voidage|voidage|smoothing|Smoothing|diffusion"),
    ("coupling: exchange and force", r"libcfddem_coupling|particleExchange|liggghtsCoupling|manyToMany"),
    ("gas: linear solvers", r"GAMG|Smoother|lduMatrix|PCG|PBiCG|DIC|DILU|Agglomeration|lduAddressing"),
    ("gas: other OpenFOAM", r"libOpenFOAM|libfiniteVolume|libmeshTools|cfdDemFoam"),
    ("MPI", r"libmpi|libopen-pal|libopen-rte|mca_"),
    ("libc, libm, other", r"."),
]


def summary(perf_data):
    out = subprocess.run(["perf", "report", "-i", perf_data, "--no-children", "--sort", "dso,symbol", "--stdio", "-g", "none"],
                         stdout=subprocess.PIPE, stderr=subprocess.DEVNULL, text=True).stdout
    shares, symbols = {p: 0.0 for p, _ in PHASES}, {p: [] for p, _ in PHASES}
    for line in out.splitlines():
        m = re.match(r"\s+([\d.]+)%\s+(\S+)\s+\[.\]\s+(.*?)\s*$", line)
        if not m:
            continue
        share, dso, sym = float(m.group(1)), m.group(2), m.group(3)
        key = dso + " " + sym
        for phase, rx in PHASES:
            if re.search(rx, key):
                shares[phase] += share
                symbols[phase].append((share, sym[:90]))
                break
    return shares, symbols


def main():
    if len(sys.argv) < 2:
        print(__doc__)
        return 2
    shares, symbols = summary(sys.argv[1])
    for phase, _ in PHASES:
        top = ", ".join("%s %.1f" % (s, v) for v, s in sorted(symbols[phase], reverse=True)[:3])
        print("%-42s %5.1f %%   %s" % (phase, shares[phase], top))
    if "--json" in sys.argv:
        json.dump({"shares_percent": shares, "top_symbols": {p: sorted(v, reverse=True)[:5] for p, v in symbols.items()}},
                  open(sys.argv[sys.argv.index("--json") + 1], "w"), indent=1)
    return 0


if __name__ == "__main__":
    sys.exit(main())
