# Coupling-layer tests (ctest -L coupling).  couplingDriver runs the coupling
# library without the gas solver (fixed U, p); the case tests need cfdDemFoam.
add_executable(couplingDriver ${CMAKE_CURRENT_SOURCE_DIR}/driver/couplingDriver.C)
target_link_libraries(couplingDriver PRIVATE cfddem_coupling)
openfoam_target(couplingDriver SOURCES_OF finiteVolume meshTools LIBS finiteVolume meshTools)
set_target_properties(couplingDriver PROPERTIES BUILD_RPATH "${CMAKE_BINARY_DIR}/lib;/usr/lib")

set(_py /usr/bin/python3)
set(_dir ${CMAKE_CURRENT_SOURCE_DIR})

# solid volume on the mesh = particles' volume (1e-12), centre and divided, walls, lost particle
cfddem_add_test(coupling_voidage_conservation LABEL coupling TIMEOUT 120
    COMMAND ${_py} ${_dir}/test_voidage.py 1)
cfddem_add_test(coupling_voidage_conservation_np2 LABEL coupling TIMEOUT 120 PROCESSORS 2
    COMMAND ${_py} ${_dir}/test_voidage.py 2)

# Newton's third law every interval, model A/B, cell/cellPoint, centre/divided, explicit/implicit
cfddem_add_test(coupling_third_law LABEL coupling TIMEOUT 120
    COMMAND ${_py} ${_dir}/test_third_law.py)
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
# Statistical, not deterministic: serial and np 2 follow different (chaotic) slug histories,
# and two slug cycles of mean bed height scatter by up to 8 % (measured: 0.9 % and 7.9 % in
# two runs), so the 2 % criterion needs many more cycles than a test affords. Label `long`:
# outside the default suite (./cfddem test), run it with `ctest -L long`.
cfddem_add_test(coupling_fluidization_np2 LABEL coupling long TIMEOUT 420 PROCESSORS 2
    COMMAND ${_dir}/run_case.sh fluidization-curve --np2)
