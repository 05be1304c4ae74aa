# The solution-region tools behind starter copies and grading (tools/solution_regions.py):
# stripping and composing every marked file of the project. Label `tools`; about 2 s.
find_program(MOTOR_PYTHON3 python3)
if(MOTOR_PYTHON3)
  add_test(NAME tools.solution_regions
           COMMAND ${MOTOR_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/test_solution_regions.py)
  set_tests_properties(tools.solution_regions PROPERTIES LABELS tools TIMEOUT 120)
  # The layers of common/ include only downwards, and the course nothing beyond its libraries.
  add_test(NAME tools.layers COMMAND ${MOTOR_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/test_layers.py)
  set_tests_properties(tools.layers PROPERTIES LABELS tools TIMEOUT 60)
  add_test(NAME tools.answer_search COMMAND ${MOTOR_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/test_answer_search.py)
  set_tests_properties(tools.answer_search PROPERTIES LABELS tools TIMEOUT 60)
  # No starter copy holds its chapter's answers outside the student's regions (well under 5 s).
  add_test(NAME tools.starter_holds_no_answers
           COMMAND ${MOTOR_PYTHON3} ${PROJECT_SOURCE_DIR}/tools/make_starter.py answers)
  set_tests_properties(tools.starter_holds_no_answers PROPERTIES LABELS tools TIMEOUT 120)
endif()
