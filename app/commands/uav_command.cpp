// `swarmrl uav`: one UAV of a fielded mission, one DDS participant
// (docs/missions.md).
#include <memory>
#include <stdexcept>

#include "app/commands.h"
#include "app/config_options.h"
#include "app/transport_flags.h"
#include "env/scenario.h"
#include "runtime/mission/uav_process.h"

namespace swarmrl::cli {

Command add_uav_command(CLI::App& parent) {
  struct Options : RunOptions {
    int id = -1;
    std::string checkpoint;
    std::string follow;
    std::string run_config;
    bool deterministic = false;
    std::uint64_t seed = 0;
  };
  auto o = std::make_shared<Options>();
  o->run = "mission";
  Command command =
      make_command(parent, "uav", "Fly one UAV of a fielded mission (one DDS participant)");
  CLI::App& app = *command.app;
  add_config_options(app, o->config, /*required=*/false);
  app.add_option("--mission", o->run, "Mission name: the DDS partition")->capture_default_str();
  app.add_option("--id", o->id, "This UAV's index (0 .. env.num_uavs-1)")
      ->required()
      ->check(CLI::Range(0, env::kMaxUavs - 1));
  auto* checkpoint = app.add_option("--checkpoint", o->checkpoint, "Trained policy to fly")
                         ->check(CLI::ExistingFile);
  auto* follow =
      app.add_option("--follow", o->follow,
                     "Instead of --checkpoint: fly the newest weights the learner of training run "
                     "RUN publishes (the policy being trained)");
  checkpoint->excludes(follow);
  app.add_option("--run-config", o->run_config,
                 "With --follow: the config RUN trains with (its model; default: --config), "
                 "e.g. runs/RUN/config.pbtxt")
      ->check(CLI::ExistingFile)
      ->needs(follow);
  app.add_flag("--deterministic", o->deterministic,
               "Act greedily (most probable action) instead of sampling");
  app.add_option("--seed", o->seed, "Sampling seed (mixed with --id)")->capture_default_str();
  add_transport_flags(app, o->transport);
  command.run = [o] {
    if (o->checkpoint.empty() == o->follow.empty())
      throw std::invalid_argument("expected --checkpoint PATH or --follow RUN: the policy to fly");
    // With DDS-Security: identity uav-I, which may write only in UAV I's partition.
    return run_process(*o, "swarmrl uav " + std::to_string(o->id), "uav-" + std::to_string(o->id),
                       [&o](const pb::Config& config, transport::TransportOptions t,
                            const std::atomic<bool>& stop) {
                         process::UavSettings settings;
                         settings.mission = o->run;
                         settings.uav_id = o->id;
                         settings.transport = std::move(t);
                         settings.checkpoint = o->checkpoint;
                         settings.follow_run = o->follow;
                         if (!o->run_config.empty())
                           settings.run_config =
                               resolve_config({.config_path = o->run_config, .overrides = {}});
                         settings.deterministic = o->deterministic;
                         settings.seed = o->seed;
                         return process::run_uav(config, settings, stop);
                       });
  };
  return command;
}

}  // namespace swarmrl::cli
