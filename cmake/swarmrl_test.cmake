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

# Fast DDS leaves the shared-memory segments of a participant that was killed
# in /dev/shm (32 MB each with our transport settings), and the fault tests
# kill participants on purpose: close to 1 GB of RAM per run of the suite,
# never freed. After the last DDS test, `fastdds shm clean` (fastdds-tools)
# removes every segment that no live process holds.
find_program(SWARMRL_FASTDDS_TOOL fastdds REQUIRED)
add_test(NAME fastdds_shm_clean COMMAND ${SWARMRL_FASTDDS_TOOL} shm clean)
set_tests_properties(fastdds_shm_clean PROPERTIES FIXTURES_CLEANUP dds_shm
  LABELS "integration;system" TIMEOUT 120)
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
  set(_fixture "")
  if("integration" IN_LIST T_LABELS OR "system" IN_LIST T_LABELS)
    set(_fixture FIXTURES_REQUIRED dds_shm)
  endif()
  gtest_discover_tests(${name}
    DISCOVERY_TIMEOUT 60
    PROPERTIES LABELS "${T_LABELS}" TIMEOUT ${T_TIMEOUT} ENVIRONMENT "${_env}"
      SKIP_REGULAR_EXPRESSION "\\[  SKIPPED \\]" ${_fixture})
endfunction()
