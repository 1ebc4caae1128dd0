"""Shared helpers of the `solver` tests: copy a case into the test's scratch
folder, mesh it, run cfdDemFoam (serial or decomposed), and report checks."""
import os
import shutil
import subprocess
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.environ.get('CFDDEM_ROOT', os.path.abspath(os.path.join(HERE, '..', '..')))
BUILD = os.environ.get('CFDDEM_BUILD', os.path.join(ROOT, 'build'))
WORK = os.environ.get('CFDDEM_TEST_WORK', os.getcwd())
SOLVER = os.path.join(BUILD, 'bin', 'cfdDemFoam')
TEMPLATE = os.path.join(ROOT, 'cases', 'templates', 'bed-64x8x800')

_failures = []


def case_dir(name, source):
    """Fresh copy of `source` (a case folder) at WORK/name."""
    dst = os.path.join(WORK, name)
    if os.path.exists(dst):
        shutil.rmtree(dst)
    shutil.copytree(source, dst)
    return dst


def run(cmd, case, log):
    """Run cmd in case, output to case/log.<log>; stop the test on failure."""
    path = os.path.join(case, 'log.' + log)
    with open(path, 'w') as f:
        rc = subprocess.call(cmd, cwd=case, stdout=f, stderr=subprocess.STDOUT,
                             env=dict(os.environ, PWD=case))
    if rc != 0:
        tail = open(path).read()[-3000:]
        sys.exit('FAIL: %s exited with %d in %s\n%s' % (' '.join(cmd), rc, case, tail))
    return path


def set_entry(case, file, entry, value):
    """foamDictionary -entry <entry> -set <value> <file> (OpenFOAM's own editor)."""
    run(['foamDictionary', '-entry', entry, '-set', str(value), os.path.join(case, file)],
        case, 'foamDictionary')


def get_entry(case, file, entry):
    """foamDictionary -entry <entry> -value <file>: the entry's value as text."""
    path = run(['foamDictionary', '-entry', entry, '-value', os.path.join(case, file)], case, 'foamDictionary')
    return open(path).read().strip()


def mesh(case):
    run(['blockMesh'], case, 'blockMesh')


def solve(case, np_=1, log='cfdDemFoam'):
    if not os.access(SOLVER, os.X_OK):
        sys.exit('FAIL: %s not built' % SOLVER)
    if np_ == 1:
        return run([SOLVER], case, log)
    set_entry(case, 'system/decomposeParDict', 'numberOfSubdomains', np_)
    run(['decomposePar', '-force'], case, 'decomposePar')
    run(['mpirun', '-np', str(np_), '--oversubscribe', SOLVER, '-parallel'], case, log)
    run(['reconstructPar', '-latestTime'], case, 'reconstructPar')
    return os.path.join(case, 'log.' + log)


def check(name, value, reference, tol, relative=True):
    """Print one figure against its reference; remember failures."""
    err = abs(value - reference) / abs(reference) if relative else abs(value - reference)
    ok = err <= tol
    kind = 'rel' if relative else 'abs'
    print('%-58s %14.6g  ref %14.6g  %s err %.3g (tol %.3g)  %s'
          % (name, value, reference, kind, err, tol, 'ok' if ok else 'FAIL'))
    if not ok:
        _failures.append(name)
    return ok


def check_below(name, value, bound):
    ok = value <= bound
    print('%-58s %14.6g  bound %12.6g  %s' % (name, value, bound, 'ok' if ok else 'FAIL'))
    if not ok:
        _failures.append(name)
    return ok


def check_same(name, value, reference):
    """Print a non-numeric outcome against its reference; remember a mismatch."""
    ok = value == reference
    print('%-58s %s  %s' % (name, value, 'ok' if ok else 'FAIL (expected %s)' % (reference,)))
    if not ok:
        _failures.append(name)
    return ok


def finish():
    if _failures:
        print('FAILED: ' + ', '.join(_failures))
        sys.exit(1)
    print('all checks passed')
