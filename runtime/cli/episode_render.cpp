#include "episode_render.h"

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <stdexcept>
#include <sys/wait.h>
#include <unistd.h>

namespace swarmrl::cli {
namespace {

using Json = nlohmann::json;

constexpr const char* kUavColours[4] = {"#1f4fd0", "#c000c0", "#ff8c00", "#101010"};

std::pair<int, int> xy(const Json& j) { return {j.at(0).get<int>(), j.at(1).get<int>()}; }

std::string quoted(const std::string& path) {
  std::string out = "'";
  for (char c : path) out += c == '\'' ? std::string("''") : std::string(1, c);
  return out + "'";
}

// Visit counts after `frame` steps (0: the reset state).
std::vector<int> counts_at(const EpisodeTrace& t, int frame) {
  std::vector<int> counts(static_cast<std::size_t>(t.width) * t.height, 0);
  for (const auto& [x, y] : t.starts) counts[y * t.width + x] += 1;
  for (int s = 0; s < frame; ++s) {
    const auto& step = t.steps[s];
    for (int i = 0; i < t.num_uavs; ++i) {
      if (step.active[i]) counts[step.positions[i].second * t.width + step.positions[i].first] += 1;
    }
  }
  return counts;
}

// One picture of the state after `frame` steps.
std::string frame_commands(const EpisodeTrace& t, int frame) {
  std::ostringstream g;
  std::vector<bool> obstacle(static_cast<std::size_t>(t.width) * t.height, false);
  for (const auto& [x, y] : t.obstacles) obstacle[y * t.width + x] = true;
  const std::vector<int> counts = counts_at(t, frame);

  g << "unset label\n";
  const std::string reason = frame == static_cast<int>(t.steps.size()) ? t.reason : "step " + std::to_string(frame);
  g << "set title \"episode " << t.episode << " (seed " << t.seed << "): " << reason << ", "
    << frame << " steps, return " << t.episode_return << "\" noenhanced\n";
  for (int c = 0; c < t.width * t.height; ++c) {
    if (!obstacle[c] && counts[c] > 0) {
      g << "set label \"" << counts[c] << "\" at " << c % t.width + 0.3 << "," << c / t.width + 0.28
        << " center front font \",8\" tc rgb '#6a4a20'\n";
    }
  }
  g << "plot '-' using 1:2:3 with image notitle";
  for (int i = 0; i < t.num_uavs; ++i) {
    char cond[64];
    std::snprintf(cond, sizeof cond, "%.2f", t.conditions[i]);
    const bool good = t.conditions[i] >= t.good_condition;
    g << ", '-' using 1:2 with linespoints lw 3 pt 7 ps 0.6 lc rgb '" << kUavColours[i] << "' title 'UAV "
      << i << " (condition " << cond << (good ? ", good" : ", bad") << ")'";
    g << ", '-' using 1:2 with points pt 6 ps 3 lw 3 lc rgb '" << kUavColours[i] << "' notitle";
    g << ", '-' using 1:2 with points pt 2 ps 3.5 lw 4 lc rgb '" << kUavColours[i] << "' notitle";
  }
  g << ", NaN with vectors head filled lw 2 lc rgb '#2060a0' title 'wind'\n";
  // Cells: 0 unvisited (green), 1 visited (beige), 2 obstacle (brick).
  for (int y = 0; y < t.height; ++y) {
    for (int x = 0; x < t.width; ++x) {
      const int c = y * t.width + x;
      g << x << " " << y << " " << (obstacle[c] ? 2 : (counts[c] > 0 ? 1 : 0)) << "\n";
    }
    g << "\n";
  }
  g << "e\n";
  for (int i = 0; i < t.num_uavs; ++i) {
    // Path: start, then the cells it moved to while it survived.
    g << t.starts[i].first << " " << t.starts[i].second << "\n";
    bool crashed = false;
    for (int s = 0; s < frame; ++s) {
      const auto& step = t.steps[s];
      if (step.active[i]) g << step.positions[i].first << " " << step.positions[i].second << "\n";
      crashed = crashed || step.crashed[i];
    }
    g << "e\n";
    g << t.starts[i].first << " " << t.starts[i].second << "\ne\n";
    if (crashed) {
      // The crash marker sits on the cell the UAV was last in.
      const auto& last = t.steps[frame - 1].positions[i];
      g << last.first << " " << last.second << "\n";
    } else {
      g << "NaN NaN\n";
    }
    g << "e\n";
  }
  return g.str();
}

std::string common_setup(const EpisodeTrace& t) {
  std::ostringstream g;
  const int w = t.width, h = t.height;
  g << "set size ratio -1\n"
    << "set xrange [-1.6:" << w + 0.6 << "]\nset yrange [-1.6:" << h + 0.6 << "]\n"
    << "set xtics 0,1," << w - 1 << " scale 0\nset ytics 0,1," << h - 1 << " scale 0\n"
    << "set border 0\n"
    << "set key outside right top box opaque title 'o start   x crash' noenhanced\n"
    << "set palette defined (0 '#5fa35f', 1 '#eedcb3', 2 '#9c3b2b')\n"
    << "set cbrange [0:2]\nunset colorbox\n";
  // Cell borders.
  for (int x = 0; x <= w; ++x) {
    g << "set arrow from " << x - 0.5 << ",-0.5 to " << x - 0.5 << "," << h - 0.5
      << " nohead front lc rgb '#ffffff' lw 1\n";
  }
  for (int y = 0; y <= h; ++y) {
    g << "set arrow from -0.5," << y - 0.5 << " to " << w - 0.5 << "," << y - 0.5
      << " nohead front lc rgb '#ffffff' lw 1\n";
  }
  // Wind arrows along the four borders, in the wind direction.
  const double ax = 0.4 * t.wind[0], ay = 0.4 * t.wind[1];
  const auto arrow = [&](double cx, double cy) {
    g << "set arrow from " << cx - ax << "," << cy - ay << " to " << cx + ax << "," << cy + ay
      << " head filled size 0.25,25 front lc rgb '#2060a0' lw 2\n";
  };
  for (int x = 0; x < w; x += 2) {
    arrow(x + 0.5 * (w % 2 == 0), -1.1);
    arrow(x + 0.5 * (w % 2 == 0), h + 0.1);
  }
  for (int y = 0; y < h; y += 2) {
    arrow(-1.1, y + 0.5 * (h % 2 == 0));
    arrow(w + 0.1, y + 0.5 * (h % 2 == 0));
  }
  return g.str();
}

}  // namespace

EpisodeTrace read_episode(std::istream& in, int episode, const std::string& source) {
  EpisodeTrace t;
  bool inside = false, found = false;
  std::string line;
  int number = 0;
  while (std::getline(in, line)) {
    ++number;
    if (line.empty()) continue;
    const std::string where = source + ":" + std::to_string(number);
    try {
      const Json j = Json::parse(line);
      const std::string type = j.at("type").get<std::string>();
      if (type == "episode") {
        if (inside) break;
        if (j.at("episode").get<int>() != episode) continue;
        inside = found = true;
        t.episode = episode;
        t.seed = j.at("seed").get<std::uint64_t>();
        const Json& s = j.at("scenario");
        t.width = s.at("width").get<int>();
        t.height = s.at("height").get<int>();
        t.num_uavs = s.at("num_uavs").get<int>();
        t.good_condition = s.at("good_condition").get<double>();
        for (const auto& o : j.at("obstacles")) t.obstacles.push_back(xy(o));
        for (const auto& o : j.at("starts")) t.starts.push_back(xy(o));
        t.conditions = j.at("conditions").get<std::vector<double>>();
        t.wind = {j.at("wind").at(0).get<double>(), j.at("wind").at(1).get<double>()};
        if (t.width < 1 || t.height < 1 || t.num_uavs < 1 || t.num_uavs > 4 ||
            static_cast<int>(t.starts.size()) != t.num_uavs ||
            static_cast<int>(t.conditions.size()) != t.num_uavs) {
          throw std::runtime_error("inconsistent episode line");
        }
      } else if (type == "step" && inside) {
        EpisodeTrace::Step step;
        for (const auto& p : j.at("positions")) step.positions.push_back(xy(p));
        step.active = j.at("active").get<std::vector<bool>>();
        step.crashed = j.at("crashed").get<std::vector<bool>>();
        if (static_cast<int>(step.positions.size()) != t.num_uavs ||
            static_cast<int>(step.active.size()) != t.num_uavs ||
            static_cast<int>(step.crashed.size()) != t.num_uavs) {
          throw std::runtime_error("expected one position, active and crashed entry per UAV");
        }
        for (const auto& [x, y] : step.positions) {
          if (x < 0 || y < 0 || x >= t.width || y >= t.height) throw std::runtime_error("position outside the grid");
        }
        t.steps.push_back(std::move(step));
      } else if (type == "end" && inside) {
        t.reason = j.at("reason").get<std::string>();
        t.episode_return = j.at("return").get<double>();
        t.coverage = j.at("coverage").get<double>();
        break;
      }
    } catch (const std::exception& e) {
      throw std::runtime_error(where + ": not a valid episode-log line (" + e.what() + ")");
    }
  }
  if (!found) {
    throw std::runtime_error(source + ": no episode " + std::to_string(episode) +
                             " in the log; expected an {\"type\":\"episode\",\"episode\":" +
                             std::to_string(episode) + ",...} line");
  }
  return t;
}

std::string png_script(const EpisodeTrace& t, const std::string& png_path) {
  std::ostringstream g;
  g << "set terminal pngcairo size 1000,820 enhanced font 'Sans,11'\n"
    << "set output " << quoted(png_path) << "\n"
    << common_setup(t) << frame_commands(t, static_cast<int>(t.steps.size())) << "unset output\n";
  return g.str();
}

std::string gif_script(const EpisodeTrace& t, const std::string& gif_path) {
  std::ostringstream g;
  g << "set terminal gif animate delay 25 loop 0 size 900,740 font 'Sans,10'\n"
    << "set output " << quoted(gif_path) << "\n"
    << common_setup(t);
  for (int frame = 0; frame <= static_cast<int>(t.steps.size()); ++frame) g << frame_commands(t, frame);
  g << "unset output\n";
  return g.str();
}

void run_gnuplot(const std::string& script) {
  char path[] = "/tmp/swarmrl-render-XXXXXX";
  const int fd = mkstemp(path);
  if (fd < 0) throw std::runtime_error("cannot create a temporary gnuplot script");
  close(fd);
  {
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    out << script;
    if (!out) {
      std::remove(path);
      throw std::runtime_error("cannot write the temporary gnuplot script");
    }
  }
  const std::string command = std::string("gnuplot ") + path + " 2>&1";
  FILE* pipe = popen(command.c_str(), "r");
  std::string output;
  if (pipe != nullptr) {
    char buffer[512];
    while (fgets(buffer, sizeof buffer, pipe) != nullptr) output += buffer;
  }
  const int status = pipe ? pclose(pipe) : -1;
  std::remove(path);
  if (status != 0 || !WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    if (WIFEXITED(status) && WEXITSTATUS(status) == 127) {
      throw std::runtime_error("gnuplot not found; install it (Debian: gnuplot-nox)");
    }
    throw std::runtime_error("gnuplot failed: " + output);
  }
}

}  // namespace swarmrl::cli
