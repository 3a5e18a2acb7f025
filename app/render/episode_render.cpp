#include "app/render/episode_render.h"

#include <sys/wait.h>
#include <unistd.h>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <stdexcept>
#include <string>

#include "app/render/frame_layout.h"
#include "env/scenario.h"

namespace swarmrl::cli {
namespace {

using Json = nlohmann::json;

constexpr const char* kUavColours[4] = {"#1f4fd0", "#c000c0", "#ff8c00", "#101010"};

// UAV i's colour: the four above for the first four (renders of small swarms
// as before), then hues around the colour wheel (golden-angle steps, so
// neighbours in index order differ), darkened to read on the light map.
std::string uav_colour(int i) {
  if (i < 4) return kUavColours[i];
  const double hue = std::fmod(i * 137.508, 360.0) / 60.0;
  const double x = 1.0 - std::abs(std::fmod(hue, 2.0) - 1.0);
  double rgb[3] = {0, 0, 0};
  const int sector = static_cast<int>(hue);
  const int major[6] = {0, 1, 1, 2, 2, 0}, minor[6] = {1, 0, 2, 1, 0, 2};
  rgb[major[sector % 6]] = 1.0;
  rgb[minor[sector % 6]] = x;
  char out[8];
  std::snprintf(out, sizeof(out), "#%02x%02x%02x", static_cast<int>(rgb[0] * 170),
                static_cast<int>(rgb[1] * 170), static_cast<int>(rgb[2] * 170));
  return out;
}
constexpr const char* kWindColour = "#2060a0";
constexpr const char* kNewWindColour = "#00a090";  // after a wind shift: no UAV's colour

std::pair<int, int> xy(const Json& j) { return {j.at(0).get<int>(), j.at(1).get<int>()}; }

std::string quoted(const std::string& path) {
  std::string out = "'";
  for (char c : path) out += c == '\'' ? std::string("''") : std::string(1, c);
  return out + "'";
}

std::string two_decimals(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.2f", v);
  return buf;
}

// Visit counts after `frame` steps (0: the reset state).
std::vector<int> counts_at(const EpisodeTrace& t, int frame) {
  std::vector<int> counts(static_cast<std::size_t>(t.width) * t.height, 0);
  for (const auto& [x, y] : t.starts) counts[y * t.width + x] += 1;
  for (int s = 1; s <= frame; ++s) {
    const auto& step = t.steps[s - 1];
    for (int i = 0; i < t.num_uavs; ++i) {
      if (t.moved(i, s)) counts[step.positions[i].second * t.width + step.positions[i].first] += 1;
    }
  }
  return counts;
}

// Condition of UAV i after `frame` steps.
double condition_at(const EpisodeTrace& t, int i, int frame) {
  return frame == 0 ? t.conditions[i] : t.steps[frame - 1].conditions[i];
}

// Wind arrows along the four borders as a gnuplot data block (x y dx dy):
// `lower` the bottom and left borders, else the top and right ones.
std::string wind_arrows(const EpisodeTrace& t, std::array<double, 2> wind, bool lower, bool upper,
                        const FrameLayout& l) {
  std::ostringstream d;
  const int w = t.width, h = t.height;
  const double ax = 0.5 * l.arrow_length * wind[0], ay = 0.5 * l.arrow_length * wind[1];
  const int every = static_cast<int>(l.arrow_every);
  // Near the middle of the margins (beyond the cells' edges at -0.5 and w - 0.5).
  const double low = -(l.margin + 0.6) / 2, high = (l.margin - 1.4) / 2;
  const auto arrow = [&](double cx, double cy) {
    d << cx - ax << " " << cy - ay << " " << 2 * ax << " " << 2 * ay << "\n";
  };
  for (int x = 0; x < w; x += every) {
    if (lower) arrow(x + 0.5 * (w % 2 == 0), low);
    if (upper) arrow(x + 0.5 * (w % 2 == 0), h + high);
  }
  for (int y = 0; y < h; y += every) {
    if (lower) arrow(low, y + 0.5 * (h % 2 == 0));
    if (upper) arrow(w + high, y + 0.5 * (h % 2 == 0));
  }
  d << "e\n";
  return d.str();
}

// The legend entry of UAV i after `frame` steps; compact for a large swarm,
// whose failures it names instead of a label on the map.
std::string uav_title(const EpisodeTrace& t, int i, int frame, int failed_at,
                      const FrameLayout& l) {
  const bool good = t.conditions[i] >= t.good_condition;
  std::string cond = two_decimals(t.conditions[i]);
  if (condition_at(t, i, frame) != t.conditions[i])
    cond += " -> " + two_decimals(condition_at(t, i, frame));
  if (!l.compact)
    return "UAV " + std::to_string(i) + " (condition " + cond + (good ? ", good)" : ", bad)");
  std::string title = std::to_string(i) + (good ? " good " : " bad ") + cond;
  if (failed_at > 0)
    title += ", failed " + std::to_string(failed_at) + " " + t.failure_cause(i, failed_at);
  return title;
}

// One picture of the state after `frame` steps.
std::string frame_commands(const EpisodeTrace& t, int frame, const FrameLayout& l) {
  std::ostringstream g;
  std::vector<bool> obstacle(static_cast<std::size_t>(t.width) * t.height, false);
  for (const auto& [x, y] : t.obstacles) obstacle[y * t.width + x] = true;
  const std::vector<int> counts = counts_at(t, frame);
  std::vector<int> failed_at(t.num_uavs, 0);  // failure step if <= frame, else 0
  bool any_failure = false;
  for (int i = 0; i < t.num_uavs; ++i) {
    const int f = t.failure_step(i);
    if (f > 0 && f <= frame) failed_at[i] = f;
    any_failure = any_failure || failed_at[i] > 0;
  }
  const bool shifted = t.wind_shifted(frame);

  g << "unset label\n";
  const std::string reason =
      frame == static_cast<int>(t.steps.size()) ? t.reason : "step " + std::to_string(frame);
  g << "set title \"episode " << t.episode << " (seed " << t.seed << "): " << reason << ", "
    << frame << " steps, return " << t.episode_return << "\" noenhanced\n";
  for (int c = 0; l.counts && c < t.width * t.height; ++c) {
    if (!obstacle[c] && counts[c] > 0) {
      g << "set label \"" << counts[c] << "\" at " << c % t.width + 0.3 << "," << c / t.width + 0.28
        << " center front font \",8\" tc rgb '#6a4a20'\n";
    }
  }
  for (int i = 0; i < t.num_uavs; ++i) {
    if (l.compact) {  // the number beside the start, to tell 64 hues apart
      g << "set label \"" << i << "\" at " << t.starts[i].first << "," << t.starts[i].second
        << " center offset 0,0.9 front font \",8\" tc rgb '" << uav_colour(i) << "'\n";
    }
    if (failed_at[i] == 0 || l.compact) continue;
    const auto& p = t.steps[failed_at[i] - 1].positions[i];
    g << "set label \"UAV " << i << " failed, step " << failed_at[i] << " ("
      << t.failure_cause(i, failed_at[i]) << ")\" at " << p.first << "," << p.second - 0.62
      << " center front boxed font \",9\" tc rgb '" << uav_colour(i) << "' noenhanced\n";
  }
  g << "plot '-' using 1:2:3 with image notitle";
  for (int i = 0; i < t.num_uavs; ++i) {
    const bool good = t.conditions[i] >= t.good_condition;
    const std::string colour = "lc rgb '" + uav_colour(i) + "'";
    // Bad UAVs: dashed paths of squares, so the two kinds differ without the legend.
    g << ", '-' using 1:2 with linespoints lw " << l.line_width
      << (good ? " dt 1 pt 7" : " dt 2 pt 5") << " ps " << l.point_size << " " << colour
      << " title '" << uav_title(t, i, frame, failed_at[i], l) << "'";
    g << ", '-' using 1:2 with points pt 6 ps " << l.marker_size << " lw " << l.line_width << " "
      << colour << " notitle";
    g << ", '-' using 1:2 with points pt 2 ps " << 1.17 * l.marker_size << " lw "
      << 1.33 * l.line_width << " " << colour << " notitle";
    g << ", '-' using 1:2 with points pt 12 ps " << 1.33 * l.marker_size << " lw "
      << 1.33 * l.line_width << " " << colour << " notitle";
  }
  const std::string shift_step = t.wind_shift ? std::to_string(t.wind_shift->step) : "";
  g << ", '-' using 1:2:3:4 with vectors head filled size 0.25,25 lw 2 lc rgb '" << kWindColour
    << "' title '" << (shifted ? "wind, steps 1-" + shift_step : std::string("wind")) << "'";
  if (shifted) {
    g << ", '-' using 1:2:3:4 with vectors head filled size 0.25,25 lw 2 lc rgb '" << kNewWindColour
      << "' title 'wind from step " << t.wind_shift->step + 1 << "'";
    g << ", '-' using 1:2 with points pt 9 ps " << 0.67 * l.marker_size << " lc rgb '"
      << kNewWindColour << "' title 'UAVs at the wind shift'";
  }
  if (any_failure)
    g << ", NaN with points pt 12 ps 2 lw 3 lc rgb '#404040' title 'failure (not a crash)'";
  g << "\n";
  // Cells: 0 unvisited (green), 1 visited (beige), 2 revisited (darker, where no
  // count is written), 3 obstacle (brick).
  for (int y = 0; y < t.height; ++y) {
    for (int x = 0; x < t.width; ++x) {
      const int c = y * t.width + x;
      const int visited = counts[c] == 0 ? 0 : (counts[c] > 1 && !l.counts ? 2 : 1);
      g << x << " " << y << " " << (obstacle[c] ? 3 : visited) << "\n";
    }
    g << "\n";
  }
  g << "e\n";
  for (int i = 0; i < t.num_uavs; ++i) {
    // Path: start, then the cells it moved to (a failing UAV's last move included).
    g << t.starts[i].first << " " << t.starts[i].second << "\n";
    bool crashed = false;
    for (int s = 1; s <= frame; ++s) {
      const auto& step = t.steps[s - 1];
      if (t.moved(i, s)) g << step.positions[i].first << " " << step.positions[i].second << "\n";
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
    if (failed_at[i] > 0) {
      const auto& p = t.steps[failed_at[i] - 1].positions[i];
      g << p.first << " " << p.second << "\n";
    } else {
      g << "NaN NaN\n";
    }
    g << "e\n";
  }
  g << wind_arrows(t, t.wind, true, !shifted, l);
  if (shifted) {
    g << wind_arrows(t, t.wind_shift->wind, false, true, l);
    const int s = t.wind_shift->step;
    bool any = false;
    for (int i = 0; i < t.num_uavs; ++i) {
      if (!t.moved(i, s)) continue;
      g << t.steps[s - 1].positions[i].first << " " << t.steps[s - 1].positions[i].second << "\n";
      any = true;
    }
    if (!any) g << "NaN NaN\n";
    g << "e\n";
  }
  return g.str();
}

// The legend entries beside the UAVs' (wind, wind shift, failure), at most.
int legend_extras(const EpisodeTrace& t) {
  bool any_failure = false;
  for (int i = 0; i < t.num_uavs; ++i) any_failure = any_failure || t.failure_step(i) > 0;
  return 1 + (t.wind_shift ? 2 : 0) + (any_failure ? 1 : 0);
}

FrameLayout layout_of(const EpisodeTrace& t, double scale) {
  return frame_layout(t.width, t.height, t.num_uavs, legend_extras(t), scale);
}

std::string common_setup(const EpisodeTrace& t, const FrameLayout& l) {
  std::ostringstream g;
  const int w = t.width, h = t.height;
  g << "set size ratio -1\n"
    << "set xrange [" << -l.margin << ":" << w - 1 + l.margin << "]\nset yrange [" << -l.margin
    << ":" << h - 1 + l.margin << "]\n"
    << "set xtics 0," << l.tic_step << "," << w - 1 << " scale 0\nset ytics 0," << l.tic_step << ","
    << h - 1 << " scale 0\n"
    << "set border 0\n";
  const char* key_title = "'o start   x crash   dashed: bad' noenhanced";
  if (l.compact) {
    g << "set key below center vertical maxrows " << l.key_rows
      << " box opaque font ',9' samplen 2 title " << key_title << "\n";
  } else {
    g << "set key outside right top box opaque title " << key_title << "\n";
  }
  g << "set style textbox opaque noborder\n"
    << "set palette defined (0 '#5fa35f', 1 '#eedcb3', 2 '#c9a66b', 3 '#9c3b2b')\n"
    << "set cbrange [0:3]\nunset colorbox\n";
  // Cell borders.
  for (int x = 0; x <= w; ++x) {
    g << "set arrow from " << x - 0.5 << ",-0.5 to " << x - 0.5 << "," << h - 0.5
      << " nohead front lc rgb '#ffffff' lw 1\n";
  }
  for (int y = 0; y <= h; ++y) {
    g << "set arrow from -0.5," << y - 0.5 << " to " << w - 0.5 << "," << y - 0.5
      << " nohead front lc rgb '#ffffff' lw 1\n";
  }
  return g.str();
}

// Reads every episode of a log, or (only >= 0) just episode `only`.
std::vector<EpisodeTrace> read_traces(std::istream& in, const std::string& source, int only) {
  std::vector<EpisodeTrace> traces;
  EpisodeTrace* t = nullptr;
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
        t = nullptr;
        if (only >= 0 && !traces.empty()) break;
        const int episode = j.at("episode").get<int>();
        if (only >= 0 && episode != only) continue;
        t = &traces.emplace_back();
        t->episode = episode;
        t->seed = j.at("seed").get<std::uint64_t>();
        const Json& s = j.at("scenario");
        t->width = s.at("width").get<int>();
        t->height = s.at("height").get<int>();
        t->num_uavs = s.at("num_uavs").get<int>();
        t->good_condition = s.at("good_condition").get<double>();
        for (const auto& o : j.at("obstacles")) t->obstacles.push_back(xy(o));
        for (const auto& o : j.at("starts")) t->starts.push_back(xy(o));
        t->conditions = j.at("conditions").get<std::vector<double>>();
        t->wind = {j.at("wind").at(0).get<double>(), j.at("wind").at(1).get<double>()};
        if (t->width < 1 || t->height < 1 || t->num_uavs < 1 || t->num_uavs > env::kMaxUavs ||
            static_cast<int>(t->starts.size()) != t->num_uavs ||
            static_cast<int>(t->conditions.size()) != t->num_uavs) {
          throw std::runtime_error("inconsistent episode line");
        }
        // Dynamics: absent in logs written before them.
        t->thresholds = j.value("thresholds", std::vector<double>{});
        const Json none = Json::array();
        const Json& sudden = j.contains("sudden_failure") ? j.at("sudden_failure") : none;
        if (!sudden.empty())
          t->sudden_failure = std::pair{sudden.at(0).get<int>(), sudden.at(1).get<int>()};
        const Json& shift = j.contains("wind_shift") ? j.at("wind_shift") : none;
        if (!shift.empty()) {
          t->wind_shift = EpisodeTrace::WindShift{
              shift.at(0).get<int>(), {shift.at(1).get<double>(), shift.at(2).get<double>()}};
          if (t->wind_shift->step < 1) throw std::runtime_error("wind_shift step below 1");
        }
        if (!t->thresholds.empty() && static_cast<int>(t->thresholds.size()) != t->num_uavs) {
          throw std::runtime_error("expected one threshold per UAV");
        }
      } else if (type == "step" && t != nullptr) {
        EpisodeTrace::Step step;
        const std::size_t n = static_cast<std::size_t>(t->num_uavs);
        for (const auto& p : j.at("positions")) step.positions.push_back(xy(p));
        step.active = j.at("active").get<std::vector<bool>>();
        step.crashed = j.at("crashed").get<std::vector<bool>>();
        step.actions = j.value("actions", std::vector<int>{});
        const std::vector<double>& before =
            t->steps.empty() ? t->conditions : t->steps.back().conditions;
        step.conditions = j.value("conditions", before);
        step.failed = j.value("failed", std::vector<bool>(n, false));
        if (step.positions.size() != n || step.active.size() != n || step.crashed.size() != n ||
            step.conditions.size() != n || step.failed.size() != n ||
            (!step.actions.empty() && step.actions.size() != n)) {
          throw std::runtime_error(
              "expected one position, action, active, crashed, conditions and failed entry per "
              "UAV");
        }
        for (const auto& [x, y] : step.positions) {
          if (x < 0 || y < 0 || x >= t->width || y >= t->height)
            throw std::runtime_error("position outside the grid");
        }
        t->steps.push_back(std::move(step));
      } else if (type == "end" && t != nullptr) {
        t->reason = j.at("reason").get<std::string>();
        t->episode_return = j.at("return").get<double>();
        t->coverage = j.at("coverage").get<double>();
        t = nullptr;
      }
    } catch (const std::exception& e) {
      throw std::runtime_error(where + ": not a valid episode-log line (" + e.what() + ")");
    }
  }
  return traces;
}

}  // namespace

int EpisodeTrace::failure_step(int uav) const {
  for (std::size_t s = 0; s < steps.size(); ++s) {
    if (steps[s].failed[uav]) return static_cast<int>(s) + 1;
  }
  return 0;
}

std::string EpisodeTrace::failure_cause(int uav, int step) const {
  const Step& s = steps[step - 1];
  if (!s.actions.empty() && s.actions[uav] < 0) return "external";
  // Conditions and thresholds are whole hundredths (docs/environment.md "Dynamics").
  if (!thresholds.empty() &&
      std::lround(s.conditions[uav] * 100) < std::lround(thresholds[uav] * 100)) {
    return "wear-out";
  }
  if (sudden_failure && sudden_failure->first == uav && sudden_failure->second == step)
    return "sudden";
  return "failure";
}

bool EpisodeTrace::moved(int uav, int step) const {
  const Step& s = steps[step - 1];
  if (s.crashed[uav]) return false;
  // Logs carry actions (-1: inactive); without them, a UAV active after the step or failing in it
  // moved.
  return s.actions.empty() ? s.active[uav] || s.failed[uav] : s.actions[uav] >= 0;
}

EpisodeTrace read_episode(std::istream& in, int episode, const std::string& source) {
  std::vector<EpisodeTrace> traces = read_traces(in, source, episode);
  if (traces.empty()) {
    throw std::runtime_error(source + ": no episode " + std::to_string(episode) +
                             " in the log; expected an {\"type\":\"episode\",\"episode\":" +
                             std::to_string(episode) + ",...} line");
  }
  return std::move(traces.front());
}

std::vector<EpisodeTrace> read_episodes(std::istream& in, const std::string& source) {
  return read_traces(in, source, -1);
}

namespace {

// A script's terminal (with its options and font), size and output file.
std::string output_setup(const std::string& terminal, const std::string& font, const FrameLayout& l,
                         const std::string& path) {
  std::ostringstream g;
  g << "set terminal " << terminal << " size " << l.width_px << "," << l.height_px << " " << font
    << "\nset output " << quoted(path) << "\n";
  return g.str();
}

}  // namespace

std::string png_script(const EpisodeTrace& t, const std::string& png_path) {
  const FrameLayout l = layout_of(t, 1.0);
  std::ostringstream g;
  g << output_setup("pngcairo", "enhanced font 'Sans,11'", l, png_path) << common_setup(t, l)
    << frame_commands(t, static_cast<int>(t.steps.size()), l) << "unset output\n";
  return g.str();
}

std::string gif_script(const EpisodeTrace& t, const std::string& gif_path) {
  const FrameLayout l = layout_of(t, 0.9);
  std::ostringstream g;
  g << output_setup("gif animate delay 25 loop 0", "font 'Sans,10'", l, gif_path)
    << common_setup(t, l);
  for (int frame = 0; frame <= static_cast<int>(t.steps.size()); ++frame)
    g << frame_commands(t, frame, l);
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
