// `swarmrl actor`: one distributed actor process (DDS).
#include <memory>

#include "app/commands.h"
#include "app/config_options.h"
#include "app/transport_flags.h"
#include "runtime/training/actor_process.h"
#include "runtime/process/shutdown_watchdog.h"
#include "runtime/process/stop_signals.h"
#include "runtime/security/identity_files.h"

namespace swarmrl::cli {

Command add_actor_command(CLI::App& parent) {
  struct Options : RunOptions {
    int actor_id = -1;
    int envs = 0;
    std::string step_counts;
  };
  auto o = std::make_shared<Options>();
  Command command = make_command(parent, "actor", "Run one actor of a distributed run (DDS)");
  CLI::App& app = *command.app;
  add_run_options(app, *o, "Run name: the DDS partition");
  app.add_option("--actor-id", o->actor_id, "This actor's id (0, 1, ...)")
      ->required()
      ->check(CLI::Range(0, 1 << 20));
  app.add_option("--envs", o->envs, "Environments this actor steps (actor.num_envs)")
      ->check(CLI::Range(1, 4096));
  app.add_option("--step-counts", o->step_counts,
                 "Directory to write this actor's agent-step counts to after every fragment "
                 "(bench/soak.sh's accounting)");
  command.run = [o] {
    o->config.memory_role = MemoryRole::kActor;
    return run_process(*o, "swarmrl actor " + std::to_string(o->actor_id),
                       security::actor_identity(o->actor_id),
                       [&o](const pb::Config& config, transport::TransportOptions t,
                            const std::atomic<bool>& stop) {
                         process::ActorSettings settings;
                         settings.run = o->run;
                         settings.actor_id = o->actor_id;
                         settings.num_envs = o->envs;
                         settings.step_counts_dir = o->step_counts;
                         settings.transport = std::move(t);
                         return process::run_actor(config, settings, stop);
                       });
  };
  return command;
}

}  // namespace swarmrl::cli
