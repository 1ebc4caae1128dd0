"""Bad couplingProperties: an entry nobody reads (a typo) stops cfdDemFoam before
its first step with a message naming the file and the entry; the well-formed
case runs.  Both the solver's and the model's keys are accepted; a wrong value of
`exchange` is named with the values it takes."""
import os
import sys
sys.path.insert(0, os.path.join(os.environ.get("CFDDEM_ROOT", os.path.join(os.path.dirname(__file__), "../..")), "tools"))
from cfddem.case import casekit as ck

chk = ck.Checks()
lo, hi, n = (0, 0, 0), (0.02, 0.02, 0.04), (5, 5, 10)
dt, N = 1e-5, 10
good = dict(demScript="in.liggghts", couplingInterval=N, voidage="centre", modelType="B")
variants = [
    ("well-formed", dict(good), None),
    ("typo in a required key", dict(good, couplingIntervall=N, couplingInterval=None), "couplingIntervall"),
    ("typo in an optional key", dict(good, gasVelocty="U"), "gasVelocty"),
    ("exchange allreduce (the old exchange) accepted", dict(good, exchange="allreduce"), None),
    ("a wrong exchange", dict(good, exchange="allToAll"), "Entry 'exchange'"),
]
for tag, props, bad in variants:
    case = ck.work_dir("badinput-" + tag.replace(" ", "-"))
    props = {k: v for k, v in props.items() if v is not None}
    ck.box_case(case, lo, hi, n, U_in=(0, 0, 0.5), deltaT=dt * N, endTime=2 * dt * N, coupling=props)
    dem = ck.dem_header(lo, hi, dt, N)
    dem += """lattice sc 0.004 origin 0.5 0.5 0.5
region pts block 0.001 0.019 0.001 0.019 0.001 0.039 units box
create_atoms 1 region pts units box
set group all diameter 0.001 density 2500
"""
    ck.write(f"{case}/in.liggghts", dem)
    ck.run(["blockMesh"], case, "log.blockMesh")
    rc, out = ck.run([ck.build_bin("cfdDemFoam")], case, "log.cfdDemFoam", check=False)
    stepped = "cfdDem timing" in out or "\nTime = " in out
    if bad is None:
        chk.true(f"{tag}: runs", rc == 0 and stepped, f"(exit {rc})")
        continue
    msg = [l for l in out.splitlines() if bad in l]
    print(f"[{tag}] exit {rc}; message: {msg[0].strip() if msg else '(none)'}")
    chk.true(f"{tag}: exit 1 (the solver's stop, not a signal)", rc == 1, f"(exit {rc})")
    if bad.startswith("Entry"):
        chk.true(f"{tag}: message names the entry and the values it takes",
                 any("manyToMany" in l and "allreduce" in l for l in msg))
    else:
        chk.true(f"{tag}: message names the entry '{bad}' as unknown",
                 any("Unknown entry" in l for l in msg))
    chk.true(f"{tag}: message names the file", "constant/couplingProperties" in out)
    chk.true(f"{tag}: stopped before the first step (LIGGGHTS not started)",
             not stepped and not os.path.exists(f"{case}/log.liggghts"))
chk.done()
