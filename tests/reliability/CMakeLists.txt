cfddem_add_test(reliability_broken_environment LABEL reliability TIMEOUT 120
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/broken_environment.sh)

# bad input, table-driven: >= 25 distinct bad entries (couplingProperties, transportProperties,
# controlDict, 0/ fields, DEM script, Mikami properties, mesh vs DEM domain), each must stop
# cfdDemFoam before its first step, non-zero exit, message naming the file and the entry
cfddem_add_test(reliability_bad_input LABEL reliability TIMEOUT 180
    COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/badinput.py serial)
# mpirun -np 2: an error only one rank sees (its processor*/0 file) ends the job within
# seconds with that rank's message; the guard stops both ranks; a particle leaving is counted
cfddem_add_test(reliability_bad_input_np2 LABEL reliability TIMEOUT 180 PROCESSORS 2
    COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/badinput.py np2)

# hard cases: each runs stably (finite fields, particles accounted for) or is stopped by the
# guard with step, place and quantity after writing its last state; never a crash or hang
foreach(_hard tight dt5x outlet wet005 angle40 nangas)
    cfddem_add_test(reliability_hard_${_hard} LABEL reliability TIMEOUT 180
        COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/hardcases.py ${_hard})
endforeach()

# restart: checkpoint (<time>/ + liggghts.restart, renamed into place) written and continued;
# a half-written one refused, the previous one still continues.  exact: position-only forces,
# gas fields bit-identical and particles to round-off; damped (paper's contact, implicit
# force fix): mechanics asserted, the difference printed (not equal, see README)
foreach(_v exact damped)
    cfddem_add_test(reliability_restart_${_v} LABEL reliability TIMEOUT 180
        COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/restart.py ${_v})
endforeach()
