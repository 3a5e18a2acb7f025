// `swarmrl eval`: the evaluation metrics of docs/environment.md over N missions with a
// fixed seed, into DIR/report.json (and DIR/config.pbtxt, the resolved
// config), a table on stdout, and optionally the episode log.
#include <filesystem>
#include <fstream>
#include <iostream>
#include <stdexcept>

#include "app/commands.h"
#include "app/config_options.h"
#include "app/episode_options.h"
#include "app/policy_factory.h"
#include "app/text_file.h"
#include "env/episode_log.h"
#include "env/eval_metrics.h"
#include "idl/config_io.h"

namespace swarmrl::cli {

Command add_eval_command(CLI::App& parent) {
  struct Options : EpisodeOptions {
    std::string out;
  };
  auto options = std::make_shared<Options>();
  options->policy = "baseline";
  options->episodes = 100;
  Command command = make_command(parent, "eval", "Evaluate a policy: full-coverage rate, visit histogram, wind load");
  CLI::App& app = *command.app;
  add_episode_options(app, *options, "Missions", /*log_required=*/false, "Also write the episode log (JSON Lines) here");
  app.add_option("--out", options->out, "Directory for report.json and config.pbtxt")->required();
  command.run = [options] {
    const pb::Config config = resolve_config(options->config);
    const env::Scenario scenario = env::Scenario::from_config(config.env());
    auto policy = make_policy(options->policy, config, options->seed, options->deterministic);
    const std::filesystem::path dir(options->out);
    std::error_code ec;
    std::filesystem::create_directories(dir, ec);
    if (ec) throw std::runtime_error("cannot create output directory '" + options->out + "': " + ec.message());

    env::EvalMetrics metrics;
    std::vector<env::EpisodeSink*> sinks = {&metrics};
    std::unique_ptr<EpisodeLogFile> log;
    if (!options->log.empty()) {
      log = std::make_unique<EpisodeLogFile>(options->log, options->log_obs);
      sinks.push_back(&log->writer());
    }
    env::run_episodes(scenario, *policy, options->episodes, options->seed, sinks);
    if (log) log->finish();
    const env::EvalReport report = metrics.report();
    write_file(dir / "report.json", env::report_json(report));
    write_file(dir / "config.pbtxt", config::to_text(config));
    std::cout << "policy " << options->policy << ", " << options->episodes << " missions, seed "
              << options->seed << "\n\n"
              << env::report_table(report) << "\nreport: " << (dir / "report.json").string() << "\n";
    return 0;
  };
  return command;
}

}  // namespace swarmrl::cli
