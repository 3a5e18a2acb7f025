# The `swarmrl` command line: one file per subcommand (commands/), the config
# resolution every command shares, the policy factory, rendering (render/).
# Top of the dependency arrows: app -> runtime -> actor, learner -> env.
# The config resolution every command shares (--config, --set, validation),
# a library of its own: the Python module resolves configs with it too.
add_library(swarmrl_app_config STATIC config_options.cpp config_validation.cpp)
target_link_libraries(swarmrl_app_config
  PUBLIC CLI11::CLI11 swarmrl_config swarmrl_env swarmrl_learner swarmrl_security
  PRIVATE swarmrl_warnings)

add_library(swarmrl_app STATIC
  episode_options.cpp
  policy_factory.cpp
  text_file.cpp
  transport_flags.cpp
  uav_launch.cpp
  version.cpp
  render/episode_render.cpp
  render/frame_layout.cpp
  commands/actor_command.cpp
  commands/bench_command.cpp
  commands/bench_env_command.cpp
  commands/bench_learner_command.cpp
  commands/bench_mission_command.cpp
  commands/bench_transport_command.cpp
  commands/eval_command.cpp
  commands/flood_command.cpp
  commands/learner_command.cpp
  commands/mission_command.cpp
  commands/monitor_command.cpp
  commands/render_command.cpp
  commands/replay_command.cpp
  commands/report_command.cpp
  commands/report_figures.cpp
  commands/rollout_command.cpp
  commands/security_command.cpp
  commands/train_command.cpp
  commands/uav_command.cpp
  commands/version_command.cpp
)
# CLI11 is header-only: every file that includes it compiles all of it again
# (about 15 s a file in release, 45 s under the sanitizers). The app's files
# build as two unity batches instead of one compile each, a third of the
# build's time; the sources stay one file per subcommand.
set_target_properties(swarmrl_app PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE 13)
target_link_libraries(swarmrl_app
  PUBLIC swarmrl_app_config CLI11::CLI11 swarmrl_config swarmrl_env
  PRIVATE swarmrl_chaos swarmrl_training swarmrl_mission swarmrl_monitor swarmrl_process swarmrl_security swarmrl_actor swarmrl_learner nlohmann_json::nlohmann_json swarmrl_warnings)
target_compile_definitions(swarmrl_app PRIVATE SWARMRL_VERSION="${PROJECT_VERSION}")
if(SWARMRL_WITH_FASTDDS)
  target_compile_definitions(swarmrl_app PRIVATE SWARMRL_HAVE_FASTDDS
    SWARMRL_FASTDDS_VERSION="${fastrtps_VERSION}")
endif()
if(SWARMRL_WITH_CYCLONEDDS)
  target_compile_definitions(swarmrl_app PRIVATE SWARMRL_HAVE_CYCLONEDDS
    SWARMRL_CYCLONEDDS_VERSION="${CycloneDDS_VERSION}")
endif()

add_executable(swarmrl main.cpp)
target_link_libraries(swarmrl PRIVATE swarmrl_app swarmrl_warnings)
