# One folder of tests per part; each is a ctest label (ctest -L plugin, ...).
include(CfdDemTesting)
foreach(part plugin solver coupling cases reliability)
    if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${part}/CMakeLists.txt)
        add_subdirectory(${part})
    endif()
endforeach()
