#!/usr/bin/python3
"""Empty bed (eps = 1, Ksl = 0): uniform inflow into a plane channel of width H
develops plane Poiseuille flow,
    u(x) = 6 U x (H - x)/H^2,   -dp/dz = 12 nu U / H^2   (p kinematic, g = 0),
checked to 1 %; the gas volume entering equals the volume leaving, and every
cell's flux balance is zero, to solver tolerance."""
import os
import numpy as np
import solvertest as st
import foamio

case = st.case_dir('channel2D', os.path.join(st.HERE, 'cases', 'channel2D'))
st.mesh(case)
st.solve(case)

m = foamio.Mesh(case)
t = foamio.times(case)[-1]
U = foamio.read_field(case, t, 'U', m.nCells)
p = foamio.read_field(case, t, 'p', m.nCells)
H, Ubulk, nu = 0.01, 0.01, 1e-5
x, z = m.C[:, 0], m.C[:, 2]

# fully developed region: development length ~ (0.6 + 0.056 Re) H = 1.2 H
sel = np.abs(z - 0.0705) < 1e-4
u_an = 6 * Ubulk * x[sel] * (H - x[sel]) / H**2
err_profile = np.max(np.abs(U[sel, 2] - u_an)) / (1.5 * Ubulk)
st.check_below('velocity profile at z = 7 H: max |u - u_Poiseuille|/u_max', err_profile, 0.01)
st.check('centreline velocity u_max [m/s]', U[sel, 2].max(), 1.5 * Ubulk * (1 - (1/30.)**2), 0.01)

# pressure gradient: least-squares slope of the section-mean p over z in [4H, 9H]
zs = np.unique(np.round(z, 9))
zs = zs[(zs > 0.04) & (zs < 0.09)]
pm = np.array([p[np.abs(z - zz) < 1e-9].mean() for zz in zs])
dpdz = np.polyfit(zs, pm, 1)[0]
st.check('-dp/dz (kinematic) [m/s2]', -dpdz, 12 * nu * Ubulk / H**2, 0.01)

# mass conservation: inflow = outflow, and each cell's net flux
phi_int = foamio.read_field(case, t, 'phi', m.nInternal)
phi_in = foamio.read_field(case, t, 'phi', m.patches['inlet'][1], patch='inlet')
phi_out = foamio.read_field(case, t, 'phi', m.patches['outlet'][1], patch='outlet')
Qin = -phi_in.sum()
st.check('inflow Q_in [m3/s]', Qin, Ubulk * H * 0.001, 1e-9)
st.check_below('|Q_in - Q_out| / Q_in', abs(Qin - phi_out.sum()) / Qin, 1e-8)
net = np.zeros(m.nCells)
np.add.at(net, m.owner[:m.nInternal], phi_int)
np.add.at(net, m.neighbour, -phi_int)
for name in ('inlet', 'outlet'):
    sf, nf = m.patches[name]
    np.add.at(net, m.owner[sf:sf + nf], foamio.read_field(case, t, 'phi', nf, patch=name))
st.check_below('max cell |sum of face fluxes| / Q_in', np.abs(net).max() / Qin, 1e-8)
st.finish()
