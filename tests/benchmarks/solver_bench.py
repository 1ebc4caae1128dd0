#!/usr/bin/python3
"""Benchmark (not a test): cost of a cfdDemFoam CFD step against pimpleFoam's.

The paper's bed (cases/templates/bed-64x8x800: 64 x 8 x 800 mm, 16 x 2 x 200
cells), uniform inflow 1.6 m/s, dt = 1e-4 s, the template's schemes and
solvers (PISO, 2 correctors, GAMG to 1e-8, no momentum predictor).  In one
invocation, serially and with mpirun -np 2 (decomposePar simple 1 1 2):

  pimpleFoam          OpenFOAM's own incompressible solver, gas only (baseline)
  cfdDemFoam empty    couplingModel prescribed, eps = 1, Ksl = 0: the same flow
  cfdDemFoam bed      couplingModel prescribedBedSurface: the settled bed of the
                      paper (eps 0.4 up to 42.6 mm, Di Felice Ksl) held fixed

Each run is timed by wall clock for a short and a long number of steps; the
difference over the extra steps is the time per step (start-up cancels).  The
cycle is repeated REPEATS times and the best counts (the machine's 2 cores are
shared).  Writes tests/benchmarks/results/solver.json with
step_time_over_pimpleFoam = step(cfdDemFoam bed)/step(pimpleFoam), serial
(the headline figure; target <= 1.3), the np 2 and empty-column ratios beside
it, and solver.png.

usage: solver_bench.py [--short N] [--long N] [--repeats N]
  env CFDDEM_BUILD (default <repo>/build), CFDDEM_BENCH_WORK (default <build>/benchmarks/solver)
"""
import argparse
import json
import os
import platform
import shutil
import subprocess
import sys
import time

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
BUILD = os.environ.get('CFDDEM_BUILD', os.path.join(ROOT, 'build'))
WORK = os.environ.get('CFDDEM_BENCH_WORK', os.path.join(BUILD, 'benchmarks', 'solver'))
TEMPLATE = os.path.join(ROOT, 'cases', 'templates', 'bed-64x8x800')
RESULTS = os.path.join(ROOT, 'tests', 'benchmarks', 'results')
SOLVER = os.path.join(BUILD, 'bin', 'cfdDemFoam')
DT = 1e-4


def sh(cmd, case, log):
    with open(os.path.join(case, 'log.' + log), 'w') as f:
        rc = subprocess.call(cmd, cwd=case, stdout=f, stderr=subprocess.STDOUT,
                             env=dict(os.environ, PWD=case))
    if rc:
        sys.exit('solver_bench: %s failed in %s (see log.%s)' % (' '.join(cmd), case, log))


def foam_set(case, file, entry, value):
    sh(['foamDictionary', '-entry', entry, '-set', str(value), os.path.join(case, file)],
       case, 'foamDictionary')


def make_case(name):
    case = os.path.join(WORK, name)
    if os.path.exists(case):
        shutil.rmtree(case)
    shutil.copytree(TEMPLATE, case)
    foam_set(case, 'system/controlDict', 'writeInterval', 1e6)   # no output while timed
    cp = 'constant/couplingProperties'
    if name == 'pimpleFoam':
        foam_set(case, 'system/controlDict', 'application', 'pimpleFoam')
        with open(os.path.join(case, 'constant', 'transportProperties'), 'a') as f:
            f.write('\ntransportModel  Newtonian;\n')
        with open(os.path.join(case, 'constant', 'turbulenceProperties'), 'w') as f:
            f.write('FoamFile { version 2.0; format ascii; class dictionary; '
                    'object turbulenceProperties; }\nsimulationType laminar;\n')
        path = os.path.join(case, 'system', 'fvSchemes')
        text = open(path).read().replace(
            'default         none;',
            'default         none;\n    div((nuEff*dev2(T(grad(U))))) Gauss linear;', 1)
        open(path, 'w').write(text)
    elif name == 'cfdDemFoam-bed':
        foam_set(case, cp, 'couplingModel', 'prescribedBedSurface')
    sh(['blockMesh'], case, 'blockMesh')
    sh(['decomposePar', '-force'], case, 'decomposePar')
    return case


def wall_time(case, exe, np_, steps):
    foam_set(case, 'system/controlDict', 'endTime', '%.6g' % (steps * DT))
    cmd = [exe] if np_ == 1 else ['mpirun', '-np', str(np_), '--oversubscribe', exe, '-parallel']
    # every run from time 0: the cases start from their latest time, so the time folders
    # of the last run go, the case's own (serial) and processor*/'s (parallel)
    for d in [''] + [p for p in os.listdir(case) if p.startswith('processor')]:
        for t in os.listdir(os.path.join(case, d)):
            if is_time(t) and float(t) > 0:
                shutil.rmtree(os.path.join(case, d, t))
    t0 = time.perf_counter()
    sh(cmd, case, 'run')
    elapsed = time.perf_counter() - t0
    # a run that did not step from 0 to the end would give a meaningless time
    done = sum(1 for line in open(os.path.join(case, 'log.run')) if line.startswith('Time = '))
    if done != steps:
        sys.exit('solver_bench: %s in %s made %d time steps, not %d (see log.run): no result written'
                 % (' '.join(cmd), case, done, steps))
    return elapsed


def is_time(name):
    try:
        float(name)
        return True
    except ValueError:
        return False


def p_iterations_per_step(case, steps):
    total = 0
    for line in open(os.path.join(case, 'log.run')):
        if 'Solving for p' in line:
            total += int(line.rsplit('No Iterations', 1)[1])
    return total / steps


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument('--short', type=int, default=50)
    ap.add_argument('--long', type=int, default=350)
    ap.add_argument('--repeats', type=int, default=2)
    a = ap.parse_args()
    if not os.access(SOLVER, os.X_OK):
        sys.exit('solver_bench: %s not built' % SOLVER)
    os.makedirs(WORK, exist_ok=True)
    runs = {'pimpleFoam': 'pimpleFoam', 'cfdDemFoam-empty': SOLVER, 'cfdDemFoam-bed': SOLVER}
    cases = {name: make_case(name) for name in runs}
    step, iters = {}, {}
    load0 = os.getloadavg()[0]
    for np_ in (1, 2):
        for name, exe in runs.items():
            best = float('inf')
            for _ in range(a.repeats):
                ts = wall_time(cases[name], exe, np_, a.short)
                tl = wall_time(cases[name], exe, np_, a.long)
                best = min(best, (tl - ts) / (a.long - a.short))
            if not best > 0:
                sys.exit('solver_bench: %s np %d: %.3g s per step from the short and long runs: no result written'
                         % (name, np_, best))
            step[(name, np_)] = best
            iters[(name, np_)] = p_iterations_per_step(cases[name], a.long)
            print('%-18s np %d: %.3f ms per step' % (name, np_, 1e3 * best))
    ratio = {('bed', n): step[('cfdDemFoam-bed', n)] / step[('pimpleFoam', n)] for n in (1, 2)}
    ratio.update({('empty', n): step[('cfdDemFoam-empty', n)] / step[('pimpleFoam', n)] for n in (1, 2)})
    out = {
        'benchmark': 'cfdDemFoam CFD step vs pimpleFoam, paper bed 16 x 2 x 200 cells, dt 1e-4 s, inflow 1.6 m/s',
        'step_time_over_pimpleFoam': round(ratio[('bed', 1)], 3),
        'step_time_over_pimpleFoam_np2': round(ratio[('bed', 2)], 3),
        'empty_column_step_time_over_pimpleFoam': round(ratio[('empty', 1)], 3),
        'empty_column_step_time_over_pimpleFoam_np2': round(ratio[('empty', 2)], 3),
        'target': 1.3,
        'step_time_ms': {'%s_np%d' % (n, p): round(1e3 * t, 3) for (n, p), t in step.items()},
        'gamg_p_iterations_per_step': {'%s_np%d' % (n, p): round(v, 2) for (n, p), v in iters.items()},
        'load_average_1min_at_start_and_end': [round(load0, 2), round(os.getloadavg()[0], 2)],
        'cells': 6400,
        'steps_timed': a.long - a.short,
        'repeats': a.repeats,
        'machine': '%s, %d cores (shared)' % (platform.processor() or platform.machine(), os.cpu_count()),
        'date': time.strftime('%Y-%m-%d %H:%M UTC', time.gmtime()),
    }
    os.makedirs(RESULTS, exist_ok=True)
    with open(os.path.join(RESULTS, 'solver.json'), 'w') as f:
        json.dump(out, f, indent=2)
    print(json.dumps(out, indent=2))
    try:
        import matplotlib
        matplotlib.use('Agg')
        import matplotlib.pyplot as plt
        fig, ax = plt.subplots(figsize=(6, 3.5))
        names = list(runs)
        for k, np_ in enumerate((1, 2)):
            ax.bar([i + 0.38 * k for i in range(3)], [1e3 * step[(n, np_)] for n in names],
                   width=0.36, label='np %d' % np_)
        ax.set_xticks([i + 0.19 for i in range(3)])
        ax.set_xticklabels(names)
        ax.set_ylabel('wall time per CFD step [ms]')
        ax.set_title('16 x 2 x 200 cells: cfdDemFoam bed / pimpleFoam = %.2f (np 1), %.2f (np 2)'
                     % (ratio[('bed', 1)], ratio[('bed', 2)]), fontsize=9)
        ax.legend()
        fig.tight_layout()
        fig.savefig(os.path.join(RESULTS, 'solver.png'), dpi=110)
    except ImportError:
        print('matplotlib missing: no solver.png')


if __name__ == '__main__':
    main()
