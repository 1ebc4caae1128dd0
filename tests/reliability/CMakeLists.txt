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
    cfddem_add_test(reliability_hard_${_hard} LABEL reliability TIMEOUT 400
        COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/hardcases.py ${_hard})
endforeach()

# restart: checkpoint (<time>/ + liggghts.restart, renamed into place) written and continued;
# a half-written one refused, the previous one still continues.  Continued = uninterrupted
# bit for bit (particles x, v, omega; gas U, p, eps, Ksl at writePrecision 17), and the run
# without the checkpoint equal to round-off (1e-12).  exact: position-only forces, explicit
# force fix; damped: the paper's contact (damping, friction) and the implicit force fix;
# np2: damped under mpirun -np 2, the bed cut between the ranks
foreach(_v exact damped)
    cfddem_add_test(reliability_restart_${_v} LABEL reliability TIMEOUT 180
        COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/restart.py ${_v})
endforeach()
cfddem_add_test(reliability_restart_np2 LABEL reliability TIMEOUT 240 PROCESSORS 2
    COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/restart.py np2)

# guard checks provoked on purpose: a legitimate kick (fix addforce) making the kinetic energy
# jump by 1e4 within one interval; a NaN particle velocity (LIGGGHTS variable) named by id
# before it is located or enters the drag; a fluid CFL stop whose checkpoint is continued with
# a quarter of the CFD time step
foreach(_g kejump nan restart)
    cfddem_add_test(reliability_guard_${_g} LABEL reliability TIMEOUT 240
        COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/guard.py ${_g})
endforeach()

# continuing a killed run of a shipped case (cases/quickstart's dry bed): SIGKILLed at random
# moments after checkpoints (one kill while a checkpoint is written), continued with
# ./Allrun --continue, end state bit-identical to the uninterrupted run (gas fields at
# writePrecision 17, particle dump, LIGGGHTS restart, particles.csv); np2: the same with
# mpirun -np 2 after bed_continue; refuse: a DEM script that does not read the checkpoint is
# warned about at start-up and refused when continued, a start time without
# liggghts.restart is refused
cfddem_add_test(reliability_continue_serial LABEL reliability TIMEOUT 400
    COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/continue_case.py serial)
cfddem_add_test(reliability_continue_np2 LABEL reliability TIMEOUT 400 PROCESSORS 2
    COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/continue_case.py np2)
cfddem_add_test(reliability_continue_refuse LABEL reliability TIMEOUT 300
    COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/continue_case.py refuse)

# every particle leaves the column (carried out at 5 m/s) before a write time: the run ends
# at once with exit 0 and the gas of that time as its last checkpoint (cfdDemState
# particles 0); continued from the last checkpoint with particles it empties at the same
# time, bit for bit; continued from the emptied one it ends at once.  Serial and np 2
cfddem_add_test(reliability_emptied_serial LABEL reliability TIMEOUT 240
    COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/emptied.py serial)
cfddem_add_test(reliability_emptied_np2 LABEL reliability TIMEOUT 240 PROCESSORS 2
    COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/emptied.py np2)
# a decomposed case run the wrong way (mpirun without -parallel, continued serially, in
# parallel after a serial run went on, processor*/ of an older mesh): refused at start,
# exit 1, what the case holds kept
cfddem_add_test(reliability_parallel_misuse LABEL reliability TIMEOUT 300 PROCESSORS 2
    COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/parallel_misuse.py)
# SIGTERM (a cluster's time limit): the run ends as before, its log naming the checkpoint to
# continue from; serially and under mpirun -np 2
cfddem_add_test(reliability_stop_signal LABEL reliability TIMEOUT 300 PROCESSORS 2
    COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/stop_signal.py)
# Ctrl-C on a case's Allrun: the monitor and the solver stop, exit 130, the last checkpoint
# named, --continue goes on from it (a copy of the quickstart's short dry run)
cfddem_add_test(reliability_interrupt LABEL reliability TIMEOUT 600
    COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/interrupt.py)
# the paper's speed benchmark refuses, before it builds or runs anything, a bed it would
# measure as something it is not (--developed-beds / --bed RUN@T of another dt,
# couplingInterval, k_n, mesh or gas velocity, a checkpoint without liggghts.restart, a wet run
# without its liquid) and options that do not go together, each with exit 1 and its message
cfddem_add_test(reliability_benchmark_refusals LABEL reliability TIMEOUT 120
    COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/benchmark_refusals.py)
