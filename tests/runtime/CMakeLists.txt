swarmrl_add_test(factory_test SOURCES factory_test.cpp LIBS swarmrl_transport LABELS unit)
if(SWARMRL_WITH_FASTDDS)
  target_compile_definitions(factory_test PRIVATE SWARMRL_HAVE_FASTDDS)
endif()
if(SWARMRL_WITH_FASTDDS)
  add_subdirectory(fastdds)
endif()
if(SWARMRL_WITH_CYCLONEDDS)
  add_subdirectory(cyclonedds)
endif()
# runtime/process: pure pieces (no DDS traffic).
swarmrl_add_test(process_test SOURCES batch_assembler_test.cpp fragment_codec_test.cpp
  transport_config_test.cpp monitor_view_test.cpp supervisor_test.cpp
  LIBS swarmrl_process_core LABELS unit)
