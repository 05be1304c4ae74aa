
# What every suite shares: golden-image comparison, running a chapter program.
add_library(motor_test_support STATIC support/test_support.cpp)
target_include_directories(motor_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/support)
target_link_libraries(motor_test_support PUBLIC motor GTest::gtest)
target_compile_definitions(motor_test_support PUBLIC
  MOTOR_TEST_GOLDEN_DIR="${CMAKE_CURRENT_SOURCE_DIR}/golden"
  MOTOR_TEST_OUTPUT_DIR="${PROJECT_BINARY_DIR}/test-output"
  MOTOR_TEST_ASSETS_DIR="${PROJECT_SOURCE_DIR}/assets")
motor_target_settings(motor_test_support)

add_subdirectory(bench)
add_subdirectory(fuzz_regressions)
add_subdirectory(stress)
add_subdirectory(fast)
add_subdirectory(report)
add_subdirectory(tools)  # starter copies and grading: the solution regions (label tools)
add_subdirectory(gui)  # chapter 08's window under Xvfb (label gui)

# The OpenGL reference image (tests/gl/README.md): built only where EGL and desktop GL
# (libglvnd) are found, so the project configures without them.
find_package(OpenGL COMPONENTS OpenGL EGL)
if(OpenGL_OpenGL_FOUND AND OpenGL_EGL_FOUND)
  add_subdirectory(gl)
else()
  message(STATUS "gl-reference skipped: EGL or OpenGL not found "
                 "(apt-get install libegl-dev libgl-dev libegl-mesa0 libgl1-mesa-dri)")
endif()
