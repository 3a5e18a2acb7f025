swarmrl_add_test(cli_test SOURCES cli_test.cpp LABELS process)
add_dependencies(cli_test swarmrl)
swarmrl_add_test(env_commands_test SOURCES env_commands_test.cpp LIBS nlohmann_json::nlohmann_json LABELS process)
add_dependencies(env_commands_test swarmrl)
swarmrl_add_test(config_resolution_test SOURCES config_resolution_test.cpp LIBS swarmrl_app LABELS unit)
swarmrl_add_test(episode_render_test SOURCES episode_render_test.cpp LIBS swarmrl_app LABELS unit)
# bench/seeds.sh end to end on a tiny config (trains and evaluates: a process test).
swarmrl_add_test(seeds_script_test SOURCES seeds_script_test.cpp LABELS process TIMEOUT 300)
add_dependencies(seeds_script_test swarmrl)
# Every kind of bad input tried against the binary (bench/bad_inputs.sh):
# each one refused with a message and an exit code below 128, no hang.
add_test(NAME bad_inputs COMMAND bash ${PROJECT_SOURCE_DIR}/bench/bad_inputs.sh)
set_tests_properties(bad_inputs PROPERTIES LABELS process TIMEOUT 300
  ENVIRONMENT "SWARMRL=$<TARGET_FILE:swarmrl>")
