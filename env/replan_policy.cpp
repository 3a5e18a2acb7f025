#include "env/replan_policy.h"

namespace swarmrl::env {

void observe_swarm(const CoverageEnv& env, SwarmView& view) {
  const Scenario& s = env.scenario();
  const int n = env.num_uavs();
  view.width = s.width;
  view.height = s.height;
  view.obstacle.resize(s.num_cells());
  view.visited.resize(s.num_cells());
  for (int c = 0; c < s.num_cells(); ++c) {
    view.obstacle[c] = env.obstacle(c);
    view.visited[c] = env.visits(c) > 0;
  }
  view.position.resize(n);
  view.active.resize(n);
  view.good.resize(n);
  for (int i = 0; i < n; ++i) {
    const auto [x, y] = env.position(i);
    view.position[i] = y * s.width + x;
    view.active[i] = env.active(i);
    view.good[i] = env.good(i);
  }
  view.wind = env.wind();
}

void ReplanPolicy::begin_episode(const CoverageEnv& env) {
  observe_swarm(env, view_);
  begin_episode(view_);
}

void ReplanPolicy::act(const CoverageEnv& env, const float* /*obs*/, std::int32_t* actions) {
  observe_swarm(env, view_);
  act(view_, actions);
}

void ReplanPolicy::begin_episode(const SwarmView& view) {
  replans_.fill(0);
  forced_moves_ = 0;
  replan(view, ReplanReason::Start);
}

void ReplanPolicy::replan(const SwarmView& view, ReplanReason reason) {
  plan_ = plan_swarm(view);
  cursor_.assign(view.num_uavs(), 0);
  planned_active_ = view.active;
  planned_good_ = view.good;
  planned_wind_axis_ = wind_axis(view.wind);
  ++replans_[static_cast<int>(reason)];
}

ReplanReason ReplanPolicy::invalidated(const SwarmView& view) const {
  const int n = view.num_uavs();
  for (int i = 0; i < n; ++i) {
    if (planned_active_[i] && !view.active[i]) return ReplanReason::UavLost;
  }
  if (wind_axis(view.wind) != planned_wind_axis_) return ReplanReason::WindShift;
  for (int i = 0; i < n; ++i) {
    if (view.active[i] && view.good[i] != planned_good_[i]) return ReplanReason::Condition;
  }
  for (int i = 0; i < n; ++i) {
    if (!view.active[i]) continue;
    const auto& walk = plan_.walk[i];
    if (view.position[i] != walk[cursor_[i]]) return ReplanReason::OffPlan;
    if (walk.size() > 1 && cursor_[i] + 1 == static_cast<int>(walk.size()))
      return ReplanReason::WalkDone;
  }
  return ReplanReason::Start;
}

void ReplanPolicy::act(const SwarmView& view, std::int32_t* actions) {
  const int n = view.num_uavs();
  const ReplanReason reason = invalidated(view);
  if (reason != ReplanReason::Start) replan(view, reason);

  const int w = view.width, h = view.height;
  next_.assign(n, -1);
  for (int i = 0; i < n; ++i) {
    const auto& walk = plan_.walk[i];
    if (view.active[i] && cursor_[i] + 1 < static_cast<int>(walk.size())) {
      next_[i] = walk[cursor_[i] + 1];
      ++cursor_[i];
    }
  }
  // Walks never meet (disjoint regions), so only a UAV without a next cell
  // needs one: the first move that hits no obstacle, wall, target of another
  // UAV or swap with one.
  for (int i = 0; i < n; ++i) {
    if (!view.active[i] || next_[i] >= 0) continue;
    const int x = view.position[i] % w, y = view.position[i] / w;
    for (int a = 0; a < kNumActions && next_[i] < 0; ++a) {
      const int tx = x + kActionDx[a], ty = y + kActionDy[a];
      if (tx < 0 || tx >= w || ty < 0 || ty >= h || view.obstacle[ty * w + tx]) continue;
      const int t = ty * w + tx;
      bool safe = true;
      for (int j = 0; j < n && safe; ++j) {
        if (j == i || !view.active[j]) continue;
        safe = next_[j] != t && !(view.position[j] == t && next_[j] == view.position[i]);
      }
      if (safe) next_[i] = t;
    }
    ++forced_moves_;
  }
  for (int i = 0; i < n; ++i) {
    actions[i] = 0;
    if (!view.active[i] || next_[i] < 0) continue;
    const int dx = next_[i] % w - view.position[i] % w, dy = next_[i] / w - view.position[i] / w;
    for (int a = 0; a < kNumActions; ++a) {
      if (kActionDx[a] == dx && kActionDy[a] == dy) actions[i] = a;
    }
  }
}

}  // namespace swarmrl::env
