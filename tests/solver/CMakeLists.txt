# Gas solver tests (ctest -L solver): analytic references, conservation, serial = parallel.
set(_py /usr/bin/python3)
set(_d ${CMAKE_CURRENT_SOURCE_DIR})
cfddem_add_test(solver_poiseuille      LABEL solver TIMEOUT 120 COMMAND ${_py} ${_d}/test_poiseuille.py)
cfddem_add_test(solver_porous_bed      LABEL solver TIMEOUT 180 COMMAND ${_py} ${_d}/test_porous_bed.py)
cfddem_add_test(solver_moving_surface  LABEL solver TIMEOUT 120 COMMAND ${_py} ${_d}/test_moving_surface.py)
cfddem_add_test(solver_parallel        LABEL solver TIMEOUT 240 PROCESSORS 2
                COMMAND ${_py} ${_d}/test_parallel.py)
cfddem_add_test(solver_bed_weight      LABEL solver TIMEOUT 180 COMMAND ${_py} ${_d}/test_bed_weight.py)
cfddem_add_test(solver_bad_input       LABEL solver TIMEOUT 60 COMMAND ${_py} ${_d}/test_bad_input.py)
# OpenFOAM's own limit behind cfdDemFoam's start-up refusal of GAMG's processorAgglomerator
# with mergeLevels 2 on few cells a rank: icoFoam runs at 40 x nCellsInCoarsestLevel, fails below
cfddem_add_test(solver_gamg_limit      LABEL solver TIMEOUT 120 PROCESSORS 2
                COMMAND ${_py} ${_d}/test_gamg_limit.py)
