#!/usr/bin/python3
"""Fixed porous bed, particles at rest (Us = 0), uniform eps = 0.4, filling the
paper's bed (cases/templates/bed-64x8x800), superficial inflow U0 = 0.3 m/s, so
the interstitial velocity is u = U0/eps.  Steady momentum balance of eq. (8):

    model B:  -dP/dz = Ksl u       + rho eps g
    model A:  -dP/dz = Ksl u / eps + rho g

(1) Ksl prescribed uniform (couplingModel prescribed): both forms to 0.5 %.
(2) Ksl from the Di Felice expression (couplingModel prescribedBedSurface,
    d = 1 mm; model A uses eps x the model-B coefficient): the drag part of
    the pressure gradient in both forms equals the sum of eq. (9) over the
    particles per unit volume, evaluated here independently from eqs. (9)-(13),
    and the reference 5842 Pa/m (evaluated by hand), to 1 %."""
import math
import numpy as np
import solvertest as st
import foamio

rho, mu, g = 1.205, 1.8e-5, 9.81
eps, U0, d = 0.4, 0.3, 1e-3
u = U0 / eps


def difelice_force_per_volume(eps, u_rel, d):
    """n * |f_f,i| from eqs. (9)-(13) for particles at rest, n = (1-eps)/V_p."""
    R = d / 2
    Re = 2 * rho * R * eps * u_rel / mu                                  # (13)
    cd0 = (0.63 + 4.8 / math.sqrt(Re))**2                                # (12)
    chi = 3.7 - 0.65 * math.exp(-(1.5 - math.log10(Re))**2 / 2)          # (11)
    f0 = 0.5 * cd0 * rho * math.pi * R**2 * eps**2 * u_rel * u_rel       # (10)
    f = f0 * eps**(-(chi + 1))                                           # (9)
    return (1 - eps) / (math.pi * d**3 / 6) * f


def bed_gradient(case):
    """-dP/dz [Pa/m] from the section-mean pressure over 0.1 < z < 0.7 m."""
    m = foamio.Mesh(case)
    t = foamio.times(case)[-1]
    p = foamio.read_field(case, t, 'p', m.nCells) * rho
    U = foamio.read_field(case, t, 'U', m.nCells)
    z = np.round(m.C[:, 2], 9)
    zs = np.unique(z)
    zs = zs[(zs > 0.1) & (zs < 0.7)]
    pm = np.array([p[z == zz].mean() for zz in zs])
    Um = np.mean(U[(z > 0.1) & (z < 0.7), 2])
    return -np.polyfit(zs, pm, 1)[0], Um


def bed_case(name, model, coupling):
    case = st.case_dir(name, st.TEMPLATE)
    st.set_entry(case, '0/U', 'boundaryField.inlet.value', 'uniform (0 0 %g)' % U0)
    st.set_entry(case, 'constant/couplingProperties', 'modelType', model)
    st.set_entry(case, 'constant/couplingProperties', 'couplingModel', coupling)
    st.set_entry(case, 'system/controlDict', 'endTime', 0.005)
    st.set_entry(case, 'system/controlDict', 'writeInterval', 0.005)
    st.set_entry(case, 'system/fvSolution', 'solvers.p.tolerance', 1e-10)
    return case


# (1) prescribed uniform Ksl
Ksl = 5000.0
for model, ref in (('B', Ksl * u + rho * eps * g), ('A', Ksl * u / eps + rho * g)):
    case = bed_case('porous-prescribed-' + model, model, 'prescribed')
    st.set_entry(case, '0/voidfraction', 'internalField', 'uniform %g' % eps)
    st.set_entry(case, '0/Ksl', 'internalField', 'uniform %g' % Ksl)
    st.mesh(case)
    st.solve(case)
    dpdz, Um = bed_gradient(case)
    st.check('model %s, Ksl = %g: interstitial u [m/s]' % (model, Ksl), Um, u, 0.005)
    st.check('model %s, Ksl = %g: -dP/dz [Pa/m]' % (model, Ksl), dpdz, ref, 0.005)

# (2) Di Felice Ksl computed by the coupling model from the gas velocity
F_ref = difelice_force_per_volume(eps, u, d)
print('Di Felice sum over particles, eqs. (9)-(13): %.1f Pa/m (reference: 5842)' % F_ref)
st.check('independent Di Felice evaluation vs the hand value [Pa/m]', F_ref, 5842.0, 0.001)
for model, weight in (('B', rho * eps * g), ('A', rho * g)):
    case = bed_case('porous-difelice-' + model, model, 'prescribedBedSurface')
    props = 'prescribedBedSurfaceProps.'
    st.set_entry(case, 'constant/couplingProperties', props + 'z0', 10.0)   # bed above the top
    st.set_entry(case, 'constant/couplingProperties', props + 'epsBed', eps)
    st.set_entry(case, 'constant/couplingProperties', props + 'KslModel', 'DiFelice')
    st.set_entry(case, 'constant/couplingProperties', props + 'particleDiameter', d)
    st.mesh(case)
    st.solve(case)
    dpdz, Um = bed_gradient(case)
    st.check('model %s, Di Felice: drag part of -dP/dz [Pa/m]' % model, dpdz - weight, F_ref, 0.01)
    st.check('model %s, Di Felice: drag part vs the hand value [Pa/m]' % model, dpdz - weight, 5842.0, 0.01)
st.finish()
