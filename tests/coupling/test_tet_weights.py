"""The gas velocity and voidage at a particle (interpolation cellPoint) come from
cfdDem's tetWeights, which decomposes each cell into tetrahedra once instead of for
every particle (OpenFOAM's cellPointWeight). It must give OpenFOAM's weights and
interpolated values to the bit. Checked by tetWeightsCheck on a skewed, graded mesh
whose faces are warped (not planar), at positions inside each cell, on its faces and
corners (the search tolerance) and outside it (the nearest-tetrahedron fallback)."""
import os
import re
import sys
sys.path.insert(0, os.path.join(os.environ.get("CFDDEM_ROOT", os.path.join(os.path.dirname(__file__), "../..")), "tools"))
from cfddem.case import casekit as ck

chk = ck.Checks()
case = ck.work_dir("tet-weights")
ck.box_case(case, (0, 0, 0), (0.02, 0.012, 0.03), (4, 3, 5))
# one hex block with its top corners moved: no face is planar, no cell a box
ck.foam(f"{case}/system/blockMeshDict", "dictionary", """
scale 1;
vertices ( (0 0 0) (0.02 0.001 0) (0.021 0.012 0.002) (-0.001 0.011 0)
           (0.002 -0.001 0.03) (0.019 0.002 0.027) (0.024 0.014 0.035) (0 0.012 0.031) );
blocks ( hex (0 1 2 3 4 5 6 7) (4 3 5) simpleGrading (1 2 0.5) );
boundary
(
    inlet  { type patch; faces ((0 3 2 1)); }
    outlet { type patch; faces ((4 5 6 7)); }
    walls  { type wall; faces ((0 4 7 3) (1 2 6 5) (0 1 5 4) (3 7 6 2)); }
);
""")
ck.run(["blockMesh"], case, "log.blockMesh")
_, out = ck.run([ck.build_bin("tetWeightsCheck")], case, "log.tetWeightsCheck", check=False)
m = re.search(r"tetWeightsCheck: (\d+) positions in (\d+) cells \((\d+) outside their cell\): "
              r"(\d+) with different weights, (\d+) with different interpolated U or p", out)
chk.true("tetWeightsCheck ran and reported", m is not None, "" if m else out[-2000:])
if m:
    n, cells, outside, dw, dv = map(int, m.groups())
    print(f"{n} positions in {cells} cells, {outside} outside")
    chk.true("every cell checked", cells == 60, f"({cells} cells)")
    chk.true("positions outside their cell were checked (the fallback)", outside > 0, f"({outside})")
    chk.below("positions whose tetrahedron or weights differ from cellPointWeight", dw, 0)
    chk.below("positions whose interpolated U or p differ from interpolationCellPoint", dv, 0)
chk.done()
