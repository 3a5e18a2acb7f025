#include "app/episode_options.h"

#include <iostream>
#include <stdexcept>

#include "app/command.h"
#include "app/policy_factory.h"

namespace swarmrl::cli {

void add_episode_options(CLI::App& app, EpisodeOptions& o, const std::string& what,
                         bool log_required, const std::string& log_help, bool with_policy) {
  add_config_options(app, o.config, /*required=*/false);
  if (with_policy)
    app.add_option("--policy", o.policy, "Policy: " + policy_specs())->capture_default_str();
  app.add_flag("--deterministic", o.deterministic,
               "checkpoint:PATH acts greedily (most probable action) instead of sampling");
  add_ranged_option(app, "--episodes", o.episodes, what, 1, 100'000'000);
  app.add_option("--seed", o.seed, "Seed; episode k uses episode_seed(seed, 0, 0, k)")->capture_default_str();
  auto* log = app.add_option("--log", o.log, log_help);
  if (log_required) log->required();
  app.add_flag("--log-obs", o.log_obs, log_required ? "Also log every observation" : "With --log: also log every observation");
}

EpisodeLogFile::EpisodeLogFile(const std::string& path, bool log_obs) : path_(path), out_(&std::cout) {
  if (path_ != "-") {
    file_.open(path_, std::ios::binary | std::ios::trunc);
    if (!file_) throw std::runtime_error("cannot write episode log '" + path_ + "'");
    out_ = &file_;
  }
  writer_ = std::make_unique<env::EpisodeLogWriter>(*out_, log_obs);
}

void EpisodeLogFile::finish() {
  out_->flush();
  if (!*out_) throw std::runtime_error("writing episode log '" + path_ + "' failed");
}

}  // namespace swarmrl::cli
