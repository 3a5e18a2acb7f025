# The `swarmrl` command line and (from the runtime issue on) the transport
# interface, its DDS backends and the learner / actor processes.

# Transport interface, one folder per DDS backend, then the factory over the
# backends that were added (runtime/transport/CMakeLists.txt).
add_subdirectory(transport)
if(SWARMRL_WITH_FASTDDS AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/fastdds/CMakeLists.txt)
  add_subdirectory(fastdds)
endif()
if(SWARMRL_WITH_CYCLONEDDS AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/cyclonedds/CMakeLists.txt)
  add_subdirectory(cyclonedds)
endif()
swarmrl_add_transport_factory()
add_subdirectory(process)

add_library(swarmrl_cli_core STATIC
  cli/config_options.cpp
  cli/version.cpp
  cli/version_command.cpp
  cli/train_command.cpp
)
target_include_directories(swarmrl_cli_core PUBLIC cli)
target_link_libraries(swarmrl_cli_core PUBLIC CLI11::CLI11 swarmrl_config PRIVATE swarmrl_warnings)
target_link_libraries(swarmrl_cli_core PRIVATE swarmrl_actor swarmrl_learner)
target_compile_definitions(swarmrl_cli_core PRIVATE SWARMRL_VERSION="${PROJECT_VERSION}")
if(SWARMRL_WITH_FASTDDS)
  target_compile_definitions(swarmrl_cli_core PRIVATE SWARMRL_HAVE_FASTDDS
    SWARMRL_FASTDDS_VERSION="${fastrtps_VERSION}")
endif()
if(SWARMRL_WITH_CYCLONEDDS)
  target_compile_definitions(swarmrl_cli_core PRIVATE SWARMRL_HAVE_CYCLONEDDS
    SWARMRL_CYCLONEDDS_VERSION="${CycloneDDS_VERSION}")
endif()

# DDS commands of the runtime (learner, actor, monitor, bench transport).
target_sources(swarmrl_cli_core PRIVATE cli/transport_flags.cpp cli/monitor_command.cpp
  cli/learner_command.cpp cli/actor_command.cpp cli/bench_transport_command.cpp)
target_include_directories(swarmrl_cli_core PRIVATE process)
target_link_libraries(swarmrl_cli_core PRIVATE swarmrl_process)

# Env commands: rollout, eval, render, bench env (and the bench group).
target_sources(swarmrl_cli_core PRIVATE cli/policy_factory.cpp cli/env_config.cpp
  cli/rollout_command.cpp cli/eval_command.cpp cli/episode_render.cpp cli/render_command.cpp
  cli/bench_command.cpp cli/bench_env_command.cpp)
# Learner commands: report (figures, report.md) and bench learner.
target_sources(swarmrl_cli_core PRIVATE cli/report_command.cpp cli/bench_learner_command.cpp)
target_link_libraries(swarmrl_cli_core PUBLIC swarmrl_env PRIVATE nlohmann_json::nlohmann_json)

add_executable(swarmrl cli/main.cpp)
target_link_libraries(swarmrl PRIVATE swarmrl_cli_core swarmrl_warnings)
