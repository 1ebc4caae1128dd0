# cfdDemFoam: volume-averaged (porosity-weighted) incompressible gas equations with
# Di Felice momentum exchange; the particles come from cfddem_coupling.
file(GLOB SOLVER_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.C)
if(NOT SOLVER_SOURCES)
    message(STATUS "openfoam-solver: no sources yet, target skipped")
    return()
endif()
add_executable(cfdDemFoam ${SOLVER_SOURCES})
target_include_directories(cfdDemFoam PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(cfdDemFoam PRIVATE cfddem_coupling)
openfoam_target(cfdDemFoam SOURCES_OF finiteVolume meshTools sampling
                LIBS finiteVolume meshTools sampling)
set_target_properties(cfdDemFoam PROPERTIES BUILD_RPATH "${CMAKE_BINARY_DIR}/lib;/usr/lib")
