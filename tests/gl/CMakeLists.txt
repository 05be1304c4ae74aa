# gl-reference: the benchmark scene drawn by Mesa's llvmpipe through EGL (surfaceless), the
# OpenGL image Motor's renderers are compared against. A tool, not a graded suite.
add_executable(gl-reference gl_reference.cpp)
target_link_libraries(gl-reference PRIVATE motor OpenGL::EGL OpenGL::OpenGL)
motor_target_settings(gl-reference)
set_target_properties(gl-reference PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)

# The reference renderer against llvmpipe (label gl; skipped where EGL cannot start).
add_executable(test-gl gl_agreement_test.cpp)
target_link_libraries(test-gl PRIVATE motor motor_test_support GTest::gtest_main)
target_compile_definitions(test-gl PRIVATE MOTOR_GL_REFERENCE="$<TARGET_FILE:gl-reference>")
add_dependencies(test-gl gl-reference)
motor_target_settings(test-gl)
set_target_properties(test-gl PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
gtest_discover_tests(test-gl DISCOVERY_MODE PRE_TEST TEST_PREFIX "gl."
  WORKING_DIRECTORY ${PROJECT_BINARY_DIR} PROPERTIES LABELS gl)

# The scene benchmark times llvmpipe as Motor's peer through this program (built beside it).
if(TARGET bench)
  add_dependencies(bench gl-reference)
endif()
