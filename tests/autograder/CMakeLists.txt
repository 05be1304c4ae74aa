# The Gradescope autograder of chapter 04 built, unpacked into a root of its own and run on
# two submissions, the starter copy and the solution (test_autograder.py). Label autograder:
# it takes minutes, so make test leaves it out (ctest --preset autograder runs it).
find_program(MOTOR_PYTHON3 python3)
if(MOTOR_PYTHON3)
  add_test(NAME autograder.chapter_04
           COMMAND ${MOTOR_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/test_autograder.py --chapter 04
                   --work ${PROJECT_BINARY_DIR}/autograder-test)
  set_tests_properties(autograder.chapter_04 PROPERTIES LABELS autograder TIMEOUT 3600)
endif()
