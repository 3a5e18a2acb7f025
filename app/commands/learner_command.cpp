// `swarmrl learner`: the distributed PPO learner process (DDS).
#include <memory>

#include "app/commands.h"
#include "app/config_options.h"
#include "app/transport_flags.h"
#include "runtime/training/learner_process.h"
#include "runtime/process/shutdown_watchdog.h"
#include "runtime/process/stop_signals.h"

namespace swarmrl::cli {

Command add_learner_command(CLI::App& parent) {
  struct Options : RunOptions {
    std::string runs_dir = "runs";
    bool resume = false;
    bool quiet = false;
  };
  auto o = std::make_shared<Options>();
  Command command = make_command(parent, "learner", "Run the PPO learner of a distributed run (DDS)");
  CLI::App& app = *command.app;
  add_run_options(app, *o, "Run name: the DDS partition and RUNS_DIR/NAME/");
  app.add_option("--runs-dir", o->runs_dir, "Directory of run directories")->capture_default_str();
  app.add_flag("--resume", o->resume, "Continue from RUNS_DIR/NAME/checkpoints/latest.ckpt");
  app.add_flag("--quiet", o->quiet, "No progress line");
  command.run = [o] {
    o->config.memory_role = MemoryRole::kLearner;
    return run_process(*o, "swarmrl learner", "learner",
                       [&o](const pb::Config& config, transport::TransportOptions t, const std::atomic<bool>& stop) {
                         process::LearnerSettings settings;
                         settings.run = o->run;
                         settings.runs_dir = o->runs_dir;
                         settings.resume = o->resume;
                         settings.progress_line = !o->quiet;
                         settings.transport = std::move(t);
                         return process::run_learner(config, settings, stop);
                       });
  };
  return command;
}

}  // namespace swarmrl::cli
