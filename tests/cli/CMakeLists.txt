swarmrl_add_test(cli_test SOURCES cli_test.cpp LABELS unit)
add_dependencies(cli_test swarmrl)
