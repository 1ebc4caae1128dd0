cfddem_add_test(cases_lacey_index LABEL cases TIMEOUT 60
    COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/test_lacey.py)
cfddem_add_test(cases_monitor LABEL cases TIMEOUT 60
    COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/test_monitor.py)
