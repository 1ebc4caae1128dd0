cfddem_add_test(reliability_broken_environment LABEL reliability TIMEOUT 120
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/broken_environment.sh)
