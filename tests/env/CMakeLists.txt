swarmrl_add_test(rng_test SOURCES rng_test.cpp LIBS swarmrl_env LABELS unit)
