# The course, in order: one add_chapter a chapter (cmake/Motor.cmake).
add_chapter(01 obj_loading)
add_chapter(02 camera_matrices)
add_chapter(03 projection)
add_chapter(04 scan_conversion)
add_chapter(05 normals)
add_chapter(06 phong_gouraud)
add_chapter(07 textures)
add_chapter(08 full_scene)

# Chapter 08's window (--window, make view): on SDL2 when the top level found it; without
# SDL2 window.cpp is a stub that says so, and everything else builds the same.
if(TARGET chapter-08)
  target_sources(chapter-08 PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/08_full_scene/window.cpp)
  # --renderer fast, where the tree has the fast renderer (a starter copy does not: then the
  # program draws with render(), the renderer the chapter teaches).
  if(TARGET motor_fast)
    target_link_libraries(chapter-08 PRIVATE motor_fast)
  endif()
  if(MOTOR_HAVE_SDL2)
    target_link_libraries(chapter-08 PRIVATE PkgConfig::SDL2)
    target_compile_definitions(chapter-08 PRIVATE MOTOR_HAVE_SDL2=1)
  endif()
endif()

# Every chapters/NN_name folder must be one of the above: a folder left out is a failing
# check (a warning now and a failing test in CTest), not a silent rot.
file(GLOB chapter_dirs RELATIVE ${CMAKE_CURRENT_SOURCE_DIR} CONFIGURE_DEPENDS
     ${CMAKE_CURRENT_SOURCE_DIR}/[0-9][0-9]_*)
foreach(dir ${chapter_dirs})
  string(SUBSTRING ${dir} 0 2 number)
  if(IS_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/${dir} AND NOT TARGET chapter-${number})
    set(why "chapters/${dir} is not registered: add add_chapter(${number} ...) to chapters/CMakeLists.txt")
    message(WARNING "${why}")
    add_test(NAME chapter-${number}.is_registered COMMAND ${CMAKE_COMMAND} -E echo "${why}")
    set_tests_properties(chapter-${number}.is_registered PROPERTIES PASS_REGULAR_EXPRESSION "^$"
      LABELS "chapter-${number};graded")
  endif()
endforeach()
