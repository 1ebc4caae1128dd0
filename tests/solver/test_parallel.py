#!/usr/bin/python3
"""Serial = parallel: the paper's bed (cases/templates/bed-64x8x800) with a
moving bed surface (prescribedBedSurface, Di Felice Ksl) that crosses the
processor boundaries, run serially, with `mpirun -np 2 cfdDemFoam -parallel`
(the template's cut, 2 x 1 x 1) and with -np 4 (2 x 1 x 2: the boundaries
meet at an edge, and the pressure's coarsest level, gathered on the first
rank, comes from three others). After 50 CFD steps U, p and the voidfraction
agree to solver tolerance (p solved to 1e-11): max |difference| <= 1e-8 of
the field's range."""
import numpy as np
import solvertest as st
import foamio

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
    st.set_entry(case, 'system/controlDict', 'endTime', 0.005)
    st.set_entry(case, 'system/controlDict', 'writeInterval', 0.005)
    if CUTS.get(np_):
        st.set_entry(case, 'system/decomposeParDict', 'coeffs.n', CUTS[np_])
    for solver in ('p', 'pFinal'):
        st.set_entry(case, 'system/fvSolution', 'solvers.%s.tolerance' % solver, 1e-11)
        st.set_entry(case, 'system/fvSolution', 'solvers.%s.relTol' % solver, 0)
    st.mesh(case)
    st.solve(case, np_)
    m = foamio.Mesh(case)
    t = foamio.times(case)[-1]
    results[np_] = {f: foamio.read_field(case, t, f, m.nCells) for f in ('U', 'p', 'voidfraction')}
    print('np %d: time %s, max |U| %.4f m/s, p range %.4f m2/s2'
          % (np_, t, np.abs(results[np_]['U']).max(), np.ptp(results[np_]['p'])))

for np_ in CUTS:
    for f in ('U', 'p', 'voidfraction'):
        a, b = results[1][f], results[np_][f]
        scale = max(np.ptp(a), np.abs(a).max(), 1e-300)
        st.check_below('max |%s(np %d) - %s(serial)| / range' % (f, np_, f), np.abs(a - b).max() / scale, 1e-8)
st.finish()
