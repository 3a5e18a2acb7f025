// `swarmrl replay`: checks that an episode log replays exactly under the
// rules (env/log_replay.h; docs/environment.md "Replaying a log").
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <optional>

#include "app/commands.h"
#include "app/config_options.h"
#include "env/log_replay.h"

namespace swarmrl::cli {

namespace {

// Exit statuses (docs/commands.md): a mismatch, and a log that cannot be
// read as a whole (unreadable, garbled, or cut without --allow-cut-end).
constexpr int kMismatch = 1;
constexpr int kBadLog = 3;

void print_episode(const env::EpisodeReplay& e) {
  if (!e.ended) return;  // the cut one: said by the last line
  std::cout << "episode " << e.episode << ": replays exactly, " << e.steps << " steps, "
            << e.reason;
  if (!e.lost.empty()) {
    std::cout << ", lost UAV(s)";
    for (int i : e.lost) std::cout << " " << i;
  }
  std::cout << "\n";
}

}  // namespace

Command add_replay_command(CLI::App& parent) {
  struct Options {
    std::string log;
    ConfigOptions config;
    bool allow_cut_end = false;
  };
  auto options = std::make_shared<Options>();
  Command command =
      make_command(parent, "replay", "Check that an episode log replays exactly under the rules");
  CLI::App& app = *command.app;
  app.add_option("--log", options->log, "Episode log (rollout, eval or mission --log)")->required();
  add_config_options(app, options->config, /*required=*/false);
  app.add_flag("--allow-cut-end", options->allow_cut_end,
               "A log cut inside its last episode (a killed mission's) is reported, not failed");
  command.run = [options] {
    const std::string& path = options->log;
    std::ifstream in(path, std::ios::binary);
    if (!in || std::filesystem::is_directory(path)) {
      std::cerr << "swarmrl replay: cannot read episode log '" << path << "'\n";
      return kBadLog;
    }
    // Without --config/--set the log's own scenario object is the rules.
    std::optional<env::Scenario> scenario;
    if (!options->config.config_path.empty() || !options->config.overrides.empty()) {
      scenario = env::Scenario::from_config(resolve_config(options->config).env());
    }
    const env::LogReplay r = env::replay_log(in, scenario ? &*scenario : nullptr);
    int steps = 0, complete = 0, complete_lost = 0;
    for (const auto& e : r.episodes) {
      print_episode(e);
      steps += e.steps;
      complete += e.ended && e.reason == "COMPLETE";
      complete_lost += e.ended && e.reason == "COMPLETE" && !e.lost.empty();
    }
    if (r.mismatch) {
      const env::ReplayMismatch& m = *r.mismatch;
      std::cout << "episode " << m.episode << ": MISMATCH at step " << m.step << " (line " << m.line
                << "): " << m.field << " logged " << m.logged << ", replayed " << m.replayed
                << "\n";
      std::cerr << "swarmrl replay: " << path << " does not replay: episode " << m.episode
                << ", step " << m.step << ", " << m.field << "\n";
      return kMismatch;
    }
    if (!r.error.empty()) {
      std::cerr << "swarmrl replay: " << path << " is not an episode log as written: " << r.error
                << "\n";
      return kBadLog;
    }
    std::cout << "replay: " << r.ended_episodes() << " episode(s) replay exactly, " << steps
              << " steps, " << complete << " COMPLETE (" << complete_lost << " with a UAV lost)";
    if (r.cut) std::cout << "; " << r.cut_detail;
    std::cout << "\n";
    if (r.cut && !options->allow_cut_end) {
      std::cerr << "swarmrl replay: " << path << " is " << r.cut_detail
                << " (a killed writer's log: --allow-cut-end accepts it)\n";
      return kBadLog;
    }
    return 0;
  };
  return command;
}

}  // namespace swarmrl::cli
