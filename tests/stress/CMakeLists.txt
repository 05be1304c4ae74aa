# The numerical-stability suites (label stress, not graded): tests/stress/README.md says what
# each pushes and what it measured. Everything in tests/stress/*.cpp is test-stress; a test
# that is too slow for the sanitizer build lives in tests/stress/slow/ (test-stress-slow,
# labels stress and slow, which `make test-asan` leaves out).
file(GLOB stress_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(test-stress ${stress_tests})
target_link_libraries(test-stress PRIVATE motor motor_test_support GTest::gtest_main)
motor_target_settings(test-stress)
set_target_properties(test-stress PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
gtest_discover_tests(test-stress DISCOVERY_MODE PRE_TEST TEST_PREFIX "stress."
  WORKING_DIRECTORY ${PROJECT_BINARY_DIR} PROPERTIES LABELS stress)

file(GLOB stress_slow_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/slow/*.cpp)
if(stress_slow_tests)
  add_executable(test-stress-slow ${stress_slow_tests})
  target_include_directories(test-stress-slow PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(test-stress-slow PRIVATE motor motor_test_support GTest::gtest_main)
  motor_target_settings(test-stress-slow)
  set_target_properties(test-stress-slow PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
  # Two LABELS keys: CMake 3.25 keeps only the first label of a ";"-list here.
  gtest_discover_tests(test-stress-slow DISCOVERY_MODE PRE_TEST TEST_PREFIX "stress."
    WORKING_DIRECTORY ${PROJECT_BINARY_DIR} PROPERTIES LABELS stress LABELS slow)
endif()

# Hostile input to the readers and the chapter programs (tests/stress/hostile/, label stress):
# its own executable, since it runs the eight chapter programs and so depends on them.
file(GLOB stress_hostile_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/hostile/*.cpp)
if(stress_hostile_tests)
  add_executable(test-stress-hostile ${stress_hostile_tests})
  target_link_libraries(test-stress-hostile PRIVATE motor motor_test_support GTest::gtest_main)
  foreach(number 01 02 03 04 05 06 07 08)
    target_compile_definitions(test-stress-hostile PRIVATE
      MOTOR_CHAPTER_${number}="$<TARGET_FILE:chapter-${number}>")
    add_dependencies(test-stress-hostile chapter-${number})
  endforeach()
  target_compile_definitions(test-stress-hostile PRIVATE MOTOR_SUBDIVIDE="$<TARGET_FILE:subdivide>")
  add_dependencies(test-stress-hostile subdivide)
  motor_target_settings(test-stress-hostile)
  set_target_properties(test-stress-hostile PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
  gtest_discover_tests(test-stress-hostile DISCOVERY_MODE PRE_TEST TEST_PREFIX "stress."
    WORKING_DIRECTORY ${PROJECT_BINARY_DIR} PROPERTIES LABELS stress)
endif()
