# swarmrl_add_test(NAME SOURCES a.cpp b.cpp LIBS lib... LABELS label... [TIMEOUT seconds])
# One GoogleTest binary; every TEST in it becomes a ctest test with the labels,
# which say what a test starts:
#   unit         nothing: no process, no DDS participant
#   process      processes (the swarmrl binary, /bin/sh), no DDS
#   integration  DDS participants on loopback (and processes)
#   system       network namespaces and containers (needs root)
#   slow         trains for minutes
# Binaries labelled unit or process also build with the target
# swarmrl_unit_tests (what the asan CI step builds and runs). A test that calls
# GTEST_SKIP is reported by ctest as skipped, never as passed.
add_custom_target(swarmrl_unit_tests)
function(swarmrl_add_test name)
  cmake_parse_arguments(T "" "TIMEOUT" "SOURCES;LIBS;LABELS" ${ARGN})
  if(NOT T_TIMEOUT)
    set(T_TIMEOUT 120)
  endif()
  add_executable(${name} ${T_SOURCES})
  target_link_libraries(${name} PRIVATE swarmrl_include ${T_LIBS} GTest::gtest GTest::gmock GTest::gtest_main
    swarmrl_warnings)
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests)
  target_compile_definitions(${name} PRIVATE
    SWARMRL_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    SWARMRL_BINARY_DIR="${CMAKE_BINARY_DIR}")
  # Every DDS participant of a test outside the network namespaces stays on
  # loopback (processes the tests start inherit it); system tests set up
  # their own hosts.
  if("system" IN_LIST T_LABELS)
    set(_env "")
  else()
    set(_env "SWARMRL_LOOPBACK_ONLY=1")
  endif()
  if("unit" IN_LIST T_LABELS OR "process" IN_LIST T_LABELS)
    add_dependencies(swarmrl_unit_tests ${name})
  endif()
  gtest_discover_tests(${name}
    DISCOVERY_TIMEOUT 60
    PROPERTIES LABELS "${T_LABELS}" TIMEOUT ${T_TIMEOUT} ENVIRONMENT "${_env}"
      SKIP_REGULAR_EXPRESSION "\\[  SKIPPED \\]")
endfunction()
