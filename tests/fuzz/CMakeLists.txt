# The libFuzzer targets (tests/fuzz/README.md): configured only with -DMOTOR_FUZZ=ON in a
# build folder of its own whose compiler is clang++ (`make fuzz` makes build-fuzz).
if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "MOTOR_FUZZ=ON needs clang++ (libFuzzer): "
                      "cmake -B build-fuzz -DCMAKE_CXX_COMPILER=clang++ -DMOTOR_FUZZ=ON")
endif()

# The code under test gets coverage instrumentation and the sanitizers; the fuzz targets
# also get libFuzzer's main. Every other program in this build folder links the libraries of common/ too,
# so the sanitizer runtimes go with it (INTERFACE link options).
set(MOTOR_FUZZ_SANITIZERS -fsanitize=address,undefined -fno-sanitize-recover=all
                          -fno-omit-frame-pointer -g)
foreach(layer motor_course motor_plumbing motor_measure motor_fast)
  if(TARGET ${layer})
    target_compile_options(${layer} PRIVATE -fsanitize=fuzzer-no-link ${MOTOR_FUZZ_SANITIZERS})
  endif()
endforeach()
target_link_options(motor INTERFACE -fsanitize=address,undefined)

# stb_image instrumented (see stb_image_instrumented.cpp): third-party code, its warnings off.
add_library(motor_fuzz_stb OBJECT stb_image_instrumented.cpp)
target_link_libraries(motor_fuzz_stb PRIVATE PkgConfig::STB)
target_compile_options(motor_fuzz_stb PRIVATE -w -fsanitize=fuzzer-no-link ${MOTOR_FUZZ_SANITIZERS})

foreach(target fuzz_obj fuzz_scene fuzz_texture)
  add_executable(${target} ${target}.cpp $<TARGET_OBJECTS:motor_fuzz_stb>)
  target_link_libraries(${target} PRIVATE motor nlohmann_json::nlohmann_json)
  motor_target_settings(${target})
  target_compile_options(${target} PRIVATE -fsanitize=fuzzer ${MOTOR_FUZZ_SANITIZERS})
  target_link_options(${target} PRIVATE -fsanitize=fuzzer ${MOTOR_FUZZ_SANITIZERS})
  target_compile_definitions(${target} PRIVATE MOTOR_FUZZ_ASSETS_DIR="${PROJECT_SOURCE_DIR}/assets")
  set_target_properties(${target} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
endforeach()
add_custom_target(fuzz-all DEPENDS fuzz_obj fuzz_scene fuzz_texture)
