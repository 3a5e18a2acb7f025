swarmrl_add_test(config_io_test SOURCES config_io_test.cpp LIBS swarmrl_config LABELS unit)
