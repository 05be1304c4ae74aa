# Shared build settings and the one function that adds a chapter.
include(GoogleTest)

# Warnings, each for a reason.
set(MOTOR_WARNINGS
  -Wall -Wextra   # the common mistakes
  -Wpedantic      # standard C++ only, so the course builds with any compiler
  -Wshadow        # a local hiding a member is a classic bug in pipeline code
)

set(MOTOR_SANITIZER_FLAGS -fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=all)

# Applies Motor's warnings and, in the sanitizer build, the sanitizers to a target.
function(motor_target_settings target)
  target_compile_options(${target} PRIVATE ${MOTOR_WARNINGS})
  if(MOTOR_SANITIZE)
    target_compile_options(${target} PRIVATE ${MOTOR_SANITIZER_FLAGS})
    target_link_options(${target} PRIVATE ${MOTOR_SANITIZER_FLAGS})
  endif()
endfunction()

# add_chapter(NN name): the program chapter-NN from chapters/NN_name/main.cpp and its graded
# suite test-NN from tests/NN_name/*.cpp, with CTest labels chapter-NN and graded.
function(add_chapter number name)
  set(folder ${PROJECT_SOURCE_DIR}/chapters/${number}_${name})
  set(suite ${PROJECT_SOURCE_DIR}/tests/${number}_${name})
  # A chapter folder that cannot be built is a failing check, not a silent rot: the
  # configure step warns and CTest gets a test that fails saying why.
  file(GLOB tests CONFIGURE_DEPENDS ${suite}/*.cpp)
  if(NOT EXISTS ${folder}/main.cpp OR NOT tests)
    set(why "chapter ${number}_${name} needs chapters/${number}_${name}/main.cpp and a suite in tests/${number}_${name}/")
    message(WARNING "${why}")
    add_test(NAME chapter-${number}.is_built COMMAND ${CMAKE_COMMAND} -E echo "${why}")
    set_tests_properties(chapter-${number}.is_built PROPERTIES WILL_FAIL FALSE
      PASS_REGULAR_EXPRESSION "^$" LABELS "chapter-${number};graded")
    return()
  endif()

  # A chapter's program is built on the course and the programs' plumbing; chapter 08 also
  # on the fast renderer where the tree has it (its CMake line below, in chapters/).
  add_executable(chapter-${number} ${folder}/main.cpp)
  target_link_libraries(chapter-${number} PRIVATE motor_course motor_plumbing)
  motor_target_settings(chapter-${number})
  set_target_properties(chapter-${number} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)

  add_executable(test-${number} ${tests})
  target_link_libraries(test-${number} PRIVATE motor motor_test_support GTest::gtest_main)
  target_compile_definitions(test-${number} PRIVATE
    MOTOR_CHAPTER_PROGRAM="$<TARGET_FILE:chapter-${number}>")
  motor_target_settings(test-${number})
  add_dependencies(test-${number} chapter-${number})
  set_target_properties(test-${number} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
  # Two LABELS keys: CMake 3.25 keeps only the first label of a ";"-list here.
  gtest_discover_tests(test-${number}
    DISCOVERY_MODE PRE_TEST
    TEST_PREFIX "chapter-${number}."
    WORKING_DIRECTORY ${PROJECT_BINARY_DIR}
    XML_OUTPUT_DIR ${PROJECT_BINARY_DIR}/results
    PROPERTIES LABELS chapter-${number} LABELS graded)
endfunction()
