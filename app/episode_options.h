// The options of the commands that fly missions with a policy (rollout, eval):
// the config, --policy, --deterministic, --episodes, --seed, --log and
// --log-obs; and the episode log file --log names.
#pragma once

#include <CLI/CLI.hpp>

#include <cstdint>
#include <fstream>
#include <memory>
#include <ostream>
#include <string>

#include "app/config_options.h"
#include "env/episode_log.h"

namespace swarmrl::cli {

struct EpisodeOptions {
  ConfigOptions config;
  std::string policy;  // the caller's default
  bool deterministic = false;
  int episodes = 1;  // the caller's default
  std::uint64_t seed = 0;
  std::string log;  // "" (none) or a path; "-" is stdout
  bool log_obs = false;
};

// `what` names an episode in the help ("Missions", "Episodes to run").
// with_policy: add --policy (a fielded mission's UAVs take --checkpoint).
void add_episode_options(CLI::App& app, EpisodeOptions& options, const std::string& what,
                         bool log_required, const std::string& log_help, bool with_policy = true);

// The JSON Lines episode log of --log, open from construction (throws if it
// cannot be written); finish() flushes and throws if a write failed.
class EpisodeLogFile {
 public:
  EpisodeLogFile(const std::string& path, bool log_obs);
  env::EpisodeLogWriter& writer() { return *writer_; }
  void finish();

 private:
  std::string path_;
  std::ofstream file_;
  std::ostream* out_;
  std::unique_ptr<env::EpisodeLogWriter> writer_;
};

}  // namespace swarmrl::cli
