swarmrl_add_test(factory_test SOURCES factory_test.cpp LIBS swarmrl_transport LABELS unit)
if(SWARMRL_WITH_FASTDDS)
  target_compile_definitions(factory_test PRIVATE SWARMRL_HAVE_FASTDDS)
endif()
