# cfddem_coupling: what cfdDemFoam sees of the particles (couplingModel and its
# run-time selectable implementations).  The LIGGGHTS-facing *.cpp files are
# compiled without OpenFOAM's headers, the OpenFOAM-facing *.C files without
# LIGGGHTS'; they meet through plain arrays (liggghts/demEngine.h).
file(GLOB_RECURSE COUPLING_FOAM_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.C)
file(GLOB_RECURSE COUPLING_DEM_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)

add_library(cfddem_coupling_dem OBJECT ${COUPLING_DEM_SOURCES})
target_link_libraries(cfddem_coupling_dem PUBLIC LIGGGHTS::liggghts)
target_compile_options(cfddem_coupling_dem PRIVATE -Wno-unused-parameter)
if(TARGET liggghts_mikami)
    # wet DEM scripts (cohesion mikami) work inside cfdDemFoam
    target_compile_definitions(cfddem_coupling_dem PRIVATE CFDDEM_HAVE_MIKAMI)
endif()

add_library(cfddem_coupling SHARED ${COUPLING_FOAM_SOURCES} $<TARGET_OBJECTS:cfddem_coupling_dem>)
# every folder holding a header is on the include path (one model per folder)
file(GLOB_RECURSE _hdrs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.H ${CMAKE_CURRENT_SOURCE_DIR}/*.h)
set(_dirs)
foreach(_h ${_hdrs})
    get_filename_component(_d ${_h} DIRECTORY)
    list(APPEND _dirs ${_d})
endforeach()
list(REMOVE_DUPLICATES _dirs)
target_include_directories(cfddem_coupling PUBLIC ${_dirs})
target_link_libraries(cfddem_coupling PUBLIC LIGGGHTS::liggghts)
if(TARGET liggghts_mikami)
    target_link_libraries(cfddem_coupling PUBLIC liggghts_mikami)
endif()
openfoam_target(cfddem_coupling SOURCES_OF finiteVolume meshTools LIBS finiteVolume meshTools)
set_target_properties(cfddem_coupling PROPERTIES BUILD_RPATH "${CMAKE_BINARY_DIR}/lib;/usr/lib")
