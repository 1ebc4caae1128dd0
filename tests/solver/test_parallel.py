#!/usr/bin/python3
"""Serial = parallel: the paper's bed (cases/templates/bed-64x8x800) with a
moving bed surface (prescribedBedSurface, Di Felice Ksl) that crosses the
processor boundaries, run serially, with `mpirun -np 2 cfdDemFoam -parallel`
(the template's cut, 2 x 1 x 1) and with -np 4 (2 x 1 x 2: the boundaries
meet at an edge, and the pressure's coarsest level, gathered on the first
rank, comes from three others). After 50 CFD steps U, p and the voidfraction
agree to solver tolerance (p solved to 1e-11): max |difference| <= 1e-8 of
the field's range.

The same runs have OpenFOAM's profiling switched on (it changes no result): on every
rank, the solver's triggers count each CFD step once (the particles' coupling, the
momentum matrix, the Courant number) and each pressure corrector once (nCorrectors per
step), the pressure solves sit inside the correctors and the correctors beside the
momentum matrix, not inside it."""
import os
import numpy as np
import solvertest as st
import foamio
from cfddem.post import profiling  # noqa: E402  (tools/, on the path through foamio)

END_TIME = 0.005        # [s]: 50 CFD steps of the template's deltaT 1e-4 s


def check_profiling(case, np_, t, steps, correctors):
    dirs = [case] if np_ == 1 else [os.path.join(case, 'processor%d' % i) for i in range(np_)]
    for rank, d in enumerate(dirs):
        tr = profiling.triggers(os.path.join(d, t, 'uniform', 'profiling'))
        loop = [k for k in tr if k.startswith('time.run()')]
        where = 'np %d rank %d: ' % (np_, rank)
        if not st.check(where + 'one time loop in the profiling', len(loop), 1, 0, relative=False):
            continue
        expect = {'cfdDemFoam::coupling (DEM, exchange, voidage, drag)': (steps, loop[0]),
                  'cfdDemFoam::momentum': (steps, loop[0]),
                  'cfdDemFoam::CourantNumber': (steps, loop[0]),
                  'cfdDemFoam::pressureCorrector': (steps * correctors, loop[0]),
                  'fvMatrix::solve.p': (steps * correctors, 'cfdDemFoam::pressureCorrector')}
        for name, (calls, parent) in expect.items():
            if not st.check_same(where + name + ' present', name in tr, True):
                continue
            st.check(where + name + ' calls', tr[name][0], calls, 0, relative=False)
            st.check_same(where + name + ' inside', tr[name][2], parent)
        st.check_below(where + 'correctors + momentum + coupling - time loop [s]',
                       sum(tr[k][1] for k in expect if k in tr and tr[k][2] == loop[0]) - tr[loop[0]][1], 0)


results = {}
CUTS = {2: None, 4: '(2 1 2)'}      # None: the template's own
for np_ in (1, *CUTS):
    case = st.case_dir('parallel-np%d' % np_, st.TEMPLATE)
    cp = 'constant/couplingProperties'
    st.set_entry(case, cp, 'couplingModel', 'prescribedBedSurface')
    st.set_entry(case, cp, 'prescribedBedSurfaceProps.z0', 0.4)
    st.set_entry(case, cp, 'prescribedBedSurfaceProps.amplitude', 0.01)
    st.set_entry(case, cp, 'prescribedBedSurfaceProps.frequency', 10)
    st.set_entry(case, '0/U', 'boundaryField.inlet.value', 'uniform (0 0 0.6)')
    st.set_entry(case, 'system/controlDict', 'endTime', END_TIME)
    st.set_entry(case, 'system/controlDict', 'writeInterval', END_TIME)
    if CUTS.get(np_):
        st.set_entry(case, 'system/decomposeParDict', 'coeffs.n', CUTS[np_])
    for solver in ('p', 'pFinal'):
        st.set_entry(case, 'system/fvSolution', 'solvers.%s.tolerance' % solver, 1e-11)
        st.set_entry(case, 'system/fvSolution', 'solvers.%s.relTol' % solver, 0)
    st.set_entry(case, 'system/controlDict', 'profiling',
                 '{ active true; cpuInfo false; memInfo false; sysInfo false; }')
    st.mesh(case)
    st.solve(case, np_)
    m = foamio.Mesh(case)
    t = foamio.times(case)[-1]
    dt = float(st.get_entry(case, 'system/controlDict', 'deltaT'))
    check_profiling(case, np_, t, steps=round(END_TIME / dt),
                    correctors=int(st.get_entry(case, 'system/fvSolution', 'PIMPLE.nCorrectors')))
    results[np_] = {f: foamio.read_field(case, t, f, m.nCells) for f in ('U', 'p', 'voidfraction')}
    print('np %d: time %s, max |U| %.4f m/s, p range %.4f m2/s2'
          % (np_, t, np.abs(results[np_]['U']).max(), np.ptp(results[np_]['p'])))

for np_ in CUTS:
    for f in ('U', 'p', 'voidfraction'):
        a, b = results[1][f], results[np_][f]
        scale = max(np.ptp(a), np.abs(a).max(), 1e-300)
        st.check_below('max |%s(np %d) - %s(serial)| / range' % (f, np_, f), np.abs(a - b).max() / scale, 1e-8)
st.finish()
