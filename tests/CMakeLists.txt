# One folder of tests per part; each is a ctest label (ctest -L plugin, ...).
include(CfdDemTesting)
foreach(part plugin solver coupling cases reliability)
    add_subdirectory(${part})
endforeach()
