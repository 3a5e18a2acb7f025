# The `swarmrl` Python module (pybind11): a NumPy vector env over
# env::EnvBatch, a PettingZoo-style parallel env over env::CoverageEnv,
# checkpoint policies and checkpoint export. Built into build/<preset>/python/
# only when Python's headers, NumPy and pybind11 are present
# (deploy/bootstrap.sh installs them); the C++ build never needs them.
option(SWARMRL_PYTHON "Build the swarmrl Python module when pybind11 and NumPy are found" ON)
if(NOT SWARMRL_PYTHON)
  message(STATUS "swarmrl: Python module off (SWARMRL_PYTHON=OFF)")
  return()
endif()

# An ASan/UBSan module would need the sanitizer runtime preloaded into the
# interpreter; the asan preset tests the C++ code alone.
if(CMAKE_CXX_FLAGS MATCHES "-fsanitize")
  message(STATUS "swarmrl: Python module off under the sanitizers")
  return()
endif()

# Debian's interpreter is the one python3-numpy and pybind11-dev belong to; a
# pyenv or venv python first on PATH has neither. -DPython3_EXECUTABLE=...
# picks another.
if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3)
endif()
find_package(Python3 COMPONENTS Interpreter Development.Module NumPy)
if(Python3_FOUND)
  find_package(pybind11 CONFIG QUIET)
endif()
if(NOT Python3_FOUND OR NOT Python3_NumPy_FOUND OR NOT pybind11_FOUND)
  message(STATUS "swarmrl: Python module off (needs python3-dev, python3-numpy and pybind11-dev)")
  return()
endif()
message(STATUS "swarmrl: Python module on (${Python3_EXECUTABLE}, Python ${Python3_VERSION}, "
  "NumPy ${Python3_NumPy_VERSION}, pybind11 ${pybind11_VERSION})")

# The module is a shared object, so every static library it links must be
# position-independent. -fno-semantic-interposition keeps GCC inlining
# their functions as it does in the executables' PIE code.
set(_swarmrl_py_libs swarmrl_proto swarmrl_config swarmrl_env swarmrl_learner swarmrl_security
  swarmrl_app_config)
set_target_properties(${_swarmrl_py_libs} PROPERTIES POSITION_INDEPENDENT_CODE ON)
foreach(_lib IN LISTS _swarmrl_py_libs)
  target_compile_options(${_lib} PRIVATE $<$<CXX_COMPILER_ID:GNU>:-fno-semantic-interposition>)
endforeach()

# swarmrl_app_config: the module resolves --config/--set exactly as the
# command line does, without linking the command line's DDS processes.
pybind11_add_module(swarmrl_python MODULE
  module.cpp
  config.cpp
  vec_env.cpp
  parallel_env.cpp
  policy.cpp
  checkpoint_export.cpp
)
set_target_properties(swarmrl_python PROPERTIES
  OUTPUT_NAME swarmrl
  LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/python)
target_link_libraries(swarmrl_python PRIVATE swarmrl_include swarmrl_app_config swarmrl_learner
  swarmrl_env swarmrl_config swarmrl_security CLI11::CLI11 swarmrl_warnings)

set(SWARMRL_PYTHON_MODULE_DIR ${CMAKE_BINARY_DIR}/python CACHE INTERNAL "")
set(SWARMRL_PYTHON_EXECUTABLE ${Python3_EXECUTABLE} CACHE INTERNAL "")
