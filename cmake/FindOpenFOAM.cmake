# FindOpenFOAM: Debian's binary OpenFOAM v1912 (packages openfoam, libopenfoam) plus the
# headers of the same release, taken from Debian's `openfoam` source package by
# tools/setup.sh (the binary packages ship no headers and no wmake).
#
#   OPENFOAM_SRC   the unpacked source tree with lnInclude folders
#                  (default ~/.cache/cfddem/openfoam-src)
#
# Provides openfoam_target(<target> <lib>...): compile flags matching Debian's build and
# the include/link lines of the named OpenFOAM libraries (OpenFOAM, finiteVolume, ...).

set(OPENFOAM_SRC "$ENV{HOME}/.cache/cfddem/openfoam-src" CACHE PATH
    "OpenFOAM v1912 source tree with lnInclude folders (made by tools/setup.sh)")
find_library(OPENFOAM_LIBRARY OpenFOAM PATHS /usr/lib NO_DEFAULT_PATH)
set(OPENFOAM_PROJECT_DIR /usr/share/openfoam)

set(_why "")
if(NOT OPENFOAM_LIBRARY)
    set(_why "Debian's OpenFOAM libraries (/usr/lib/libOpenFOAM.so) are missing: run tools/setup.sh or apt-get install openfoam libopenfoam")
elseif(NOT EXISTS ${OPENFOAM_SRC}/src/OpenFOAM/lnInclude/label.H
       OR NOT EXISTS ${OPENFOAM_SRC}/src/finiteVolume/lnInclude/fvCFD.H)
    set(_why "OpenFOAM v1912 headers not found under OPENFOAM_SRC=${OPENFOAM_SRC} (need src/*/lnInclude): run tools/setup.sh, which fetches Debian's openfoam source package and creates them, or pass -DOPENFOAM_SRC=<tree>")
elseif(NOT EXISTS ${OPENFOAM_PROJECT_DIR}/etc/controlDict)
    set(_why "${OPENFOAM_PROJECT_DIR}/etc/controlDict missing: the openfoam package is incomplete; reinstall it")
endif()
if(_why)
    set(OpenFOAM_FOUND FALSE)
    if(OpenFOAM_FIND_REQUIRED)
        message(FATAL_ERROR "OpenFOAM: ${_why}")
    endif()
    return()
endif()
set(OpenFOAM_FOUND TRUE)
message(STATUS "OpenFOAM v1912: libraries ${OPENFOAM_LIBRARY}, headers ${OPENFOAM_SRC}")

# Debian's build flags (WM_DP, 32-bit labels, C++11)
set(OPENFOAM_DEFINITIONS OPENFOAM=1912 WM_DP WM_LABEL_SIZE=32 NoRepository linux64 WM_ARCH_OPTION=64)
set(OPENFOAM_OPTIONS -m64 -pthread -ftemplate-depth-100
    -Wno-unused-parameter -Wno-invalid-offsetof -Wno-attributes -Wno-unknown-pragmas
    -Wno-deprecated-copy -Wno-class-memaccess)

# openfoam_target(<target> SOURCES_OF <src dir>... LIBS <lib>...)
#   SOURCES_OF  folders under src/ whose lnInclude is put on the include path
#   LIBS        Debian's OpenFOAM libraries to link (libOpenFOAM is always linked)
function(openfoam_target target)
    cmake_parse_arguments(OF "" "" "SOURCES_OF;LIBS" ${ARGN})
    set(_inc ${OPENFOAM_SRC}/src/OpenFOAM/lnInclude ${OPENFOAM_SRC}/src/OSspecific/POSIX/lnInclude)
    foreach(_dir ${OF_SOURCES_OF})
        if(NOT EXISTS ${OPENFOAM_SRC}/src/${_dir}/lnInclude)
            message(FATAL_ERROR "OpenFOAM: ${OPENFOAM_SRC}/src/${_dir}/lnInclude missing: add ${_dir} to the lnInclude list in tools/setup.sh and remove ${OPENFOAM_SRC}/.lnInclude-done")
        endif()
        list(APPEND _inc ${OPENFOAM_SRC}/src/${_dir}/lnInclude)
    endforeach()
    target_include_directories(${target} SYSTEM PRIVATE ${_inc})
    target_compile_definitions(${target} PRIVATE ${OPENFOAM_DEFINITIONS})
    target_compile_options(${target} PRIVATE ${OPENFOAM_OPTIONS})
    target_link_directories(${target} PRIVATE /usr/lib)
    target_link_options(${target} PRIVATE -Wl,--add-needed -Wl,--no-as-needed)
    target_link_libraries(${target} PRIVATE ${OF_LIBS} OpenFOAM dl m)
    set_target_properties(${target} PROPERTIES BUILD_RPATH /usr/lib INSTALL_RPATH /usr/lib)
endfunction()
