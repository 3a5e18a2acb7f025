// Pictures of one logged episode, like Figure 2 of the paper: visited cells
// beige, unvisited green, obstacles brick, visit counts in the cells, wind
// arrows along the border, each UAV's path in its own colour with start (o)
// and crash (x) markers (bad UAVs dashed), conditions in the legend. Drawn by
// gnuplot, at a size that grows with the grid and the swarm (frame_layout.h).
// Dynamics (docs/environment.md "Dynamics"): a failed UAV gets a diamond
// where it failed, labelled with the step and cause; after a wind shift the
// top and right border arrows show the new wind, the bottom and left ones
// the old, and a triangle marks where each UAV was when it turned.
#pragma once

#include <array>
#include <cstdint>
#include <istream>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace swarmrl::cli {

struct EpisodeTrace {
  int episode = 0;
  std::uint64_t seed = 0;
  int width = 0, height = 0, num_uavs = 0;
  double good_condition = 0.5;
  std::vector<std::pair<int, int>> obstacles, starts;
  std::vector<double> conditions;  // at reset
  std::array<double, 2> wind{};    // at reset
  // Dynamics, as scheduled at reset (absent in a static log).
  std::vector<double> thresholds;                     // per UAV; empty or 0: no wear-out
  std::optional<std::pair<int, int>> sudden_failure;  // UAV, step
  struct WindShift {
    int step = 0;  // the new wind blows from step `step + 1` on
    std::array<double, 2> wind{};
  };
  std::optional<WindShift> wind_shift;
  struct Step {
    std::vector<int> actions;  // -1: inactive for the step
    std::vector<std::pair<int, int>> positions;
    std::vector<bool> active, crashed;
    std::vector<double> conditions;  // after the step's wear
    std::vector<bool> failed;        // failed in this step
  };
  std::vector<Step> steps;
  std::string reason = "NONE";
  double episode_return = 0, coverage = 0;

  // Step (1-based) in which UAV `uav` failed; 0 if it did not.
  int failure_step(int uav) const;
  // "wear-out", "sudden" or "external" for a UAV that failed in `step`.
  std::string failure_cause(int uav, int step) const;
  // Whether the wind shift has taken effect after `frame` steps.
  bool wind_shifted(int frame) const { return wind_shift && wind_shift->step <= frame; }
  // Whether UAV `uav` moved (and visited its target) in step `step` (1-based).
  bool moved(int uav, int step) const;
};

// Reads episode `episode` of an episode log. Throws std::runtime_error naming
// `source` and the line for malformed lines, or when the episode is missing.
EpisodeTrace read_episode(std::istream& in, int episode, const std::string& source);
// Every episode of a log, in order.
std::vector<EpisodeTrace> read_episodes(std::istream& in, const std::string& source);

// gnuplot scripts: the final state as PNG; every step as an animated GIF.
std::string png_script(const EpisodeTrace& trace, const std::string& png_path);
std::string gif_script(const EpisodeTrace& trace, const std::string& gif_path);

// Runs gnuplot on a script; throws with gnuplot's messages if it fails.
void run_gnuplot(const std::string& script);

}  // namespace swarmrl::cli
