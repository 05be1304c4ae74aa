# The tools behind starter copies and grading (tools/solution_regions.py, grade.py,
# make_starter.py) and what the graded suites share (tests/support/). Label `tools`.
find_program(MOTOR_PYTHON3 python3)

# What the suites' support prints (GLM values as numbers) and writes (a failed golden image's
# one folder). Its DISABLED_ cases fail on purpose, for test_grade.py below.
add_executable(support-print-test support_print_test.cpp)
target_link_libraries(support-print-test PRIVATE motor_test_support GTest::gtest_main)
target_compile_definitions(support-print-test PRIVATE GOLDEN_NAME="01_obj_loading_bunny_wireframe")
motor_target_settings(support-print-test)
set_target_properties(support-print-test PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
add_test(NAME tools.support_print COMMAND support-print-test)
set_tests_properties(tools.support_print PROPERTIES LABELS tools TIMEOUT 60)

if(MOTOR_PYTHON3)
  # Stripping and composing every marked file of the project (about 2 s).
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
  # The catalogue of mutants applies: each patch once inside its chapter's region, every
  # region with one, the named tests declared (tools/mutants.py check; no build, under 2 s).
  # A starter copy has no catalogue, and so no such test.
  if(EXISTS ${PROJECT_SOURCE_DIR}/tools/mutants.py)
    add_test(NAME tools.mutants_catalogue COMMAND ${MOTOR_PYTHON3} ${PROJECT_SOURCE_DIR}/tools/mutants.py check)
    set_tests_properties(tools.mutants_catalogue PROPERTIES LABELS tools TIMEOUT 60)
  endif()
  # Every graded assertion streams a message in the course's words (tools/check_messages.py;
  # no build, under a second; the chapters not yet done are listed in it, not failed).
  add_test(NAME tools.assertion_messages COMMAND ${MOTOR_PYTHON3} ${PROJECT_SOURCE_DIR}/tools/check_messages.py)
  set_tests_properties(tools.assertion_messages PROPERTIES LABELS tools TIMEOUT 60)
  add_test(NAME tools.check_messages COMMAND ${MOTOR_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/test_check_messages.py)
  set_tests_properties(tools.check_messages PROPERTIES LABELS tools TIMEOUT 60)
  # Each chapter README's option table lists what the program's --help lists, with the
  # same defaults (runs each chapter program's --help; well under a second).
  set(chapter_programs "")
  foreach(number 01 02 03 04 05 06 07 08)
    if(TARGET chapter-${number})
      list(APPEND chapter_programs $<TARGET_FILE:chapter-${number}>)
    endif()
  endforeach()
  add_test(NAME tools.option_tables
           COMMAND ${MOTOR_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/test_option_tables.py ${PROJECT_SOURCE_DIR}
                   ${chapter_programs})
  set_tests_properties(tools.option_tables PROPERTIES LABELS tools TIMEOUT 60)
  # The progress line of the long tools (tools/progress.py): a line a step in a log, one
  # line redrawn on a terminal (about 3 s).
  add_test(NAME tools.progress COMMAND ${MOTOR_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/test_progress.py)
  set_tests_properties(tools.progress PROPERTIES LABELS tools TIMEOUT 60)
  # The benchmark's plots drawn from the recorded run, and with two Pareto points on one pixel
  # (tools/plot_bench.py; about 2 s).
  add_test(NAME tools.plot_bench COMMAND ${MOTOR_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/test_plot_bench.py)
  set_tests_properties(tools.plot_bench PROPERTIES LABELS tools TIMEOUT 60)
  # What the grade summary makes of a failure (explanation first, one images folder, every
  # stub named), on the failing cases of support-print-test and on made-up outputs.
  add_test(NAME tools.grade_summary
           COMMAND ${MOTOR_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/test_grade.py $<TARGET_FILE:support-print-test>)
  set_tests_properties(tools.grade_summary PROPERTIES LABELS tools TIMEOUT 120)
endif()
