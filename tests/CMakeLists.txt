
# What every suite shares: golden-image comparison, running a chapter program.
add_library(motor_test_support STATIC support/test_support.cpp)
target_include_directories(motor_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/support)
target_link_libraries(motor_test_support PUBLIC motor GTest::gtest)
target_compile_definitions(motor_test_support PUBLIC
  MOTOR_TEST_GOLDEN_DIR="${CMAKE_CURRENT_SOURCE_DIR}/golden"
  MOTOR_TEST_OUTPUT_DIR="${PROJECT_BINARY_DIR}/test-output"
  MOTOR_TEST_ASSETS_DIR="${PROJECT_SOURCE_DIR}/assets")
motor_target_settings(motor_test_support)

add_subdirectory(fuzz_regressions)
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/report)  # a starter copy has none (tools/make_starter.py)
  add_subdirectory(report)
endif()
add_subdirectory(tools)  # starter copies and grading: the solution regions (label tools)

# The suites of the renderers a starter copy leaves out (tools/make_starter.py): the fast
# renderer and the double-precision reference. A grade of a starter copy builds this tests/
# folder with the copy's common/, so the test is on the targets, not on the folders.
set(MOTOR_HAVE_REFERENCE FALSE)
if(EXISTS ${PROJECT_SOURCE_DIR}/common/measure/src/reference.cpp)
  set(MOTOR_HAVE_REFERENCE TRUE)
endif()
if(TARGET motor_fast AND MOTOR_HAVE_REFERENCE)
  add_subdirectory(bench)
  add_subdirectory(stress)
  add_subdirectory(fast)
  add_subdirectory(gui)  # chapter 08's window under Xvfb (label gui): its B key re-shades
  add_subdirectory(autograder)  # make autograder's zip, end to end (label autograder): it holds the reference
else()
  message(STATUS "the suites of the fast and the reference renderer skipped: this tree has neither (a starter copy)")
endif()

# The OpenGL reference image (tests/gl/README.md): built only where EGL and desktop GL
# (libglvnd) are found, so the project configures without them, and where the tree has the
# reference renderer it is held against.
find_package(OpenGL COMPONENTS OpenGL EGL)
if(OpenGL_OpenGL_FOUND AND OpenGL_EGL_FOUND AND MOTOR_HAVE_REFERENCE)
  add_subdirectory(gl)
elseif(NOT MOTOR_HAVE_REFERENCE)
  message(STATUS "gl-reference skipped: this tree has no reference renderer (a starter copy)")
else()
  message(STATUS "gl-reference skipped: EGL or OpenGL not found "
                 "(apt-get install libegl-dev libgl-dev libegl-mesa0 libgl1-mesa-dri)")
endif()
