cmake_minimum_required(VERSION 3.25)
project(motor VERSION 0.1 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

# Anything that is run or timed is built optimised unless asked otherwise.
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(MOTOR_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(MOTOR_FUZZ "Also build the libFuzzer targets of tests/fuzz (clang++ only; make fuzz)" OFF)

# Through ccache when it is installed (make setup installs it): every preset's folder, and the
# scratch copies that grading, the mutants and the autograder build, compile from one cache.
find_program(MOTOR_CCACHE ccache)
if(MOTOR_CCACHE AND NOT CMAKE_CXX_COMPILER_LAUNCHER)
  set(CMAKE_CXX_COMPILER_LAUNCHER ${MOTOR_CCACHE} CACHE STRING "The compiler launcher (ccache where found)")
endif()

# Every dependency is a Debian 12 package; `make setup` installs them.
find_package(glm CONFIG REQUIRED)
find_package(tinyobjloader CONFIG REQUIRED)   # no version: Debian's says "2rc10"
find_package(PkgConfig REQUIRED)
pkg_check_modules(STB REQUIRED IMPORTED_TARGET stb)  # libstb.so holds the implementations
find_package(nlohmann_json CONFIG REQUIRED)
find_package(CLI11 CONFIG REQUIRED)          # the programs' options (common/plumbing/src/cli.cpp)
find_package(GTest CONFIG REQUIRED)
find_package(benchmark CONFIG)
# Optional: chapter 08's window (--window, make view; libsdl2-dev). Without it the rest builds.
option(MOTOR_WINDOW "Build chapter 08's --window on SDL2 when pkg-config finds sdl2" ON)
set(MOTOR_HAVE_SDL2 FALSE)
if(MOTOR_WINDOW)
  pkg_check_modules(SDL2 QUIET IMPORTED_TARGET sdl2)
  set(MOTOR_HAVE_SDL2 ${SDL2_FOUND})
endif()
if(NOT MOTOR_HAVE_SDL2)
  message(STATUS "chapter-08 --window unavailable: SDL2 not found or MOTOR_WINDOW off (apt-get install libsdl2-dev)")
endif()

include(cmake/Motor.cmake)

enable_testing()
add_subdirectory(common)
add_subdirectory(chapters)
add_subdirectory(tests)
add_subdirectory(tools)
add_subdirectory(docs)
if(MOTOR_FUZZ)
  add_subdirectory(tests/fuzz)
endif()
