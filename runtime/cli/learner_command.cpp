// `swarmrl learner`: the distributed PPO learner process (DDS).
#include <memory>

#include "commands.h"
#include "env_config.h"
#include "learner_process.h"
#include "shutdown_watchdog.h"
#include "stop_signals.h"
#include "transport_flags.h"

namespace swarmrl::cli {

Command add_learner_command(CLI::App& parent) {
  struct Options {
    ConfigOptions config;
    std::string run;
    std::string runs_dir = "runs";
    bool resume = false;
    bool quiet = false;
    TransportFlagValues transport;
  };
  auto o = std::make_shared<Options>();
  Command command;
  command.app = parent.add_subcommand("learner", "Run the PPO learner of a distributed run (DDS)");
  CLI::App& app = *command.app;
  add_config_options(app, o->config);
  app.add_option("--run", o->run, "Run name: the DDS partition and RUNS_DIR/NAME/")->required();
  app.add_option("--runs-dir", o->runs_dir, "Directory of run directories")->capture_default_str();
  app.add_flag("--resume", o->resume, "Continue from RUNS_DIR/NAME/checkpoints/latest.ckpt");
  app.add_flag("--quiet", o->quiet, "No progress line");
  add_transport_flags(app, o->transport);
  command.run = [o] {
    process::follow_supervisor();
    process::StopSignals signals;
    const pb::Config config = load_resolved_config(o->config);
    process::LearnerSettings settings;
    settings.run = o->run;
    settings.runs_dir = o->runs_dir;
    settings.resume = o->resume;
    settings.progress_line = !o->quiet;
    settings.transport = process::transport_options(config, o->run, o->transport.flags());
    settings.transport.participant_name = "swarmrl learner " + o->run;
    return process::run_learner(config, settings, signals.flag());
  };
  return command;
}

}  // namespace swarmrl::cli
