#!/usr/bin/python3
"""The consistency argument of the two momentum forms, run on the paper's bed
(cases/templates/bed-64x8x800): a bed of the paper's particles (d = 1 mm,
2500 kg/m3) at eps = 0.4, 44 mm high (11 cells), held fixed
(prescribedBedSurface, Di Felice Ksl) at the minimum fluidisation velocity
U_mf = 0.581 m/s (fixed-bed Di Felice force balance), where the gas
carries the bed's weight.  The pressure drop across the bed must be

    dP = W/A + gas weight = (1 - eps)(rho_p - rho) g H + rho [eps] g H

for model B (-grad p, Ksl from eq. (9) as the total force) and model A
(-eps grad p, Ksl = eps x eq. (9)), to 0.5 %.  The literal pairing of the
printed eqs. (8) and (9) (-eps grad p with eq. (9) as the drag) is run too:
it gives W/(eps A): eq. (9) is the total fluid force, and pairing it with
-eps grad p leaves the (1 - eps) share of the pressure gradient acting on neither
phase (openfoam-solver/README.md).  The B and A references differ by the gas column's
part eps against 1 (0.31 Pa), below the tolerance: what is tested is W/A against
W/(eps A)."""
import numpy as np
import solvertest as st
import foamio

rho, g, eps, rho_p, H, Umf = 1.205, 9.81, 0.4, 2500.0, 0.044, 0.581
W_A = (1 - eps) * (rho_p - rho) * g * H
print('bed buoyant weight per area W/A = %.1f Pa (H = %.3f m)' % (W_A, H))


def bed_dp(case):
    """p at the distributor minus the freeboard pressure line taken to z = H."""
    m = foamio.Mesh(case)
    t = foamio.times(case)[-1]
    p = foamio.read_field(case, t, 'p', m.nCells) * rho
    p_in = np.mean(foamio.read_field(case, t, 'p', m.patches['inlet'][1], patch='inlet')) * rho
    z = np.round(m.C[:, 2], 9)
    zs = np.unique(z)
    zs = zs[(zs > 0.1) & (zs < 0.5)]
    a, b = np.polyfit(zs, [p[z == zz].mean() for zz in zs], 1)
    return p_in - (b + a * H)


def run(name, model, Ksl_model, KslBed=0.0):
    case = st.case_dir('bedweight-' + name, st.TEMPLATE)
    cp = 'constant/couplingProperties'
    st.set_entry(case, cp, 'couplingModel', 'prescribedBedSurface')
    st.set_entry(case, cp, 'modelType', model)
    st.set_entry(case, cp, 'prescribedBedSurfaceProps.z0', H)
    st.set_entry(case, cp, 'prescribedBedSurfaceProps.width', 0.001)   # sharp surface at a face
    st.set_entry(case, cp, 'prescribedBedSurfaceProps.KslModel', Ksl_model)
    st.set_entry(case, cp, 'prescribedBedSurfaceProps.KslBed', KslBed)
    st.set_entry(case, '0/U', 'boundaryField.inlet.value', 'uniform (0 0 %g)' % Umf)
    st.set_entry(case, 'system/controlDict', 'endTime', 0.01)
    st.set_entry(case, 'system/controlDict', 'writeInterval', 0.01)
    st.mesh(case)
    st.solve(case)
    return bed_dp(case)


dpB = run('B', 'B', 'DiFelice')
st.check('model B: dP across the bed [Pa]', dpB, W_A + rho * eps * g * H, 0.005)
dpA = run('A', 'A', 'DiFelice')
st.check('model A: dP across the bed [Pa]', dpA, W_A + rho * g * H, 0.005)
# literal pairing: model A's -eps grad p with the model-B coefficient, the
# constant Ksl taken as the Di Felice value the model-B run used
m = foamio.Mesh(st.WORK + '/bedweight-B')
t = foamio.times(st.WORK + '/bedweight-B')[-1]
KslB = foamio.read_field(st.WORK + '/bedweight-B', t, 'Ksl', m.nCells)[0]
dpL = run('literal', 'A', 'constant', KslB)
print('literal pairing of (8) and (9): dP = %.1f Pa = %.2f W/A' % (dpL, dpL / W_A))
st.check('literal (8)+(9): dP across the bed vs W/(eps A) [Pa]', dpL, W_A / eps + rho * g * H, 0.005)
st.finish()
