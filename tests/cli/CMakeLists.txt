swarmrl_add_test(cli_test SOURCES cli_test.cpp LABELS unit)
add_dependencies(cli_test swarmrl)
swarmrl_add_test(env_commands_test SOURCES env_commands_test.cpp LIBS nlohmann_json::nlohmann_json LABELS unit)
add_dependencies(env_commands_test swarmrl)
