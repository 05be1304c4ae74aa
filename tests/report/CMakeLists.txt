# The HTML report in a real browser (check_report.py): every image there, every formula
# typeset by the offline MathJax. Label `report`; it needs `make report` first and Chromium,
# and is skipped (exit 77) without either. About 30–45 s on a loaded 2-core machine.
find_program(MOTOR_PYTHON3 python3)
if(MOTOR_PYTHON3)
  add_test(NAME report.pages_in_chromium
           COMMAND ${MOTOR_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/check_report.py ${PROJECT_BINARY_DIR}/report/html)
  set_tests_properties(report.pages_in_chromium PROPERTIES LABELS report SKIP_RETURN_CODE 77 TIMEOUT 600)
  # Program output in the texts is captured by make report (tools/report_outputs.sh), never
  # pasted: no code block of the texts looks like the programs' output (under a second), and
  # every \verbinclude and \htmlinclude names a fragment the report's scripts write, run here
  # into a temporary folder (about 10 s; skipped until the chapter programs are built).
  add_test(NAME report.no_pasted_output
           COMMAND ${MOTOR_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/test_fragments.py pasted)
  set_tests_properties(report.no_pasted_output PROPERTIES LABELS report TIMEOUT 60)
  add_test(NAME report.fragments_written
           COMMAND ${MOTOR_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/test_fragments.py fragments ${PROJECT_BINARY_DIR})
  set_tests_properties(report.fragments_written PROPERTIES LABELS report SKIP_RETURN_CODE 77 TIMEOUT 300)
endif()
