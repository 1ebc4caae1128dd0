# CFD-DEM for dry and wet gas-fluidized beds on Debian's LIGGGHTS 3.8, OpenFOAM v1912, Open MPI.
# Build: tools/setup.sh (installs the packages and the OpenFOAM headers first), or
#   cmake -S . -B build -DOPENFOAM_SRC=<tree with lnInclude> && cmake --build build
cmake_minimum_required(VERSION 3.18)
project(cfddem LANGUAGES C CXX)

list(APPEND CMAKE_MODULE_PATH ${CMAKE_SOURCE_DIR}/cmake)
if(NOT CMAKE_BUILD_TYPE)
    set(CMAKE_BUILD_TYPE Release)
endif()
set(CMAKE_CXX_FLAGS_RELEASE "-O2")
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
# OpenFOAM v1912 is C++11 code; LIGGGHTS 3.8 headers compile with it too.
set(CMAKE_CXX_STANDARD 11)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)

find_package(MPI REQUIRED COMPONENTS C)
find_package(LIGGGHTS REQUIRED)
find_package(OpenFOAM REQUIRED)

enable_testing()
# Tests run with the project's environment (OpenFOAM etc files, mpirun as root, PATH).
set(CFDDEM_TEST_ENV
    WM_PROJECT=OpenFOAM WM_PROJECT_VERSION=v1912 WM_PROJECT_DIR=/usr/share/openfoam
    FOAM_SIGFPE=1 OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
    OMPI_MCA_rmaps_base_oversubscribe=1 OMPI_MCA_btl_vader_single_copy_mechanism=none
    CFDDEM_ROOT=${CMAKE_SOURCE_DIR} CFDDEM_BUILD=${CMAKE_BINARY_DIR}
    CFDDEM_PLUGIN=${CMAKE_BINARY_DIR}/lib/libliggghts_mikami.so
    CFDDEM_PYTHON=/usr/bin/python3
    PATH=${CMAKE_BINARY_DIR}/bin:/usr/local/bin:/usr/bin:/bin)
set(CFDDEM_TEST_ENV ${CFDDEM_TEST_ENV} CACHE INTERNAL "")

add_subdirectory(liggghts-plugins)
add_subdirectory(coupling)
add_subdirectory(openfoam-solver)
include(CfdDemTesting)
add_subdirectory(tests)
