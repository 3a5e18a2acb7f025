// An exact replay of an episode log (docs/environment.md "Episode log",
// "Replaying a log"): every episode is rebuilt from its logged setup
// (CoverageEnv::reset(EpisodeSetup)), the logged actions are applied step by
// step, and every logged field must equal what the env computes. A UAV a
// mission failed from outside (docs/missions.md "Losing a UAV": action -1
// while the env still has it active) is failed with fail_externally before
// that step, as the mission did.
#pragma once

#include <istream>
#include <optional>
#include <string>
#include <vector>

#include "env/scenario.h"

namespace swarmrl::env {

// The first logged value that the replay does not reproduce.
struct ReplayMismatch {
  int line = 0;       // 1-based line of the log
  int episode = 0;    // as logged
  int step = 0;       // 0: the episode line; the end line: the episode's steps
  std::string field;  // "rewards[1]", "positions[0]", "end.coverage", ...
  std::string logged, replayed;
};

struct EpisodeReplay {
  int episode = 0;
  int steps = 0;
  std::string reason;     // the end line's; empty for a cut episode
  bool ended = false;     // false: the log ends inside it (cut)
  std::vector<int> lost;  // UAVs failed externally in it (also those lost earlier)
};

struct LogReplay {
  // Every episode checked: all exact up to `mismatch`/`error` if set.
  std::vector<EpisodeReplay> episodes;
  std::optional<ReplayMismatch> mismatch;
  // The log cannot be read as one: unreadable, not JSON, missing keys,
  // wrong sizes, a setup that breaks the scenario ("line N: ...").
  std::string error;
  // The log ends inside an episode or mid-line (a killed mission): what
  // was there is checked, and `cut_detail` says where it stops.
  bool cut = false;
  std::string cut_detail;

  bool exact() const { return !mismatch && error.empty(); }
  int ended_episodes() const;
};

// Replays the log in `in`. With `scenario` the log's "scenario" object must
// equal it (a mismatch otherwise); without, it is built from the first
// episode line's (and every later one must be the same). Never throws for a
// bad log: it is reported in `error`.
LogReplay replay_log(std::istream& in, const Scenario* scenario = nullptr);

}  // namespace swarmrl::env
