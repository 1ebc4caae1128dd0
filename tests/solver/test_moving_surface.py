#!/usr/bin/python3
"""A bed with a free surface that moves (couplingModel prescribedBedSurface):
eps = 0.4 below z_s(t) = z0 + a sin(2 pi f t), 1 above, smoothed over w, in a
1-D column with superficial inflow U0 and Di Felice Ksl (particles at rest).

Continuity (7) integrated from the inlet gives the exact superficial velocity
    q(z, t) = U0 + (1 - eps_bed) z_s'(t) s(z - z_s(t)),
so the interstitial velocity is u = q/eps.  Checked over one period, for both
momentum forms, with a CFD step of 5e-4 s (Ksl dt/rho = 3.2 in the bed):
  - no spurious velocity spike: max |U - q/eps| <= 1 % of the bed's
    interstitial velocity U0/eps_bed.  The exact superficial face velocities
    averaged to the cell centres and divided by the cell's eps (what the
    solver's face-velocity reconstruction does) differ from q/eps by the
    amount computed below on this mesh (1 mm cells, 10 mm smoothing); the
    first-order d(eps)/dt adds ~0.1 %.  OpenFOAM's usual cell-centred velocity
    correction gives several % at the surface; the test runs it too
    (faceVelocity no) to show that the check bites;
  - the discrete continuity residual of each cell,
    V (eps^n - eps^(n-1))/dt + sum(phi), with eps^(n-1) from the analytic
    eps(z, t - dt), is at solver tolerance: <= 1e-8 of the inflow."""
import math
import os
import numpy as np
import solvertest as st
import foamio

U0, epsBed, z0, a, f, w, dt = 0.3, 0.4, 0.08, 0.02, 2.0, 0.01, 5e-4


def s(x):
    return np.where(x < -w / 2, 0.0, np.where(x > w / 2, 1.0, 0.5 * (1 + np.sin(np.pi * x / w))))


def zs(t):
    return z0 + a * math.sin(2 * math.pi * f * t)


def eps_an(z, t):
    return epsBed + (1 - epsBed) * s(z - zs(t))


def q_an(z, t):
    dzs = 2 * math.pi * f * a * math.cos(2 * math.pi * f * t)
    return U0 + (1 - epsBed) * dzs * s(z - zs(t))


# truncation error of the face -> cell average for the exact q and eps
dz = 0.001
zc = (np.arange(200) + 0.5) * dz
zf = np.arange(201) * dz
trunc = 0.0
for tv in np.arange(0.05, 0.5001, 0.025):
    e = eps_an(zc, tv)
    qf = q_an(zf, tv)
    trunc = max(trunc, np.max(np.abs(0.5 * (qf[1:] + qf[:-1]) / e
                                      - q_an(zc, tv) / e)) / (U0 / epsBed))
print('discretisation error of the face -> cell average alone: %.4f' % trunc)
BOUND = 0.01


def worst_spike(case, m, z):
    worst, at = 0.0, None
    for t in foamio.times(case):
        tv = float(t)
        if tv < 0.05:
            continue
        U = foamio.read_field(case, t, 'U', m.nCells)[:, 2]
        err = np.abs(U - q_an(z, tv) / eps_an(z, tv)) / (U0 / epsBed)
        if err.max() > worst:
            worst, at = err.max(), (tv, z[err.argmax()])
    return worst, at


for model in ('B', 'A'):
    case = st.case_dir('column1D-' + model, os.path.join(st.HERE, 'cases', 'column1D'))
    st.set_entry(case, 'constant/couplingProperties', 'modelType', model)
    st.mesh(case)
    st.solve(case)
    m = foamio.Mesh(case)
    z = m.C[:, 2]
    A = abs(m.Sf[m.patches['inlet'][0], 2])
    worst_u, worst_c, worst_eps, at_u = 0.0, 0.0, 0.0, None
    for t in foamio.times(case):
        tv = float(t)
        if tv < 0.05:            # let the start-up (U = 0 in 0/) pass
            continue
        U = foamio.read_field(case, t, 'U', m.nCells)[:, 2]
        eps = foamio.read_field(case, t, 'voidfraction', m.nCells)
        worst_eps = max(worst_eps, np.abs(eps - eps_an(z, tv)).max())
        err = np.abs(U - q_an(z, tv) / eps_an(z, tv)) / (U0 / epsBed)
        if err.max() > worst_u:
            worst_u, at_u = err.max(), (tv, z[err.argmax()])
        # continuity residual per cell
        phi = foamio.read_field(case, t, 'phi', m.nInternal)
        net = np.zeros(m.nCells)
        np.add.at(net, m.owner[:m.nInternal], phi)
        np.add.at(net, m.neighbour, -phi)
        for name in ('inlet', 'outlet'):
            sf, nf = m.patches[name]
            np.add.at(net, m.owner[sf:sf + nf], foamio.read_field(case, t, 'phi', nf, patch=name))
        res = m.V * (eps - eps_an(z, tv - dt)) / dt + net
        worst_c = max(worst_c, np.abs(res).max() / (U0 * A))
    st.check_below('model %s: eps written vs analytic eps(z, t)' % model, worst_eps, 1e-10)
    print('model %s: largest |U - q/eps| at t = %.3f s, z = %.4f m' % (model, at_u[0], at_u[1]))
    st.check_below('model %s: max |U - q/eps| / (U0/eps_bed)' % model, worst_u, BOUND)
    st.check_below('model %s: max cell continuity residual / inflow' % model, worst_c, 1e-8)

# the same run with the cell-centred velocity correction: the spike the check catches
case = st.case_dir('column1D-cellVelocity', os.path.join(st.HERE, 'cases', 'column1D'))
st.set_entry(case, 'system/fvSolution', 'PIMPLE.faceVelocity', 'no')
st.mesh(case)
st.solve(case)
m = foamio.Mesh(case)
spike, at = worst_spike(case, m, m.C[:, 2])
print('faceVelocity no: largest |U - q/eps| at t = %.3f s, z = %.4f m' % at)
st.check_below('faceVelocity no: spike exceeds the bound (%.4f > %g)' % (spike, BOUND),
               BOUND, spike)
st.finish()
