#include "runtime/monitor/mission_view.h"

#include <array>
#include <cstdio>
#include <string_view>

#include "runtime/mission/mission_codec.h"
#include "runtime/transport/enum_name.h"

namespace swarmrl::process {

namespace {

const char* phase_name(transport::MissionPhase phase) {
  constexpr std::array<const char*, 3> kNames{"flying", "episode over", "finished"};
  return transport::name_in(kNames, phase);
}

// A sample the grid can be drawn from: every per-cell and per-UAV array of
// the right size (a corrupt or foreign-sized sample must not be indexed).
bool consistent(const transport::MissionState& s) {
  if (s.width <= 0 || s.height <= 0) return false;
  if (s.visits.size() != static_cast<std::size_t>(s.width) * static_cast<std::size_t>(s.height))
    return false;
  const std::size_t n = s.x.size();
  return s.y.size() == n && s.active.size() == n && s.conditions.size() == n &&
         (s.lost.empty() || s.lost.size() == n);
}

// One character per UAV of the largest swarm (env::kMaxUavs): digits, then
// capitals, then small letters without 'x' (the lost marker), then three
// signs; the list under the grid names each UAV's character.
constexpr std::string_view kUavGlyphs =
    "0123456789ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwyz+=@";
static_assert(kUavGlyphs.size() == 64, "one glyph per UAV of the largest swarm");

char uav_char(std::size_t id) { return id < kUavGlyphs.size() ? kUavGlyphs[id] : '*'; }

}  // namespace

void MissionView::on_state(const transport::MissionState& state) {
  if (state.run_id != mission_ || !consistent(state)) {
    ++ignored_;
    return;
  }
  get_field(state, field_);
  episode_ = state.episode;
  width_ = state.width;
  height_ = state.height;
  phase_ = state.phase;
  lost_ = state.lost;
  lost_.resize(field_.x.size(), 0);  // a state without lost flags: none lost
  has_state_ = true;
}

int MissionView::visited_cells() const {
  int n = 0;
  for (const std::int32_t v : field_.visits) n += v > 0;
  return n;
}

int MissionView::free_cells() const {
  int n = 0;
  for (const std::int32_t v : field_.visits) n += v != env::FieldState::kObstacleCell;
  return n;
}

std::string MissionView::render() const {
  char line[256];
  if (!has_state_) {
    std::snprintf(line, sizeof line, "waiting for mission '%s' (no mission state yet)\n",
                  mission_.c_str());
    std::string out = line;
    if (ignored_ > 0) out += "  " + std::to_string(ignored_) + " state(s) ignored\n";
    return out;
  }
  const int visited = visited_cells(), free = free_cells();
  std::string out;
  out.reserve(static_cast<std::size_t>(height_ + 4) * static_cast<std::size_t>(2 * width_ + 8) +
              field_.x.size() * 64 + 256);
  std::snprintf(line, sizeof line,
                "mission %s: episode %d, step %d, %s, coverage %.2f (%d/%d free cells), "
                "wind (%.2f, %.2f)\n",
                mission_.c_str(), episode_, field_.steps, phase_name(phase_),
                free > 0 ? static_cast<double>(visited) / free : 0.0, visited, free, field_.wind[0],
                field_.wind[1]);
  out += line;

  // The cells, then the UAVs over them: the down ones first so that an
  // active UAV is never hidden under a lost one's last position.
  std::string cells(field_.visits.size(), kUnvisited);
  for (std::size_t c = 0; c < cells.size(); ++c) {
    if (field_.visits[c] == env::FieldState::kObstacleCell) {
      cells[c] = kObstacle;
    } else if (field_.visits[c] > 0) {
      cells[c] = kVisited;
    }
  }
  const auto at = [this](int x, int y) { return static_cast<std::size_t>(y * width_ + x); };
  const auto down = [this](std::size_t i) { return lost_[i] != 0 || field_.active[i] == 0; };
  for (const bool draw_down : {true, false}) {
    for (std::size_t i = 0; i < field_.x.size(); ++i) {
      const int x = field_.x[i], y = field_.y[i];
      if (down(i) != draw_down || x < 0 || x >= width_ || y < 0 || y >= height_) continue;
      cells[at(x, y)] = draw_down ? kDownUav : uav_char(i);
    }
  }
  // North (y = height - 1) on top, as on a map; a space between cells keeps
  // the grid about square in a terminal's tall character cells.
  for (int y = height_ - 1; y >= 0; --y) {
    std::snprintf(line, sizeof line, "%4d ", y);
    out += line;
    for (int x = 0; x < width_; ++x) {
      out += ' ';
      out += cells[at(x, y)];
    }
    out += '\n';
  }
  out += "     ";
  for (int x = 0; x < width_; ++x) {
    out += ' ';
    out += static_cast<char>('0' + x % 10);
  }
  out +=
      field_.x.size() <= 10
          ? "\n  # obstacle  . unvisited  : visited  0-9 UAV  x lost or inactive\n"
          : "\n  # obstacle  . unvisited  : visited  0-9 A-Z a-z + = @ UAV (list below)  x lost or "
            "inactive\n";

  for (std::size_t i = 0; i < field_.x.size(); ++i) {
    const std::int32_t c = field_.conditions[i];
    // UAVs 0-9 are drawn as their number; the others' character is named.
    char glyph[8] = "";
    if (i >= 10) std::snprintf(glyph, sizeof glyph, " (%c)", uav_char(i));
    std::snprintf(line, sizeof line, "  uav %zu%s  at (%d,%d)  condition %s%d.%02d  %s\n", i, glyph,
                  field_.x[i], field_.y[i], c < 0 ? "-" : "", (c < 0 ? -c : c) / 100,
                  (c < 0 ? -c : c) % 100,
                  lost_[i] ? "lost" : (field_.active[i] ? "active" : "inactive"));
    out += line;
  }
  if (ignored_ > 0) out += "  " + std::to_string(ignored_) + " state(s) ignored\n";
  return out;
}

}  // namespace swarmrl::process
