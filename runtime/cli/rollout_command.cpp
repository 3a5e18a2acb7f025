// `swarmrl rollout`: runs N episodes of a policy and writes the episode log of
// ENV_SPEC.md (JSON Lines) to --log (`-`: stdout).
#include <fstream>
#include <iostream>
#include <stdexcept>

#include "commands.h"
#include "env_config.h"
#include "episode_log.h"
#include "policy_factory.h"

namespace swarmrl::cli {

Command add_rollout_command(CLI::App& parent) {
  struct Options {
    ConfigOptions config;
    std::string policy = "random";
    int episodes = 1;
    std::uint64_t seed = 0;
    std::string log;
    bool log_obs = false;
    bool deterministic = false;
  };
  auto options = std::make_shared<Options>();
  Command command;
  command.app = parent.add_subcommand("rollout", "Run episodes of a policy and write the episode log (JSON Lines)");
  CLI::App& app = *command.app;
  add_config_options(app, options->config, /*required=*/false);
  app.add_option("--policy", options->policy, "Policy: " + policy_specs())->capture_default_str();
  app.add_flag("--deterministic", options->deterministic,
               "checkpoint:PATH acts greedily (most probable action) instead of sampling");
  app.add_option("--episodes", options->episodes, "Episodes to run")
      ->check(CLI::Range(1, 100'000'000))
      ->capture_default_str();
  app.add_option("--seed", options->seed, "Seed; episode k uses episode_seed(seed, 0, 0, k)")
      ->capture_default_str();
  app.add_option("--log", options->log, "Episode log to write (JSON Lines; - for stdout)")->required();
  app.add_flag("--log-obs", options->log_obs, "Also log every observation");
  command.run = [options] {
    const pb::Config config = load_resolved_config(options->config);
    const env::Scenario scenario = env::Scenario::from_config(config.env());
    auto policy = make_policy(options->policy, config, options->seed, options->deterministic);
    std::ofstream file;
    std::ostream* out = &std::cout;
    if (options->log != "-") {
      file.open(options->log, std::ios::binary | std::ios::trunc);
      if (!file) throw std::runtime_error("cannot write episode log '" + options->log + "'");
      out = &file;
    }
    env::EpisodeLogWriter writer(*out, options->log_obs);
    env::run_episodes(scenario, *policy, options->episodes, options->seed, {&writer});
    out->flush();
    if (!*out) throw std::runtime_error("writing episode log '" + options->log + "' failed");
    return 0;
  };
  return command;
}

}  // namespace swarmrl::cli
