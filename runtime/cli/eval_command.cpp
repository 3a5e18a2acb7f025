// `swarmrl eval`: the evaluation metrics of ENV_SPEC.md over N missions with a
// fixed seed, into DIR/report.json (and DIR/config.pbtxt, the resolved
// config), a table on stdout, and optionally the episode log.
#include <filesystem>
#include <fstream>
#include <iostream>
#include <stdexcept>

#include "commands.h"
#include "config_io.h"
#include "env_config.h"
#include "episode_log.h"
#include "eval_metrics.h"
#include "policy_factory.h"

namespace swarmrl::cli {
namespace {

void write_file(const std::filesystem::path& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out << text;
  out.flush();
  if (!out) throw std::runtime_error("cannot write '" + path.string() + "'");
}

}  // namespace

Command add_eval_command(CLI::App& parent) {
  struct Options {
    ConfigOptions config;
    std::string policy = "baseline";
    int episodes = 100;
    std::uint64_t seed = 0;
    std::string out;
    std::string log;
    bool log_obs = false;
    bool deterministic = false;
  };
  auto options = std::make_shared<Options>();
  Command command;
  command.app = parent.add_subcommand("eval", "Evaluate a policy: full-coverage rate, visit histogram, wind load");
  CLI::App& app = *command.app;
  add_config_options(app, options->config, /*required=*/false);
  app.add_option("--policy", options->policy, "Policy: " + policy_specs())->capture_default_str();
  app.add_flag("--deterministic", options->deterministic,
               "checkpoint:PATH acts greedily (most probable action) instead of sampling");
  app.add_option("--episodes", options->episodes, "Missions")
      ->check(CLI::Range(1, 100'000'000))
      ->capture_default_str();
  app.add_option("--seed", options->seed, "Seed; mission k uses episode_seed(seed, 0, 0, k)")
      ->capture_default_str();
  app.add_option("--out", options->out, "Directory for report.json and config.pbtxt")->required();
  app.add_option("--log", options->log, "Also write the episode log (JSON Lines) here");
  app.add_flag("--log-obs", options->log_obs, "With --log: also log every observation");
  command.run = [options] {
    const pb::Config config = load_resolved_config(options->config);
    const env::Scenario scenario = env::Scenario::from_config(config.env());
    auto policy = make_policy(options->policy, config, options->seed, options->deterministic);
    const std::filesystem::path dir(options->out);
    std::error_code ec;
    std::filesystem::create_directories(dir, ec);
    if (ec) throw std::runtime_error("cannot create output directory '" + options->out + "': " + ec.message());

    env::EvalMetrics metrics;
    std::vector<env::EpisodeSink*> sinks = {&metrics};
    std::ofstream log;
    std::unique_ptr<env::EpisodeLogWriter> writer;
    if (!options->log.empty()) {
      log.open(options->log, std::ios::binary | std::ios::trunc);
      if (!log) throw std::runtime_error("cannot write episode log '" + options->log + "'");
      writer = std::make_unique<env::EpisodeLogWriter>(log, options->log_obs);
      sinks.push_back(writer.get());
    }
    env::run_episodes(scenario, *policy, options->episodes, options->seed, sinks);
    if (writer) {
      log.flush();
      if (!log) throw std::runtime_error("writing episode log '" + options->log + "' failed");
    }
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
