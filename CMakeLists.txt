cmake_minimum_required(VERSION 3.25)
project(swarmrl VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

# CI builds with -Werror; a developer's build warns only.
if(DEFINED ENV{CI} AND "$ENV{CI}" STREQUAL "true")
  set(_werror_default ON)
else()
  set(_werror_default OFF)
endif()
option(SWARMRL_WERROR "Treat warnings as errors" ${_werror_default})
option(SWARMRL_NATIVE "Optimise for this machine's CPU (-march=native)" ON)
option(SWARMRL_WITH_FASTDDS "Build the Fast DDS transport backend" ON)
option(SWARMRL_WITH_CYCLONEDDS "Build the Cyclone DDS transport backend" ON)

find_package(Protobuf 3.21 REQUIRED)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(CLI11 REQUIRED)
find_package(spdlog REQUIRED)
find_package(nlohmann_json 3.11 REQUIRED)
find_package(Threads REQUIRED)
find_package(OpenSSL 3 REQUIRED)  # DDS-Security files (runtime/security)
find_package(GTest REQUIRED)
find_package(benchmark REQUIRED)
if(SWARMRL_WITH_FASTDDS)
  find_package(fastcdr REQUIRED)
  find_package(fastrtps 2.9 REQUIRED)
endif()
if(SWARMRL_WITH_CYCLONEDDS)
  find_package(CycloneDDS 0.10 REQUIRED)
endif()

# Every project include is path-qualified from the source root
# (#include "env/scenario.h") or, for generated headers, the build root
# (#include "idl/swarmrl.pb.h"). What a folder keeps private sits in its
# internal/ subfolder; tests/architecture checks the include lines.
add_library(swarmrl_include INTERFACE)
target_include_directories(swarmrl_include INTERFACE ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR})

# Warnings for the project's own targets (not for generated code).
add_library(swarmrl_warnings INTERFACE)
target_compile_options(swarmrl_warnings INTERFACE -Wall -Wextra -Wpedantic
  $<$<BOOL:${SWARMRL_WERROR}>:-Werror>)
add_library(swarmrl_optimize INTERFACE)
if(SWARMRL_NATIVE)
  target_compile_options(swarmrl_optimize INTERFACE -march=native)
endif()

enable_testing()
include(GoogleTest)
include(cmake/swarmrl_test.cmake)

add_subdirectory(idl)
add_subdirectory(env)
add_subdirectory(learner)
add_subdirectory(actor)
add_subdirectory(runtime)
add_subdirectory(app)
# After the libraries it links: it makes them position-independent.
add_subdirectory(python)
add_subdirectory(bench)
add_subdirectory(tests)
