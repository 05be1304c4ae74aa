# The fuzzers' findings as ordinary tests (tests/fuzz/README.md): built by every build with
# the normal compiler, label fuzz (not graded). The inputs are in tests/fuzz/regressions/.
add_executable(test-fuzz-regressions ${PROJECT_SOURCE_DIR}/tests/fuzz/regression_test.cpp)
target_link_libraries(test-fuzz-regressions PRIVATE motor GTest::gtest_main)
target_compile_definitions(test-fuzz-regressions PRIVATE
  MOTOR_FUZZ_REGRESSIONS_DIR="${PROJECT_SOURCE_DIR}/tests/fuzz/regressions"
  MOTOR_FUZZ_CORPUS_DIR="${PROJECT_SOURCE_DIR}/tests/fuzz/corpus"
  MOTOR_FUZZ_ASSETS_DIR="${PROJECT_SOURCE_DIR}/assets")
motor_target_settings(test-fuzz-regressions)
set_target_properties(test-fuzz-regressions PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
gtest_discover_tests(test-fuzz-regressions DISCOVERY_MODE PRE_TEST TEST_PREFIX "fuzz."
  WORKING_DIRECTORY ${PROJECT_BINARY_DIR} PROPERTIES LABELS fuzz)
