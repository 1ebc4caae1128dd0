#!/usr/bin/python3
"""Where a coupled run's time goes: a `perf record` of cfdDemFoam summed by phase.

    perf record -F 999 -g -p $(pgrep cfdDemFoam) -o perf.data -- sleep 60
    profile_summary.py perf.data [--json out.json]

    perf record -F 250 --call-graph dwarf,16384 -o perf.data -- mpirun --oversubscribe -np 2 cfdDemFoam -parallel
    profile_summary.py --mpi-waits perf.data [--json out.json]

Self time per symbol (`perf report --no-children --sort dso,symbol`), grouped into the
phases of docs/performance.md: LIGGGHTS' pair force, neighbour lists, walls, integration,
the implicit coupling force, the coupling library (locate, voidage, smoothing, guard,
exchange) and the gas solver (OpenFOAM). Debian's libraries carry no frame pointers,
so call chains are not used.

--mpi-waits: where a parallel run's ranks sit in MPI (busy-waiting for the other rank or
moving data). Needs a recording with DWARF call chains; each sample whose innermost frame
is in Open MPI is charged to the first frame above it in LIGGGHTS, OpenFOAM or the coupling
library (OpenFOAM's Pstream and libc are looked through), and to its three first such
frames (the call site).
"""
import collections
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
    r = subprocess.run(["perf", "report", "-i", perf_data, "--no-children", "--sort", "dso,symbol", "--stdio", "-g", "none"],
                       stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    if r.returncode != 0:
        sys.exit(f"profile_summary: perf report -i {perf_data} failed (exit {r.returncode}): {r.stderr.strip()[-400:]}")
    out = r.stdout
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
    if sum(shares.values()) <= 0:
        # a report in another format, or of an empty recording: no share is known
        sys.exit(f"profile_summary: perf report -i {perf_data} gave no samples the summary can read")
    return shares, symbols


MPI_LEAF = re.compile(r"mca_|libopen-pal|libopen-rte|libmpi\.")
OWN_CODE = re.compile(r"libliggghts|libcfddem_coupling|libOpenFOAM|libfiniteVolume|libmeshTools|/cfdDemFoam$")


def mpi_waits(perf_data):
    """(samples of cfdDemFoam, samples in MPI, Counter of the first own frame, Counter of the call site)"""
    out = subprocess.run(["perf", "script", "-i", perf_data, "-F", "comm,ip,sym,dso"],
                         stdout=subprocess.PIPE, stderr=subprocess.DEVNULL, text=True).stdout
    n, n_mpi, callers, sites = 0, 0, collections.Counter(), collections.Counter()

    def sample(frames):
        nonlocal n, n_mpi
        n += 1
        if not frames or not MPI_LEAF.search(frames[0][1]):
            return
        n_mpi += 1
        own = [f for f in frames if OWN_CODE.search(f[1])]
        key = own[0][0][:90] if own else "(no frame of LIGGGHTS, OpenFOAM or the coupling)"
        callers[key] += 1
        site = " < ".join(f[0][:60] for f in own[:3]) if own else key
        sites[site] += 1

    frames = None
    for line in out.splitlines():
        if not line.startswith("\t"):
            if frames is not None:
                sample(frames)
            frames = [] if line.startswith("cfdDemFoam") else None
            continue
        m = re.match(r"\t\s*[0-9a-f]+ (.*) \((.*)\)$", line)
        if frames is not None and m:
            frames.append((m.group(1), m.group(2)))
    if frames is not None:
        sample(frames)
    return n, n_mpi, callers, sites


def main_mpi_waits(args):
    n, n_mpi, callers, sites = mpi_waits(args[0])
    if n == 0:
        print(f"profile_summary: no cfdDemFoam samples in {args[0]}")
        return 1
    print("samples of cfdDemFoam %d, in MPI %d (%.1f %%)" % (n, n_mpi, 100.0 * n_mpi / n))
    for what, d in (("first frame above MPI", callers), ("call site", sites)):
        print("\n%s (share of the MPI samples):" % what)
        for k, v in d.most_common(15):
            print("%5.1f %%  %s" % (100.0 * v / max(n_mpi, 1), k))
    if "--json" in args:
        json.dump({"samples": n, "samples_in_mpi": n_mpi, "mpi_percent": 100.0 * n_mpi / n,
                   "by_first_frame_above_mpi": [[v, k] for k, v in callers.most_common(25)],
                   "by_call_site": [[v, k] for k, v in sites.most_common(25)]},
                  open(args[args.index("--json") + 1], "w"), indent=1)
    return 0


def main():
    if len(sys.argv) > 2 and sys.argv[1] == "--mpi-waits":
        return main_mpi_waits(sys.argv[2:])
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
