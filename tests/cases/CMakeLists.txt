cfddem_add_test(cases_lacey_index LABEL cases TIMEOUT 60
    COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/test_lacey.py)
cfddem_add_test(cases_monitor LABEL cases TIMEOUT 60
    COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/test_monitor.py)
cfddem_add_test(cases_agglomerates LABEL cases TIMEOUT 60
    COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/test_agglomerates.py)
# the default case's short form: settling, dry and wet coupled runs at once (2 cores)
cfddem_add_test(cases_quickstart_short LABEL cases TIMEOUT 2400 PROCESSORS 2
    COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/test_quickstart.py)
# CFDEMcoupling migration: cfddem import-cfdem on a CFDEM-style settling case, the run
# against the Di Felice terminal velocity, refused variants (tests/cases/cfdem-settling)
cfddem_add_test(cases_cfdem_import LABEL cases TIMEOUT 300
    COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/test_cfdem_import.py)
