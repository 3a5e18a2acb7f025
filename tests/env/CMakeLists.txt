swarmrl_add_test(rng_test SOURCES rng_test.cpp LIBS swarmrl_env LABELS unit)
swarmrl_add_test(scenario_test SOURCES scenario_test.cpp LIBS swarmrl_env LABELS unit)
swarmrl_add_test(layout_test SOURCES layout_test.cpp LIBS swarmrl_env LABELS unit)
swarmrl_add_test(coverage_env_test SOURCES coverage_env_test.cpp LIBS swarmrl_env LABELS unit)
