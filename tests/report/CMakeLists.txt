# The HTML report in a real browser (check_report.py): every image there, every formula
# typeset by the offline MathJax. Label `report`; it needs `make report` first and Chromium,
# and is skipped (exit 77) without either. About 30–45 s on a loaded 2-core machine.
find_program(MOTOR_PYTHON3 python3)
if(MOTOR_PYTHON3)
  add_test(NAME report.pages_in_chromium
           COMMAND ${MOTOR_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/check_report.py ${PROJECT_BINARY_DIR}/report/html)
  set_tests_properties(report.pages_in_chromium PROPERTIES LABELS report SKIP_RETURN_CODE 77 TIMEOUT 600)
endif()
