# Coupling-layer tests (ctest -L coupling).  couplingDriver runs the coupling
# library without the gas solver (fixed U, p); tetWeightsCheck and guardOverlapCheck
# compare a piece of it with an independent computation; the case tests need cfdDemFoam.
foreach(_app couplingDriver tetWeightsCheck guardOverlapCheck)
    add_executable(${_app} ${CMAKE_CURRENT_SOURCE_DIR}/driver/${_app}.C)
    target_link_libraries(${_app} PRIVATE cfddem_coupling)
    openfoam_target(${_app} SOURCES_OF finiteVolume meshTools LIBS finiteVolume meshTools)
    set_target_properties(${_app} PROPERTIES BUILD_RPATH "${CMAKE_BINARY_DIR}/lib;/usr/lib")
endforeach()

set(_py /usr/bin/python3)
set(_dir ${CMAKE_CURRENT_SOURCE_DIR})

# solid volume on the mesh = particles' volume (1e-12), centre and divided, walls, lost particle
cfddem_add_test(coupling_voidage_conservation LABEL coupling TIMEOUT 120
    COMMAND ${_py} ${_dir}/test_voidage.py 1)
foreach(_np 2 4 8)
    cfddem_add_test(coupling_voidage_conservation_np${_np} LABEL coupling TIMEOUT 180 PROCESSORS 2
        COMMAND ${_py} ${_dir}/test_voidage.py ${_np})
endforeach()

# the particle exchange (manyToMany, allreduce) at np 2 / 4 / 8 against the serial run, DEM and
# CFD grids lined up and not, simple and an irregular manual one: third law and solid volume every interval,
# each particle's drag to round-off, the particle outside the mesh counted once
foreach(_np 2 4 8)
    cfddem_add_test(coupling_exchange_np${_np} LABEL coupling TIMEOUT 300 PROCESSORS 2
        COMMAND ${_py} ${_dir}/test_exchange.py np${_np})
endforeach()

# the whole coupled step (LIGGGHTS with contacts, exchange, voidage, drag, the gas) under
# mpirun -np 2, the bed cut across x for the DEM and across y or z (through the bed) for the
# gas, against the serial step from one checkpoint: every particle and the gas fields to
# 1e-10 over 8 intervals; with cell values and with the shipped smoothed drag
cfddem_add_test(coupling_parallel_step LABEL coupling TIMEOUT 300 PROCESSORS 2
    COMMAND ${_py} ${_dir}/test_parallel_step.py)
# Newton's third law every interval, model A/B, cell/cellPoint, centre/divided, explicit/implicit
cfddem_add_test(coupling_third_law LABEL coupling TIMEOUT 120
    COMMAND ${_py} ${_dir}/test_third_law.py)
# ... the smoothed variants under mpirun -np 2 (mesh and DEM cut differently)
cfddem_add_test(coupling_third_law_np2 LABEL coupling TIMEOUT 120 PROCESSORS 2
    COMMAND ${_py} ${_dir}/test_third_law.py 2)
# time averages (solidFractionMean, particleVelocityMean) against translated spheres, serial and np 2
cfddem_add_test(coupling_averages LABEL coupling TIMEOUT 180
    COMMAND ${_py} ${_dir}/test_averages.py 1)
cfddem_add_test(coupling_averages_np2 LABEL coupling TIMEOUT 180 PROCESSORS 2
    COMMAND ${_py} ${_dir}/test_averages.py 2)
# single sphere: hovering at the terminal velocity, settling against the ODE (cases/single-sphere)
cfddem_add_test(coupling_single_sphere LABEL coupling TIMEOUT 300
    COMMAND ${_dir}/run_case.sh single-sphere --short)
# fixed packed bed: dP against the Di Felice sum at the measured eps (2 %) and Ergun (15 %)
cfddem_add_test(coupling_packed_bed LABEL coupling TIMEOUT 300
    COMMAND ${_dir}/run_case.sh packed-bed --short)
# an unknown couplingProperties entry (typo) stops cfdDemFoam before the first step, naming file and entry
cfddem_add_test(coupling_bad_input LABEL coupling TIMEOUT 120
    COMMAND ${_py} ${_dir}/test_bad_input.py)
# fluidization curve (short): fixed-bed dP vs the Di Felice sum, fluidized dP = W/A (model A and B), U_mf
cfddem_add_test(coupling_fluidization_curve LABEL coupling TIMEOUT 420 PROCESSORS 2
    COMMAND ${_dir}/run_case.sh fluidization-curve --short)
# the fluidized bed serial vs mpirun -np 2 (DEM split in x, CFD in z): time-averaged dP and bed height (2 %)
# Statistical: serial and np 2 follow different (chaotic) histories.  The 1-D bed slugs for
# about 1.5 s after the gas is switched on, then expands steadily with rare bursts; the
# means are taken over the 8 s after that, and the window must resolve 2 % (dP: 2.5 batch-mean
# standard errors of the difference; bed height: 2.5 standard deviations of the difference
# of two runs, measured by the case's realisations.py).  8-13 min on 2 cores:
# label `long`, outside the default suite (./cfddem test); `ctest -L coupling` runs it.
cfddem_add_test(coupling_fluidization_np2 LABEL coupling long TIMEOUT 1800 PROCESSORS 2
    COMMAND ${_dir}/run_case.sh fluidization-curve --np2)
# tetWeights (each cell's tetrahedra cached) against OpenFOAM's cellPointWeight and
# interpolationCellPoint, to the bit, on a skewed mesh with warped faces: inside, on the faces
# and outside the cell (the nearest-tetrahedron fallback)
cfddem_add_test(coupling_tet_weights LABEL coupling TIMEOUT 120
    COMMAND ${_py} ${_dir}/test_tet_weights.py)
# the guard's binned overlap search against a search over all pairs: value and pair, exactly
cfddem_add_test(coupling_guard_overlap LABEL coupling TIMEOUT 120
    COMMAND ${_py} ${_dir}/test_guard_overlap.py)
