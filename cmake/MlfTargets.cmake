# Project-wide compile options and the helpers every module uses.
add_library(mlf_options INTERFACE)
target_compile_options(mlf_options INTERFACE -Wall -Wextra -Wpedantic
  # GCC 12 false positives inside libstdc++ string copies and nlohmann-json's array conversion
  # (GCC bugs 105329 and 106199); our own code stays clean of both.
  -Wno-restrict -Wno-dangling-pointer)
target_include_directories(mlf_options INTERFACE ${PROJECT_SOURCE_DIR})
if(MLF_SANITIZE)
  target_compile_options(mlf_options INTERFACE -fsanitize=address,undefined -fno-omit-frame-pointer)
  target_link_options(mlf_options INTERFACE -fsanitize=address,undefined)
endif()

# mlf_add_module(NAME SOURCES ... DEPENDS ...): the library target mlf::NAME.
function(mlf_add_module name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPENDS" ${ARGN})
  add_library(mlf_${name} ${ARG_SOURCES})
  add_library(mlf::${name} ALIAS mlf_${name})
  target_link_libraries(mlf_${name} PUBLIC mlf_options ${ARG_DEPENDS})
endfunction()

# mlf_add_test(NAME SOURCES ... DEPENDS ... LABELS unit|validation|long [TIMEOUT s]):
# one GoogleTest executable registered with ctest under its labels.
function(mlf_add_test name)
  cmake_parse_arguments(ARG "" "TIMEOUT" "SOURCES;DEPENDS;LABELS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE mlf_options GTest::gtest GTest::gtest_main ${ARG_DEPENDS})
  if(NOT ARG_TIMEOUT)
    set(ARG_TIMEOUT 120)
  endif()
  add_test(NAME ${name} COMMAND ${name} WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties(${name} PROPERTIES LABELS "${ARG_LABELS}" TIMEOUT ${ARG_TIMEOUT}
    ENVIRONMENT "MLF_EXE=$<TARGET_FILE:mlf>;MLF_SOURCE_DIR=${PROJECT_SOURCE_DIR}")
endfunction()

# mlf_add_cli_test(NAME COMMAND ... LABELS ... [WILL_FAIL] [PASS_REGEX re]): run the mlf executable.
function(mlf_add_cli_test name)
  cmake_parse_arguments(ARG "WILL_FAIL" "PASS_REGEX" "COMMAND;LABELS" ${ARGN})
  add_test(NAME ${name} COMMAND $<TARGET_FILE:mlf> ${ARG_COMMAND} WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties(${name} PROPERTIES LABELS "${ARG_LABELS}" TIMEOUT 120)
  if(ARG_WILL_FAIL)
    set_tests_properties(${name} PROPERTIES WILL_FAIL TRUE)
  endif()
  if(ARG_PASS_REGEX)
    set_tests_properties(${name} PROPERTIES PASS_REGULAR_EXPRESSION "${ARG_PASS_REGEX}")
  endif()
endfunction()
