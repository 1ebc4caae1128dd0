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
