#include "env/scenario.h"

#include <algorithm>
#include <cmath>
#include <initializer_list>
#include <sstream>
#include <utility>

#include "env/layout.h"
#include "env/obs_layout.h"

namespace swarmrl::env {
namespace {

constexpr int kMaxSide = 1000;

template <typename T>
std::string field_value(const char* field, T value) {
  std::ostringstream out;
  out << "env." << field << "=" << value;
  return out.str();
}

void require_int(const char* field, int value, int lo, int hi) {
  if (value < lo || value > hi) {
    throw ScenarioError(field_value(field, value) + ": expected an integer from " +
                        std::to_string(lo) + " to " + std::to_string(hi));
  }
}

void require_finite(const char* field, double value) {
  if (!std::isfinite(value)) {
    throw ScenarioError(field_value(field, value) + ": expected a finite number");
  }
}

double probability(const char* field, double value) {
  if (!(value >= 0 && value <= 1)) {
    throw ScenarioError(field_value(field, value) + ": expected a probability from 0 to 1");
  }
  return value;
}

// A value from 0 to 1 with at most 2 decimals, as whole hundredths.
int hundredths(const char* field, double value) {
  if (!(value >= 0 && value <= 1)) {
    throw ScenarioError(field_value(field, value) + ": expected a condition from 0 to 1");
  }
  const double scaled = std::round(value * 100.0);
  if (std::abs(scaled - value * 100.0) > 1e-6) {
    throw ScenarioError(field_value(field, value) +
                        ": expected at most 2 decimals (whole hundredths of condition)");
  }
  return static_cast<int>(scaled);
}

// The scenario's value of an enum field of the config, or a ScenarioError
// naming the field and the values expected.
template <class Pb, class Value>
Value enum_field(const char* field, Pb value, std::initializer_list<std::pair<Pb, Value>> table,
                 const char* expected) {
  for (const auto& [pb_value, v] : table) {
    if (pb_value == value) return v;
  }
  throw ScenarioError(field_value(field, static_cast<int>(value)) + ": expected " + expected);
}

}  // namespace

const char* wind_mode_name(WindMode mode) {
  return mode == WindMode::Cardinal ? "CARDINAL" : "CONTINUOUS";
}

const char* observation_kind_name(ObservationKind kind) {
  return kind == ObservationKind::Paper ? "PAPER" : "LOCAL";
}

int Scenario::obs_size() const { return ObsLayout::of(*this).size(); }

Scenario Scenario::from_config(const pb::EnvConfig& config) {
  Scenario s;
  require_int("width", config.width(), 1, kMaxSide);
  require_int("height", config.height(), 1, kMaxSide);
  s.width = config.width();
  s.height = config.height();
  require_int("num_uavs", config.num_uavs(), 1, kMaxUavs);
  s.num_uavs = config.num_uavs();
  const int cells = s.width * s.height;
  if (cells < s.num_uavs) {
    throw ScenarioError(field_value("num_uavs", s.num_uavs) + ": a " + std::to_string(s.width) +
                        "x" + std::to_string(s.height) + " grid has only " + std::to_string(cells) +
                        " cells; expected at most one UAV per cell");
  }
  // Reset rule 2: UAV k starts on side order[k mod 4], so each side holds up
  // to ceil(num_uavs / 4) UAVs and must be at least that long.
  const int share = (s.num_uavs + kSides - 1) / kSides;
  if (s.width < share || s.height < share) {
    throw ScenarioError(
        field_value("width", s.width) + ", " + field_value("height", s.height) + " with " +
        field_value("num_uavs", s.num_uavs) +
        ": each side of the grid holds up to ceil(num_uavs/4) = " + std::to_string(share) +
        " start cells; expected width and height of at least " + std::to_string(share));
  }
  require_int("num_obstacles", config.num_obstacles(), 0, cells - s.num_uavs);
  s.num_obstacles = config.num_obstacles();
  require_int("max_visits", config.max_visits(), 1, 1'000'000);
  s.max_visits = config.max_visits();
  require_int("max_steps", config.max_steps(), 0, 1'000'000'000);
  s.max_steps = config.max_steps() == 0 ? 2 * cells : config.max_steps();

  require_finite("condition_min", config.condition_min());
  require_finite("condition_max", config.condition_max());
  if (config.condition_min() < 0 || config.condition_min() > 1) {
    throw ScenarioError(field_value("condition_min", config.condition_min()) +
                        ": expected a condition from 0 to 1");
  }
  if (config.condition_max() < 0 || config.condition_max() > 1) {
    throw ScenarioError(field_value("condition_max", config.condition_max()) +
                        ": expected a condition from 0 to 1");
  }
  if (config.condition_min() > config.condition_max()) {
    throw ScenarioError(field_value("condition_min", config.condition_min()) +
                        ": expected condition_min <= condition_max (" +
                        field_value("condition_max", config.condition_max()) + ")");
  }
  s.condition_min = config.condition_min();
  s.condition_max = config.condition_max();
  require_finite("good_condition", config.good_condition());
  s.good_condition = config.good_condition();

  s.wind = enum_field<pb::WindMode, WindMode>(
      "wind", config.wind(),
      {{pb::CARDINAL, WindMode::Cardinal}, {pb::CONTINUOUS, WindMode::Continuous}},
      "CARDINAL or CONTINUOUS");

  const std::pair<const char*, double> rewards[] = {
      {"r_new", config.r_new()},
      {"r_revisit", config.r_revisit()},
      {"r_coop", config.r_coop()},
      {"r_usage_good_aligned", config.r_usage_good_aligned()},
      {"r_usage_good_cross", config.r_usage_good_cross()},
      {"r_usage_bad_aligned", config.r_usage_bad_aligned()},
      {"r_usage_bad_cross", config.r_usage_bad_cross()},
      {"r_fail_base", config.r_fail_base()},
      {"r_complete", config.r_complete()},
  };
  for (const auto& [name, value] : rewards) require_finite(name, value);
  s.r_new = config.r_new();
  s.r_revisit = config.r_revisit();
  s.r_coop = config.r_coop();
  s.r_usage_good_aligned = config.r_usage_good_aligned();
  s.r_usage_good_cross = config.r_usage_good_cross();
  s.r_usage_bad_aligned = config.r_usage_bad_aligned();
  s.r_usage_bad_cross = config.r_usage_bad_cross();
  s.r_fail_base = config.r_fail_base();
  s.r_complete = config.r_complete();

  // Dynamics (ENV_SPEC.md "Dynamics").
  const std::pair<const char*, int> wear[] = {{"wear_head", config.wear_head()},
                                              {"wear_cross", config.wear_cross()},
                                              {"wear_tail", config.wear_tail()}};
  for (const auto& [name, value] : wear) {
    if (value < 0 || value > 100) {
      throw ScenarioError(field_value(name, value) +
                          ": expected a whole number of hundredths of condition from 0 to 100");
    }
  }
  s.wear_head = config.wear_head();
  s.wear_cross = config.wear_cross();
  s.wear_tail = config.wear_tail();
  s.wearout_max = hundredths("wearout_max", config.wearout_max());
  require_finite("r_wearout", config.r_wearout());
  s.r_wearout = config.r_wearout();
  s.sudden_failure_prob = probability("sudden_failure_prob", config.sudden_failure_prob());
  s.wind_shift_prob = probability("wind_shift_prob", config.wind_shift_prob());
  const int default_last_step = std::max(1, cells / s.num_uavs);
  require_int("sudden_failure_last_step", config.sudden_failure_last_step(), 0, 1'000'000'000);
  require_int("wind_shift_last_step", config.wind_shift_last_step(), 0, 1'000'000'000);
  s.sudden_failure_last_step = config.sudden_failure_last_step() == 0
                                   ? default_last_step
                                   : config.sudden_failure_last_step();
  s.wind_shift_last_step =
      config.wind_shift_last_step() == 0 ? default_last_step : config.wind_shift_last_step();

  s.observation = enum_field<pb::ObservationKind, ObservationKind>(
      "observation", config.observation(),
      {{pb::PAPER, ObservationKind::Paper}, {pb::LOCAL, ObservationKind::Local}}, "PAPER or LOCAL");
  require_int("view_radius", config.view_radius(), 1, kMaxViewRadius);
  require_int("coarse_blocks", config.coarse_blocks(), 1, kMaxCoarseBlocks);
  require_int("neighbours", config.neighbours(), 0, kMaxNeighbours);
  s.view_radius = config.view_radius();
  s.coarse_blocks = config.coarse_blocks();
  s.neighbours = config.neighbours();

  // A layout must exist: try a bounded number of draws with a fixed seed.
  LayoutSampler sampler(s.width, s.height, s.num_uavs, s.num_obstacles);
  Rng rng(0x5eed);
  if (!sampler.draw(rng, layout_probe_attempts(cells))) {
    if (s.num_obstacles == 0) {
      // The sides share their corner cells: too many UAVs for distinct starts.
      throw ScenarioError(field_value("num_uavs", s.num_uavs) + ": the sides of a " +
                          std::to_string(s.width) + "x" + std::to_string(s.height) +
                          " grid (sharing their corners) have no distinct start cell for every "
                          "UAV; expected fewer UAVs or a larger grid");
    }
    throw ScenarioError(field_value("num_obstacles", s.num_obstacles) + ": on a " +
                        std::to_string(s.width) + "x" + std::to_string(s.height) + " grid with " +
                        std::to_string(s.num_uavs) +
                        " UAVs no layout was found whose free cells form one connected region "
                        "with a distinct free start cell on its side for every UAV; expected "
                        "fewer obstacles");
  }
  return s;
}

Scenario Scenario::paper() { return from_config(pb::EnvConfig{}); }

}  // namespace swarmrl::env
