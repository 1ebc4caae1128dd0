#!/usr/bin/python3
"""Bad input stops cfdDemFoam with a non-zero exit and a message naming the
file and the entry: an unknown modelType, an unknown KslModel, a misspelt
entry of prescribedBedSurfaceProps or a value in its place, a negative
Ksl in 0/ and a voidfraction above 1 (what a broken coupling model would hand
over) are all refused before they travel into the gas equations."""
import os
import subprocess
import solvertest as st

cases = [
    ('modelType', 'constant/couplingProperties', 'modelType', 'C',
     ['couplingProperties', 'modelType C unknown']),
    ('KslModel', 'constant/couplingProperties', 'prescribedBedSurfaceProps.KslModel', 'Ergun',
     ['couplingProperties', 'KslModel Ergun unknown']),
    ('propsTypo', 'constant/couplingProperties', 'prescribedBedSurfaceProps.axsi', '(0 0 1)',
     ['couplingProperties', "Unknown entry 'prescribedBedSurfaceProps.axsi'"]),
    ('propsValue', 'constant/couplingProperties', 'prescribedBedSurfaceProps', '1',
     ['couplingProperties', "Entry 'prescribedBedSurfaceProps' is missing or not a dictionary"]),
    ('negativeKsl', '0/Ksl', 'internalField', 'uniform -1',
     ['negative Ksl', 'prescribed']),
    ('voidfraction', '0/voidfraction', 'internalField', 'uniform 1.5',
     ['voidfraction', 'outside (0, 1]']),
]
for name, file, entry, value, expect in cases:
    case = st.case_dir('bad-' + name, st.TEMPLATE)
    if name in ('KslModel', 'propsTypo', 'propsValue'):
        st.set_entry(case, 'constant/couplingProperties', 'couplingModel', 'prescribedBedSurface')
    st.set_entry(case, file, entry, value)
    st.set_entry(case, 'system/controlDict', 'endTime', 0.0002)
    st.mesh(case)
    p = subprocess.run([st.SOLVER], cwd=case, stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                       universal_newlines=True, env=dict(os.environ, PWD=case))
    found = [e for e in expect if e in p.stdout]
    ok = p.returncode == 1 and len(found) == len(expect)    # 1: the solver's stop, not a signal
    print('%-14s %s = %-12s exit %d, message names %s: %s'
          % (name, entry, value, p.returncode, expect, 'ok' if ok else 'FAIL'))
    if not ok:
        print(p.stdout[-2000:])
        st._failures.append(name)
st.finish()
