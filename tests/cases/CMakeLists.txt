cfddem_add_test(cases_lacey_index LABEL cases TIMEOUT 60
    COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/test_lacey.py)
# which layer the particles near the distributor come from (layer_share.py), on a written dump
cfddem_add_test(cases_layer_share LABEL cases TIMEOUT 60
    COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/test_layer_share.py)
cfddem_add_test(cases_monitor LABEL cases TIMEOUT 60
    COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/test_monitor.py)
cfddem_add_test(cases_agglomerates LABEL cases TIMEOUT 60
    COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/test_agglomerates.py)
# the figures of runs side by side (compare_runs.py, the docs' tables of the paper runs) on
# particles.csv files with hand-computed answers, and its refusals
cfddem_add_test(cases_compare_runs LABEL cases TIMEOUT 60
    COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/test_compare_runs.py)
# the default case's short form: settling, dry and wet coupled runs at once (2 cores)
cfddem_add_test(cases_quickstart_short LABEL cases TIMEOUT 2400 PROCESSORS 2
    COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/test_quickstart.py)
# a user's own study: the quickstart copied outside the repository, caseParameters changed
# (bed, gas velocity, particles, liquid per layer), run short; and the set-up mistakes that
# must stop it (typo, hand-made mesh or inlet that disagree, too few Lacey samples, a DEM box
# narrower than the mesh)
cfddem_add_test(cases_user_case LABEL cases TIMEOUT 900
    COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/test_user_case.py run)
cfddem_add_test(cases_user_case_mismatch LABEL cases TIMEOUT 900
    COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/test_user_case.py mismatch)
# CFDEMcoupling migration: cfddem import-cfdem on a CFDEM-style settling case, the run
# against the Di Felice terminal velocity, refused variants (tests/cases/cfdem-settling)
cfddem_add_test(cases_cfdem_import LABEL cases TIMEOUT 300
    COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/test_cfdem_import.py)
# the face-layering measure on profiles and dumps with a known answer
cfddem_add_test(cases_layering LABEL cases TIMEOUT 60
    COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/test_layering.py)
# face layering with the shipped defaults: a short pseudo-2D bubbling bed (4,620 spheres of
# 1.2 mm, 3 mm cells, 0.5 s of gas) made from cases/quickstart shows no component of the
# time-averaged particle density at the cell period above 0.03 (measured 0.0135; cell values 0.126)
cfddem_add_test(cases_face_layering LABEL coupling cases TIMEOUT 1500
    COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/test_face_layering.py)
# its negative control: the same bed with cell values must layer above 0.03 (measured 0.126);
# label long (./cfddem test -L long), 150 s of CPU
cfddem_add_test(cases_face_layering_cell_values LABEL coupling cases long TIMEOUT 1500
    COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/test_face_layering.py --cell-values)
# cfddem sample along a line on meshes whose cells are known by index: the mid-depth row,
# the mean of the two rows on an even depth, and a line inside one cell refused
cfddem_add_test(cases_sample_lines LABEL cases TIMEOUT 120
    COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/test_sample_lines.py)
# the speed-versus-error benchmark end to end on a short run (its pipeline, not its figures):
# it reads the case's caseParameters, runs the reference and dt 5e-6 s, writes its CSV
cfddem_add_test(cases_speed_vs_error_smoke LABEL cases TIMEOUT 900
    COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/test_speed_vs_error_smoke.py)
# Newton's second law for the whole bed in a coupled run (small quickstart copy, dry and wet,
# slip gas walls), recorded by tests/benchmarks/force_balance.py in a copy that must be the
# run: particles F_gas + F_walls - W = momentum change / time, gas <dP> A = F_gas, each to
# 0.3 % of W (measured <= 7e-6 and <= 0.15 %); the wall and inertia terms are 8-29 % of W
cfddem_add_test(cases_momentum_balance LABEL cases TIMEOUT 900 PROCESSORS 2
    COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/test_momentum_balance.py)
