# Chapter 08's window tested as a user would (label gui, README.md here): Xvfb, xdotool key
# presses, ImageMagick screenshots, each compared with the offline --keys render. The script
# exits 77 (skipped) when Xvfb, xdotool or ImageMagick is missing, no X server starts, or
# chapter-08 was built without SDL2. Not in the sanitizer build: SDL's and Xlib's own
# allocations would be reported as leaks.
find_program(MOTOR_PYTHON3 python3)
if(TARGET chapter-08 AND MOTOR_PYTHON3 AND NOT MOTOR_SANITIZE)
  add_test(NAME gui.window_matches_keys
    COMMAND ${MOTOR_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/window_test.py
            --program $<TARGET_FILE:chapter-08>
            --work ${PROJECT_BINARY_DIR}/test-output/gui
            --assets ${PROJECT_SOURCE_DIR}/assets)
  set_tests_properties(gui.window_matches_keys PROPERTIES LABELS gui SKIP_RETURN_CODE 77 TIMEOUT 120)
endif()

# The keys and the overlay without a window (controls.hpp, overlay.hpp): no X server needed.
add_executable(test-gui ${CMAKE_CURRENT_SOURCE_DIR}/controls_test.cpp)
target_link_libraries(test-gui PRIVATE motor motor_test_support GTest::gtest_main)
motor_target_settings(test-gui)
set_target_properties(test-gui PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
gtest_discover_tests(test-gui DISCOVERY_MODE PRE_TEST TEST_PREFIX "gui."
  WORKING_DIRECTORY ${PROJECT_BINARY_DIR} PROPERTIES LABELS gui)
