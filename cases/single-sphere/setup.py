#!/usr/bin/python3
"""Write the two single-sphere cases (the paper's particle and gas):

  hover/   an upward gas stream at the sphere's terminal slip velocity, corrected
           for the eps of its cell: the sphere must hover (mean acceleration < 1 % g)
  settle/  released from rest in still gas with gasFeedback false (one-way: the gas
           does not see the sphere); v(t) must follow the ODE m dv/dt = -m g + f(v)
           with the same drag law to 1 %

usage: setup.py [--short]      (--short: the test's shorter runs)
"""
import math
import os
import sys
sys.path.insert(0, os.path.join(os.environ.get("CFDDEM_ROOT") or os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", ".."), "tools"))
from cfddem.case import casekit as ck

short = "--short" in sys.argv
here = os.path.dirname(os.path.abspath(__file__))
R, d = 0.0005, 0.001
Vp = 4 / 3 * math.pi * R ** 3
m = ck.RHO_P * Vp
dt, N = 1e-5, 10                      # DEM step, couplingInterval -> CFD step 1e-4 s

# --- hover: 1 x 1 x 10 column of 8 mm cells, sphere at the centre of cell 5
h = 0.008
eps_c = 1 - Vp / h ** 3
u_t = ck.bisect(lambda u: ck.difelice_force(eps_c, u, R) - m * ck.G, 0.5, 20.0)
U_in = eps_c * u_t                    # superficial = eps x interstitial in the sphere's cell
T_hover = 0.05 if short else 0.2
case = os.path.join(here, "hover")
ck.box_case(case, (0, 0, 0), (h, h, 10 * h), (1, 1, 10), U_in=(0, 0, U_in), deltaT=dt * N,
            endTime=T_hover, writeInterval=T_hover / 2,
            coupling=dict(demScript="DEM/in.liggghts", couplingInterval=N, voidage="centre", modelType="B"))
dem = ck.restartable(ck.dem_header((0, 0, 0), (h, h, 10 * h), dt, N),
                     f"""create_atoms 1 single {h / 2} {h / 2} {4.5 * h} units box
set atom 1 diameter {d} density {ck.RHO_P}""")
dem += f"""variable st equal step
variable pz equal z[1]
variable vz equal vz[1]
{ck.PRINT_TO}fix pr all print 100 "${{st}} ${{pz}} ${{vz}}" ${{printTo}} DEM/particle.dat screen no title "# step z vz"
"""
ck.write(f"{case}/DEM/in.liggghts", dem)
ck.write(f"{case}/reference.txt", f"eps_c {eps_c!r}\nu_slip {u_t!r}\nU_in {U_in!r}\ndt {dt}\n")

# --- settle: 1 x 1 x 75 column of 2 cm cells, 1.5 m tall, still gas, one-way
hs = 0.02
eps_s = 1 - Vp / hs ** 3
T_settle = 0.3 if short else 0.5
Ns = 50                               # implicit drag: Ksl (uf - v) every DEM step
case = os.path.join(here, "settle")
ck.box_case(case, (0, 0, 0), (hs, hs, 75 * hs), (1, 1, 75), U_in=(0, 0, 0), deltaT=dt * Ns,
            endTime=T_settle, writeInterval=T_settle,
            coupling=dict(demScript="DEM/in.liggghts", couplingInterval=Ns, voidage="centre",
                          modelType="B", gasFeedback="false"))
dem = ck.dem_header((0, 0, 0), (hs, hs, 75 * hs), dt, Ns, force="couple/cfd/force/implicit")
dem = dem.replace("neighbor 0.0002 bin", "neighbor 0.01 bin")   # one particle in a tall box: few, large bins
dem = ck.restartable(dem, f"""create_atoms 1 single {hs / 2} {hs / 2} 1.45 units box
set atom 1 diameter {d} density {ck.RHO_P}""")
dem += f"""variable st equal step
variable pz equal z[1]
variable vz equal vz[1]
{ck.PRINT_TO}fix pr all print 100 "${{st}} ${{pz}} ${{vz}}" ${{printTo}} DEM/particle.dat screen no title "# step z vz"
"""
ck.write(f"{case}/DEM/in.liggghts", dem)
ck.write(f"{case}/reference.txt", f"eps_c {eps_s!r}\ndt {dt}\n")
print(f"hover: eps of the sphere's cell {eps_c:.6f}, terminal slip {u_t:.4f} m/s "
      f"(5.99 m/s at eps = 1), inlet superficial velocity {U_in:.4f} m/s")
