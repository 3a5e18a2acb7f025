// `swarmrl actor`: one distributed actor process (DDS).
#include <memory>

#include "actor_process.h"
#include "commands.h"
#include "env_config.h"
#include "shutdown_watchdog.h"
#include "stop_signals.h"
#include "transport_flags.h"

namespace swarmrl::cli {

Command add_actor_command(CLI::App& parent) {
  struct Options {
    ConfigOptions config;
    std::string run;
    int actor_id = -1;
    int envs = 0;
    TransportFlagValues transport;
  };
  auto o = std::make_shared<Options>();
  Command command;
  command.app = parent.add_subcommand("actor", "Run one actor of a distributed run (DDS)");
  CLI::App& app = *command.app;
  add_config_options(app, o->config);
  app.add_option("--run", o->run, "Run name: the DDS partition")->required();
  app.add_option("--actor-id", o->actor_id, "This actor's id (0, 1, ...)")->required()->check(CLI::Range(0, 1 << 20));
  app.add_option("--envs", o->envs, "Environments this actor steps (actor.num_envs)")->check(CLI::Range(1, 4096));
  add_transport_flags(app, o->transport);
  command.run = [o] {
    process::follow_supervisor();
    process::StopSignals signals;
    const pb::Config config = load_resolved_config(o->config);
    process::ActorSettings settings;
    settings.run = o->run;
    settings.actor_id = o->actor_id;
    settings.num_envs = o->envs;
    settings.transport = process::transport_options(config, o->run, o->transport.flags());
    settings.transport.participant_name = "swarmrl actor " + std::to_string(o->actor_id) + " " + o->run;
    return process::run_actor(config, settings, signals.flag());
  };
  return command;
}

}  // namespace swarmrl::cli
