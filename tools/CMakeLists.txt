# Tools that make the large, git-ignored assets (make assets-large); not part of any chapter.
add_executable(subdivide subdivide.cpp)
target_link_libraries(subdivide PRIVATE motor)
motor_target_settings(subdivide)
set_target_properties(subdivide PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)

# The pictures of the classic mistakes for the chapters' pages (make mistakes; docs/grading.md).
# A starter copy has no mistakes.cpp: it draws each mistake beside the right answer.
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/mistakes.cpp)
  add_executable(mistakes mistakes.cpp)
  target_link_libraries(mistakes PRIVATE motor)
  motor_target_settings(mistakes)
  set_target_properties(mistakes PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
endif()
