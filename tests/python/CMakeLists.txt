# The Python module's tests (NumPy only), when the module is built. They
# start the swarmrl binary (rollout, train --local, eval): label process.
if(NOT TARGET swarmrl_python)
  return()
endif()
add_test(NAME python_module COMMAND ${SWARMRL_PYTHON_EXECUTABLE}
  ${CMAKE_CURRENT_SOURCE_DIR}/test_swarmrl.py -v)
set_tests_properties(python_module PROPERTIES LABELS process TIMEOUT 300
  ENVIRONMENT "PYTHONPATH=${SWARMRL_PYTHON_MODULE_DIR};SWARMRL_BINARY=$<TARGET_FILE:swarmrl>;SWARMRL_SOURCE_DIR=${PROJECT_SOURCE_DIR}")
add_dependencies(swarmrl_unit_tests swarmrl_python)
