#include "env/baseline_policy.h"

#include <algorithm>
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
  const LaneAxis wind_axis =
      std::abs(wind[0]) >= std::abs(wind[1]) ? LaneAxis::AlongX : LaneAxis::AlongY;
  const LaneAxis cross_axis = wind_axis == LaneAxis::AlongX ? LaneAxis::AlongY : LaneAxis::AlongX;
  walks_.assign(n, {});
  axes_.assign(n, LaneAxis::AlongX);
  for (int i = 0; i < n; ++i) {
    if (variant_ == Variant::Wind) axes_[i] = env.good(i) ? wind_axis : cross_axis;
    std::vector<bool> in_region(s.num_cells());
    for (int c = 0; c < s.num_cells(); ++c) in_region[c] = regions_[c] == i;
    walks_[i] = plan_lanes(s.width, s.height, in_region, starts[i], axes_[i]);
  }
  targets_.assign(n, -1);
  patrol_.assign(n, 0);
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
  const int n = env.num_uavs();
  for (int i = 0; i < n; ++i) targets_[i] = env.active(i) ? planned_cell(i, t_ + 1) : -1;
  for (int i = 0; i < n; ++i) {
    actions[i] = 0;
    if (!env.active(i)) continue;
    const auto [x, y] = env.position(i);
    // The walk's move, if the UAV is where its walk says and the walk has one.
    int planned = -1;
    if (planned_cell(i, t_) == y * width + x) {
      const int dx = targets_[i] % width - x, dy = targets_[i] / width - y;
      for (int a = 0; a < kNumActions; ++a) {
        if (kActionDx[a] == dx && kActionDy[a] == dy) planned = a;
      }
    }
    // Done with its walk, and flying it back would end the mission
    // INEFFICIENT (a cell already visited max_visits times: a small region,
    // or a cell the walk crosses often): patrol the region instead.
    const int last = static_cast<int>(walks_[i].size()) - 1;
    if (planned >= 0 && t_ >= last && env.visits(targets_[i]) >= env.scenario().max_visits) {
      patrol_[i] = 1;
    }
    if (patrol_[i]) {
      actions[i] = patrol(env, i);
    } else {
      actions[i] = planned >= 0 && safe(env, i, planned) ? planned : fallback(env, i, planned);
    }
    targets_[i] = (y + kActionDy[actions[i]]) * width + x + kActionDx[actions[i]];
  }
  ++t_;
}

// Where UAV i's move `a` does not crash by ENV_SPEC step 2: inside the grid,
// not an obstacle, and neither the target of another UAV (the moves chosen so
// far, the plans of the rest) nor a swap with one.
bool BaselinePolicy::safe(const CoverageEnv& env, int i, int a) const {
  const Scenario& s = env.scenario();
  const auto [x, y] = env.position(i);
  const int tx = x + kActionDx[a], ty = y + kActionDy[a];
  if (tx < 0 || ty < 0 || tx >= s.width || ty >= s.height) return false;
  const int target = ty * s.width + tx, here = y * s.width + x;
  if (env.obstacle(target)) return false;
  for (int j = 0; j < env.num_uavs(); ++j) {
    if (j == i || !env.active(j)) continue;
    const auto [xj, yj] = env.position(j);
    if (targets_[j] == target || (yj * s.width + xj == target && targets_[j] == here)) return false;
  }
  return true;
}

// A patrolling UAV (done, its walk worn out) flies to its least visited
// neighbour in its own region (ties: the lowest action), where no other UAV
// plans to go; if its region offers none below max_visits, it leaves it as
// fallback() does.
int BaselinePolicy::patrol(const CoverageEnv& env, int i) const {
  const Scenario& s = env.scenario();
  const auto [x, y] = env.position(i);
  int best = -1, best_visits = 0;
  for (int a = 0; a < kNumActions; ++a) {
    const int tx = x + kActionDx[a], ty = y + kActionDy[a];
    if (tx < 0 || ty < 0 || tx >= s.width || ty >= s.height) continue;
    const int c = ty * s.width + tx;
    if (regions_[c] != i || !safe(env, i, a)) continue;
    if (best < 0 || env.visits(c) < best_visits) best = a, best_visits = env.visits(c);
  }
  return best >= 0 && best_visits < s.max_visits ? best : fallback(env, i, best);
}

// A UAV whose walk gives it no move (its region is its start cell alone,
// boxed in by the border, obstacles and another UAV's start), or that has
// left its walk for that reason, flies to its least visited safe neighbour
// (ties: the lowest action); with no safe move, the planned one, else N.
int BaselinePolicy::fallback(const CoverageEnv& env, int i, int planned) const {
  const int width = env.scenario().width;
  const auto [x, y] = env.position(i);
  int best = -1, best_visits = 0;
  for (int a = 0; a < kNumActions; ++a) {
    if (!safe(env, i, a)) continue;
    const int visits = env.visits((y + kActionDy[a]) * width + x + kActionDx[a]);
    if (best < 0 || visits < best_visits) best = a, best_visits = visits;
  }
  return best >= 0 ? best : std::max(planned, 0);
}

}  // namespace swarmrl::env
