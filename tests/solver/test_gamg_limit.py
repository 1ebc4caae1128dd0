#!/usr/bin/python3
"""OpenFOAM v1912's GAMG with processorAgglomerator and mergeLevels 2 on few cells a rank.

The bed cases' pressure solver gathers its coarsest level on the first rank
(processorAgglomerator masterCoarsest) and coarsens two levels at once (mergeLevels 2).
OpenFOAM v1912 stops in the first pressure solve with that pair ("Attempt to cast type
processor to type GAMGInterface", or a segmentation fault) when a rank holds few cells, and
cfdDemFoam refuses a decomposition below 40 x nCellsInCoarsestLevel cells a rank
(coupling/liggghts/startupChecks.C).  This test runs OpenFOAM's own icoFoam on a box of
4 x 2 x nz cells cut in two (2 x 2 x nz a rank) with those settings, and asserts that the
rule's boundary is where OpenFOAM's behaviour changes: at 40 x n cells a rank it runs, below
it (here 3/4 of it) it stops with the cast error or a segmentation fault, for n = 10 (the
default) and 20.  Should another OpenFOAM build move the limit, the rule must move with it.
Then cfdDemFoam on the same meshes (8 particles, 2 couplings) must refuse the points where
icoFoam fails, naming system/fvSolution and the cells a rank, and run the others.

    test_gamg_limit.py [--csv PATH]    PATH: every run's cells a rank, n and outcome
"""
import csv
import os
import shutil
import subprocess
import sys
import tempfile

HEADER = "FoamFile { version 2.0; format ascii; class %s; object %s; }\n"
# (cells a rank, nCellsInCoarsestLevel, OpenFOAM must run): the rule is 40 x n
POINTS = [(300, 10, False), (400, 10, True), (600, 20, False), (800, 20, True)]


def write(path, text):
    os.makedirs(os.path.dirname(path), exist_ok=True)
    with open(path, "w") as f:
        f.write(text)


def box_case(case, nz, coarsest):
    """a closed box with a moving lid (icoFoam), 4 x 2 x nz cells of 1 cm, cut (2 1 1)"""
    write(f"{case}/system/blockMeshDict", HEADER % ("dictionary", "blockMeshDict") + f"""
convertToMeters 0.01;
vertices ((0 0 0) (4 0 0) (4 2 0) (0 2 0) (0 0 {nz}) (4 0 {nz}) (4 2 {nz}) (0 2 {nz}));
blocks (hex (0 1 2 3 4 5 6 7) (4 2 {nz}) simpleGrading (1 1 1));
boundary (lid {{ type wall; faces ((4 5 6 7)); }}
          walls {{ type wall; faces ((0 3 2 1) (0 4 7 3) (2 6 5 1) (1 5 4 0) (3 7 6 2)); }});
""")
    write(f"{case}/system/controlDict", HEADER % ("dictionary", "controlDict") + """
application icoFoam; startFrom startTime; startTime 0; stopAt endTime; endTime 0.003;
deltaT 0.001; writeControl timeStep; writeInterval 100; writeFormat ascii; writePrecision 6;
""")
    write(f"{case}/system/fvSchemes", HEADER % ("dictionary", "fvSchemes") + """
ddtSchemes { default Euler; } gradSchemes { default Gauss linear; }
divSchemes { default none; div(phi,U) Gauss linear; }
laplacianSchemes { default Gauss linear corrected; } interpolationSchemes { default linear; }
snGradSchemes { default corrected; }
""")
    write(f"{case}/system/fvSolution", HEADER % ("dictionary", "fvSolution") + f"""
solvers
{{
    p {{ solver GAMG; smoother DIC; processorAgglomerator masterCoarsest; mergeLevels 2;
        nCellsInCoarsestLevel {coarsest}; tolerance 1e-6; relTol 0.05; }}
    pFinal {{ $p; relTol 0; }}
    U {{ solver smoothSolver; smoother symGaussSeidel; tolerance 1e-5; relTol 0; }}
}}
PISO {{ nCorrectors 2; nNonOrthogonalCorrectors 0; pRefCell 0; pRefValue 0; }}
""")
    write(f"{case}/system/decomposeParDict", HEADER % ("dictionary", "decomposeParDict")
          + "numberOfSubdomains 2;\nmethod simple;\ncoeffs { n (2 1 1); }\n")
    write(f"{case}/constant/transportProperties", HEADER % ("dictionary", "transportProperties")
          + "nu 0.01;\n")
    write(f"{case}/0/U", HEADER % ("volVectorField", "U") + """
dimensions [0 1 -1 0 0 0 0]; internalField uniform (0 0 0);
boundaryField { lid { type fixedValue; value uniform (0.01 0 0); } walls { type noSlip; } }
""")
    write(f"{case}/0/p", HEADER % ("volScalarField", "p") + """
dimensions [0 2 -2 0 0 0 0]; internalField uniform 0;
boundaryField { lid { type zeroGradient; } walls { type zeroGradient; } }
""")


def coupled_case(case, nz, coarsest):
    """the same box and pressure solver for cfdDemFoam: 8 spheres at rest, two couplings"""
    sys.path.insert(0, os.path.join(os.environ["CFDDEM_ROOT"], "tools"))
    from cfddem.case import casekit as ck
    hi = (0.04, 0.02, 0.01 * nz)
    ck.box_case(case, (0, 0, 0), hi, (4, 2, nz), deltaT=1e-4, endTime=2e-4,
                coupling=dict(demScript="in.liggghts", couplingInterval=10, voidage="centre", modelType="B"))
    with open(f"{case}/system/fvSolution") as f:
        text = f.read()
    gamg = ("p { solver GAMG; smoother DIC; processorAgglomerator masterCoarsest; mergeLevels 2; "
            f"nCellsInCoarsestLevel {coarsest}; tolerance 1e-10; relTol 0; }}")
    assert "p { solver PCG; preconditioner DIC; tolerance 1e-10; relTol 0; }" in text
    write(f"{case}/system/fvSolution",
          text.replace("p { solver PCG; preconditioner DIC; tolerance 1e-10; relTol 0; }", gamg))
    write(f"{case}/in.liggghts", ck.dem_header((0, 0, 0), hi, 1e-5, 10) + """lattice sc 0.004 origin 0.5 0.5 0.5
region pts block 0.001 0.009 0.001 0.009 0.001 0.009 units box
create_atoms 1 region pts units box
set group all diameter 0.001 density 2500
""")
    write(f"{case}/system/decomposeParDict", HEADER % ("dictionary", "decomposeParDict")
          + "numberOfSubdomains 2;\nmethod simple;\ncoeffs { n (2 1 1); }\n")


def run(cmd, case, log, timeout=120):
    with open(os.path.join(case, log), "w") as f:
        try:
            return subprocess.run(cmd, cwd=case, stdout=f, stderr=subprocess.STDOUT, timeout=timeout).returncode
        except subprocess.TimeoutExpired:
            return "timeout"


def main():
    path = sys.argv[sys.argv.index("--csv") + 1] if "--csv" in sys.argv else None
    work = tempfile.mkdtemp(prefix="cfddem-gamg-limit-")
    rows, failed = [], 0
    for per_rank, coarsest, must_run in POINTS:
        case = os.path.join(work, f"cells{per_rank}_n{coarsest}")
        box_case(case, per_rank // 4, coarsest)
        ok = run(["blockMesh"], case, "log.blockMesh") == 0 and run(["decomposePar"], case, "log.decomposePar") == 0
        rc = run(["mpirun", "-np", "2", "icoFoam", "-parallel"], case, "log.icoFoam") if ok else "no mesh"
        log = open(os.path.join(case, "log.icoFoam"), errors="replace").read() if ok else ""
        if rc == 0 and "End" in log:
            outcome = "runs"
        elif "Attempt to cast type processor to type GAMGInterface" in log:
            outcome = "cast error"
        elif "Segmentation fault" in log or "signal 11" in log:
            outcome = "segmentation fault"
        else:
            outcome = f"fails otherwise (exit {rc})"    # neither of the two: not this limit
        good = outcome == "runs" if must_run else outcome in ("cast error", "segmentation fault")
        failed += not good
        print(f"{'ok  ' if good else 'FAIL'} {per_rank} cells a rank, nCellsInCoarsestLevel {coarsest}: "
              f"OpenFOAM {outcome}; expected {'runs' if must_run else 'the cast error or a segmentation fault'}",
              flush=True)
        # cfdDemFoam's own start-up check on the same mesh and pressure solver
        cc = os.path.join(work, f"coupled_cells{per_rank}_n{coarsest}")
        coupled_case(cc, per_rank // 4, coarsest)
        ok = run(["blockMesh"], cc, "log.blockMesh") == 0 and run(["decomposePar"], cc, "log.decomposePar") == 0
        rc = run(["mpirun", "-np", "2", "cfdDemFoam", "-parallel"], cc, "log.cfdDemFoam") if ok else "no mesh"
        log = open(os.path.join(cc, "log.cfdDemFoam"), errors="replace").read() if ok else ""
        refused = rc == 1 and "system/fvSolution" in log and f"gives a rank {per_rank} cells" in log \
            and "cfdDem timing" not in log
        ran = rc == 0 and "couplings 2" in log
        rule = "runs" if ran else ("refused by cfdDemFoam" if refused else f"fails (exit {rc})")
        good = ran if must_run else refused
        failed += not good
        print(f"{'ok  ' if good else 'FAIL'} {per_rank} cells a rank, nCellsInCoarsestLevel {coarsest}: "
              f"cfdDemFoam {rule}; expected {'runs' if must_run else 'refused at start, naming system/fvSolution'}",
              flush=True)
        rows.append(dict(cells_per_rank=per_rank, nCellsInCoarsestLevel=coarsest, openfoam=outcome,
                         cfddem_rule=rule))
    if path:
        with open(path, "w", newline="") as f:
            w = csv.DictWriter(f, fieldnames=list(rows[0]))
            w.writeheader()
            w.writerows(rows)
        print("wrote", path)
    if failed:
        print("kept", work)
    else:
        shutil.rmtree(work, ignore_errors=True)
    print(f"{failed} failure(s)")
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
