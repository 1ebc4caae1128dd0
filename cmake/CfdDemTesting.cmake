# cfddem_add_test(<name> LABEL <label>... [TIMEOUT <s>] [PROCESSORS <n>] COMMAND <cmd>...)
# A ctest test run in the project's environment (see CFDDEM_TEST_ENV), in its own
# scratch folder <build>/tests/<name>, so tests never write into the source tree.
function(cfddem_add_test name)
    cmake_parse_arguments(T "" "TIMEOUT;PROCESSORS" "LABEL;COMMAND" ${ARGN})
    if(NOT T_LABEL)
        message(FATAL_ERROR "cfddem_add_test(${name}): LABEL is required (plugin, solver, coupling, cases, reliability)")
    endif()
    if(NOT T_TIMEOUT)
        set(T_TIMEOUT 300)
    endif()
    if(NOT T_PROCESSORS)
        set(T_PROCESSORS 1)
    endif()
    set(_work ${CMAKE_BINARY_DIR}/tests/${name})
    file(MAKE_DIRECTORY ${_work})
    add_test(NAME ${name} COMMAND ${T_COMMAND} WORKING_DIRECTORY ${_work})
    set_tests_properties(${name} PROPERTIES
        LABELS "${T_LABEL}"
        TIMEOUT ${T_TIMEOUT}
        PROCESSORS ${T_PROCESSORS}
        # CFDDEM_REUSE_RUN (a developer's shortcut: check an earlier run's outputs again)
        # is cleared, so a test under ctest always makes what it checks
        ENVIRONMENT "${CFDDEM_TEST_ENV};CFDDEM_TEST_WORK=${_work};CFDDEM_REUSE_RUN=")
endfunction()
