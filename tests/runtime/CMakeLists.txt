swarmrl_add_test(factory_test SOURCES factory_test.cpp LIBS swarmrl_transport LABELS unit)
# What a reader admits on the keyed topics (runtime/transport/admission.h).
swarmrl_add_test(admission_test SOURCES admission_test.cpp LIBS swarmrl_admission LABELS unit)
swarmrl_add_test(network_wait_test SOURCES network_wait_test.cpp LIBS swarmrl_transport LABELS unit)
if(SWARMRL_WITH_FASTDDS)
  target_compile_definitions(factory_test PRIVATE SWARMRL_HAVE_FASTDDS)
endif()
add_subdirectory(security)
# The vendors' DDS-Security log lines summarised (runtime/transport/vendor_log.h).
swarmrl_add_test(vendor_log_test SOURCES vendor_log_test.cpp LIBS swarmrl_vendor_log LABELS unit)
if(SWARMRL_WITH_FASTDDS)
  add_subdirectory(fastdds)
endif()
if(SWARMRL_WITH_CYCLONEDDS)
  add_subdirectory(cyclonedds)
endif()
# Pure pieces of runtime/training, process and monitor (no DDS traffic).
swarmrl_add_test(process_test SOURCES batch_assembler_test.cpp fragment_codec_test.cpp
  step_ledger_test.cpp actor_step_file_test.cpp
  transport_config_test.cpp monitor_view_test.cpp mission_view_test.cpp
  LIBS swarmrl_training_core swarmrl_monitor LABELS unit)
# runtime/process: pieces that start or signal processes.
swarmrl_add_test(process_control_test SOURCES supervisor_test.cpp
  LIBS swarmrl_process LABELS process)
# StopRule against an in-memory Control reader.
swarmrl_add_test(stop_rule_test SOURCES stop_rule_test.cpp LIBS swarmrl_process LABELS unit)
swarmrl_add_test(learner_follower_test SOURCES learner_follower_test.cpp LIBS swarmrl_training_core LABELS unit)
# Signals sent to the test process and watchdogs that end (death-test) children.
swarmrl_add_test(stop_signals_test SOURCES stop_signals_test.cpp LIBS swarmrl_process LABELS process)
swarmrl_add_test(shutdown_watchdog_test SOURCES shutdown_watchdog_test.cpp LIBS swarmrl_process LABELS process)
# The mission state codec and command checks of fielded missions.
swarmrl_add_test(mission_codec_test SOURCES mission_codec_test.cpp LIBS swarmrl_mission_codec LABELS unit)
