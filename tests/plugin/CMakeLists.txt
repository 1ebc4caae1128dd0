# LIGGGHTS plugin (cohesion mikami): label `plugin`.  Each test prints the figure
# it checks and its independent reference (hand values, mikami_reference.py).
if(NOT TARGET liggghts_mikami)
    message(FATAL_ERROR "tests/plugin: the plugin target liggghts_mikami is missing (liggghts-plugins/CMakeLists.txt)")
endif()
set(_py /usr/bin/python3)
set(_dir ${CMAKE_CURRENT_SOURCE_DIR})

add_executable(mikami_formula_test ${_dir}/mikami_formula_test.cpp)
target_include_directories(mikami_formula_test PRIVATE ${CMAKE_SOURCE_DIR}/liggghts-plugins/src)
cfddem_add_test(plugin_formula LABEL plugin TIMEOUT 30 COMMAND $<TARGET_FILE:mikami_formula_test>)

# the simulations need the launcher (which links the plugin)
foreach(_geometry pp pw)
    cfddem_add_test(plugin_static_${_geometry} LABEL plugin TIMEOUT 120
        COMMAND ${_py} ${_dir}/test_static.py ${_geometry})
    cfddem_add_test(plugin_rupture_${_geometry} LABEL plugin TIMEOUT 120
        COMMAND ${_py} ${_dir}/test_rupture.py ${_geometry})
    cfddem_add_test(plugin_collision_${_geometry} LABEL plugin TIMEOUT 120
        COMMAND ${_py} ${_dir}/test_collision.py ${_geometry})
    # mikami_gap, mikami_overlap, mikami_wall, liquidWeightFraction
    cfddem_add_test(plugin_conventions_${_geometry} LABEL plugin TIMEOUT 120
        COMMAND ${_py} ${_dir}/test_conventions.py ${_geometry})
endforeach()
cfddem_add_test(plugin_mpi_restart LABEL plugin TIMEOUT 180 PROCESSORS 2
    COMMAND ${_py} ${_dir}/test_mpi_restart.py)
# mikami_partners: bridgePartners and wallBridges, serial and np 2
cfddem_add_test(plugin_partners LABEL plugin TIMEOUT 120 PROCESSORS 2
    COMMAND ${_py} ${_dir}/test_partners.py)
cfddem_add_test(plugin_interface LABEL plugin TIMEOUT 120
    COMMAND ${_py} ${_dir}/test_interface.py)
