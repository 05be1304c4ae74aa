# common/: Motor's code in four layers, each its own library. A layer is compiled with its
# own include/ folder and those of the layers it is built on, and no other, so a header that
# reaches up a layer is a compile error (tests/tools/test_layers.py checks the sources too).
#
#   folder     target          holds                                            built on
#   course/    motor_course    what chapters 01-08 teach, and its base          GLM, tinyobjloader,
#                              (errors, images, assets, the stopwatch)          stb, nlohmann-json
#   plumbing/  motor_plumbing  what the programs share: options, keys, overlay, the course
#                              figures (SVG, canvas), timing lines, memory
#   measure/   motor_measure   the double-precision reference renderer, image   the course
#                              metrics
#   fast/      motor_fast      the fast renderer: bins, visibility buffer,      the course
#                              vectorised shading, threads, fast math
#
# A starter copy (tools/make_starter.py) has no fast/ and no reference renderer: they would
# show the answers. Every layer but the course is therefore optional here, and `motor` is
# whatever this tree has of all four (the tools and the test suites link it).

# motor_layer(target folder [dependencies...]): a static library of folder/src/*.cpp with
# folder/include public; nothing when the folder has no sources.
function(motor_layer target folder)
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${folder}/src/*.cpp)
  if(NOT sources)
    return()
  endif()
  add_library(${target} STATIC ${sources})
  target_include_directories(${target} PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/${folder}/include)
  target_link_libraries(${target} PUBLIC ${ARGN})
  motor_target_settings(${target})
endfunction()

motor_layer(motor_course course glm::glm)
target_link_libraries(motor_course PRIVATE tinyobjloader::tinyobjloader PkgConfig::STB
                      nlohmann_json::nlohmann_json)
# The committed assets, found wherever the program is run from (MOTOR_ASSETS and
# --assets override it).
target_compile_definitions(motor_course PRIVATE MOTOR_ASSETS_DIR="${PROJECT_SOURCE_DIR}/assets")
# GLM's experimental extensions (norm, string_cast) are used in a few places.
target_compile_definitions(motor_course PUBLIC GLM_ENABLE_EXPERIMENTAL)

motor_layer(motor_plumbing plumbing motor_course)
# CLI11 parses the programs' words behind cli.hpp, whose users never see it.
target_link_libraries(motor_plumbing PRIVATE CLI11::CLI11)
motor_layer(motor_measure measure motor_course)
motor_layer(motor_fast fast motor_course)

if(TARGET motor_fast)
  # The fast renderer runs its bands on every core with OpenMP; without it the pragmas are
  # ignored and it runs on one thread.
  find_package(OpenMP COMPONENTS CXX)
  if(OpenMP_CXX_FOUND)
    target_link_libraries(motor_fast PRIVATE OpenMP::OpenMP_CXX)
  endif()
  # Its loops vectorise only where sqrt() need not set errno and a select may compute both of
  # its sides (no trapping); neither changes a value. And no multiply-add may be fused where
  # render() has none, so that its images equal render()'s bit for bit on any CPU. `omp simd`
  # (also without OpenMP) and `GCC ivdep` mark the loops whose iterations are independent;
  # ivdep where the loop calls the course's terms, whose vectors omp simd keeps in memory.
  set_source_files_properties(${CMAKE_CURRENT_SOURCE_DIR}/fast/src/fast_render.cpp PROPERTIES
    COMPILE_OPTIONS "-fno-math-errno;-fno-trapping-math;-ffp-contract=off;-fopenmp-simd")
  # Chapter 08 offers --renderer fast only where the tree has it.
  target_compile_definitions(motor_fast INTERFACE MOTOR_HAVE_FAST_RENDERER=1)
endif()

add_library(motor INTERFACE)
foreach(layer motor_course motor_plumbing motor_measure motor_fast)
  if(TARGET ${layer})
    target_link_libraries(motor INTERFACE ${layer})
  endif()
endforeach()
