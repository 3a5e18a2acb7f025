// Pictures of one logged episode, like Figure 2 of the paper: visited cells
// beige, unvisited green, obstacles brick, visit counts in the cells, wind
// arrows along the border, each UAV's path in its own colour with start (o)
// and crash (x) markers, conditions in the legend. Drawn by gnuplot.
#pragma once

#include <array>
#include <cstdint>
#include <istream>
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
  std::vector<double> conditions;
  std::array<double, 2> wind{};
  struct Step {
    std::vector<std::pair<int, int>> positions;
    std::vector<bool> active, crashed;
  };
  std::vector<Step> steps;
  std::string reason = "NONE";
  double episode_return = 0, coverage = 0;
};

// Reads episode `episode` of an episode log. Throws std::runtime_error naming
// `source` and the line for malformed lines, or when the episode is missing.
EpisodeTrace read_episode(std::istream& in, int episode, const std::string& source);

// gnuplot scripts: the final state as PNG; every step as an animated GIF.
std::string png_script(const EpisodeTrace& trace, const std::string& png_path);
std::string gif_script(const EpisodeTrace& trace, const std::string& gif_path);

// Runs gnuplot on a script; throws with gnuplot's messages if it fails.
void run_gnuplot(const std::string& script);

}  // namespace swarmrl::cli
