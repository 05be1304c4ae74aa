# Tools that make the large, git-ignored assets (make assets-large); not part of any chapter.
add_executable(subdivide subdivide.cpp)
target_link_libraries(subdivide PRIVATE motor)
motor_target_settings(subdivide)
set_target_properties(subdivide PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
