// `swarmrl uav`: one UAV of a fielded mission, one DDS participant
// (docs/missions.md).
#include <memory>

#include "app/commands.h"
#include "app/config_options.h"
#include "app/transport_flags.h"
#include "runtime/process/uav_process.h"

namespace swarmrl::cli {

Command add_uav_command(CLI::App& parent) {
  struct Options : RunOptions {
    int id = -1;
    std::string checkpoint;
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
      ->check(CLI::Range(0, 3));
  app.add_option("--checkpoint", o->checkpoint, "Trained policy to fly")
      ->required()
      ->check(CLI::ExistingFile);
  app.add_flag("--deterministic", o->deterministic,
               "Act greedily (most probable action) instead of sampling");
  app.add_option("--seed", o->seed, "Sampling seed (mixed with --id)")->capture_default_str();
  add_transport_flags(app, o->transport);
  command.run = [o] {
    // DDS-Security has no `uav` role yet: with --security the identity check
    // refuses this one by name.
    return run_process(*o, "swarmrl uav " + std::to_string(o->id), "uav-" + std::to_string(o->id),
                       [&o](const pb::Config& config, transport::TransportOptions t,
                            const std::atomic<bool>& stop) {
                         process::UavSettings settings;
                         settings.mission = o->run;
                         settings.uav_id = o->id;
                         settings.transport = std::move(t);
                         settings.checkpoint = o->checkpoint;
                         settings.deterministic = o->deterministic;
                         settings.seed = o->seed;
                         return process::run_uav(config, settings, stop);
                       });
  };
  return command;
}

}  // namespace swarmrl::cli
