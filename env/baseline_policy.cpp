#include "env/baseline_policy.h"

#include <cmath>
#include <cstdlib>

#include "env/region_partition.h"

namespace swarmrl::env {

void BaselinePolicy::begin_episode(const CoverageEnv& env) {
  const Scenario& s = env.scenario();
  const int n = env.num_uavs();
  std::vector<std::uint8_t> obstacle(s.num_cells());
  for (int c = 0; c < s.num_cells(); ++c) obstacle[c] = env.obstacle(c);
  std::vector<int> starts(n);
  for (int i = 0; i < n; ++i) {
    const auto [x, y] = env.position(i);
    starts[i] = y * s.width + x;
  }
  regions_ = partition_regions(s.width, s.height, obstacle, starts);

  const auto wind = env.wind();
  const LaneAxis wind_axis = std::abs(wind[0]) >= std::abs(wind[1]) ? LaneAxis::AlongX : LaneAxis::AlongY;
  const LaneAxis cross_axis = wind_axis == LaneAxis::AlongX ? LaneAxis::AlongY : LaneAxis::AlongX;
  walks_.assign(n, {});
  axes_.assign(n, LaneAxis::AlongX);
  for (int i = 0; i < n; ++i) {
    if (variant_ == Variant::Wind) axes_[i] = env.good(i) ? wind_axis : cross_axis;
    std::vector<bool> in_region(s.num_cells());
    for (int c = 0; c < s.num_cells(); ++c) in_region[c] = regions_[c] == i;
    walks_[i] = plan_lanes(s.width, s.height, in_region, starts[i], axes_[i]);
  }
  t_ = 0;
}

// The walk's cell at time t; after its end the walk is flown back and forth.
int BaselinePolicy::planned_cell(int uav, int t) const {
  const auto& walk = walks_[uav];
  const int last = static_cast<int>(walk.size()) - 1;
  if (last <= 0) return walk.empty() ? -1 : walk[0];
  if (t <= last) return walk[t];
  const int phase = (t - last) % (2 * last);
  return phase <= last ? walk[last - phase] : walk[phase - last];
}

void BaselinePolicy::act(const CoverageEnv& env, const float* /*obs*/, std::int32_t* actions) {
  const int width = env.scenario().width;
  for (int i = 0; i < env.num_uavs(); ++i) {
    actions[i] = 0;
    if (!env.active(i)) continue;
    const auto [x, y] = env.position(i);
    const int next = planned_cell(i, t_ + 1);
    const int dx = next % width - x, dy = next / width - y;
    for (int a = 0; a < kNumActions; ++a) {
      if (kActionDx[a] == dx && kActionDy[a] == dy) actions[i] = a;
    }
  }
  ++t_;
}

}  // namespace swarmrl::env
