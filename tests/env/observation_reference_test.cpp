// The optimised observation writers (incremental maps, ring search for the
// closest unvisited cell, tables, the nearest-neighbour partial sort) against
// naive transcriptions of docs/environment.md "Observation of UAV i" (PAPER)
// and "Local observation" (LOCAL), built only from the env's public state,
// over random rollouts, for 1 to 64 UAVs.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <string>
#include <utility>
#include <vector>

#include "env/coverage_env.h"
#include "env/random_policy.h"

namespace swarmrl::env {
namespace {

// The map value of cell (x, y) as UAV i sees it: 1.0 outside the grid, on
// an obstacle or under another active UAV, else min(count, max_visits) /
// max_visits (part 1 of both observations).
float map_value(const CoverageEnv& env, int i, int x, int y) {
  const Scenario& s = env.scenario();
  if (x < 0 || y < 0 || x >= s.width || y >= s.height) return 1.0f;
  const int c = y * s.width + x;
  if (env.obstacle(c)) return 1.0f;
  for (int j = 0; j < s.num_uavs; ++j) {
    if (j != i && env.active(j) && env.position(j) == std::make_pair(x, y)) return 1.0f;
  }
  return static_cast<float>(static_cast<double>(std::min(env.visits(c), s.max_visits)) /
                            s.max_visits);
}

// Part 4 of both: the offset to the closest unvisited free cell (Manhattan,
// ties to the lowest index), normalised; 0, 0 when none is left.
void push_closest_unvisited(const CoverageEnv& env, int i, std::vector<float>& o) {
  const Scenario& s = env.scenario();
  const int w = s.width, h = s.height;
  const double dx = std::max(w - 1, 1), dy = std::max(h - 1, 1);
  const auto [xi, yi] = env.position(i);
  int best = -1, best_d = 0;
  for (int c = 0; c < w * h; ++c) {
    if (env.obstacle(c) || env.visits(c) > 0) continue;
    const int d = std::abs(c % w - xi) + std::abs(c / w - yi);
    if (best < 0 || d < best_d) {
      best = c;
      best_d = d;
    }
  }
  o.push_back(best < 0 ? 0.0f : static_cast<float>((best % w - xi) / dx));
  o.push_back(best < 0 ? 0.0f : static_cast<float>((best / w - yi) / dy));
}

std::vector<float> paper_reference(const CoverageEnv& env, int i) {
  const Scenario& s = env.scenario();
  const int w = s.width, h = s.height, n = s.num_uavs;
  const double dx = std::max(w - 1, 1), dy = std::max(h - 1, 1);
  const auto [xi, yi] = env.position(i);
  const auto value = [&](int x, int y) { return map_value(env, i, x, y); };
  std::vector<float> o;
  for (int c = 0; c < w * h; ++c) o.push_back(value(c % w, c / w));
  o.push_back(static_cast<float>(xi / dx));
  o.push_back(static_cast<float>(yi / dy));
  for (int j = 0; j < n; ++j) {
    if (j == i) continue;
    o.push_back(env.active(j) ? static_cast<float>((env.position(j).first - xi) / dx) : 0.0f);
    o.push_back(env.active(j) ? static_cast<float>((env.position(j).second - yi) / dy) : 0.0f);
  }
  push_closest_unvisited(env, i, o);
  for (int a = 0; a < 4; ++a) o.push_back(value(xi + kActionDx[a], yi + kActionDy[a]));
  for (int k = 0; k < kHistoryLength; ++k) {
    for (int a = 0; a < 4; ++a) o.push_back(env.history(i)[k] == a ? 1.0f : 0.0f);
  }
  o.push_back(static_cast<float>(env.condition(i)));
  for (int j = 0; j < n; ++j) {
    if (j != i) o.push_back(static_cast<float>(env.condition(j)));
  }
  for (int j = 0; j < n; ++j) {
    if (j != i) o.push_back(env.active(j) ? 1.0f : 0.0f);
  }
  o.push_back(static_cast<float>(env.wind()[0]));
  o.push_back(static_cast<float>(env.wind()[1]));
  return o;
}

// docs/environment.md "Local observation", part by part, from the spec text.
std::vector<float> local_reference(const CoverageEnv& env, int i) {
  const Scenario& s = env.scenario();
  const int w = s.width, h = s.height, n = s.num_uavs;
  const int r = s.view_radius, g = s.coarse_blocks, k = s.neighbours;
  const double dx = std::max(w - 1, 1), dy = std::max(h - 1, 1);
  const auto [xi, yi] = env.position(i);
  const auto v = [&](int x, int y) { return map_value(env, i, x, y); };
  std::vector<float> o;
  // 1. Local view: dy outer (south first), dx inner (west first).
  for (int oy = -r; oy <= r; ++oy) {
    for (int ox = -r; ox <= r; ++ox) o.push_back(v(xi + ox, yi + oy));
  }
  // 2. Coverage map, block (bx, by) at by*G + bx.
  for (int by = 0; by < g; ++by) {
    for (int bx = 0; bx < g; ++bx) {
      int free = 0, zero = 0;
      for (int c = 0; c < w * h; ++c) {
        const int x = c % w, y = c / w;
        if (x * g / w != bx || y * g / h != by || env.obstacle(c)) continue;
        ++free;
        if (env.visits(c) == 0) ++zero;
      }
      o.push_back(free == 0 ? 0.0f : static_cast<float>(static_cast<double>(zero) / free));
    }
  }
  // 3. Own position; 4. closest unvisited free cell (Manhattan, lowest index).
  o.push_back(static_cast<float>(xi / dx));
  o.push_back(static_cast<float>(yi / dy));
  push_closest_unvisited(env, i, o);
  // 5. Nearest other active UAVs by (Manhattan distance, index).
  std::vector<std::pair<int, int>> others;
  for (int j = 0; j < n; ++j) {
    if (j == i || !env.active(j)) continue;
    const auto [xj, yj] = env.position(j);
    others.emplace_back(std::abs(xj - xi) + std::abs(yj - yi), j);
  }
  std::sort(others.begin(), others.end());
  for (int slot = 0; slot < k; ++slot) {
    if (slot >= static_cast<int>(others.size())) {
      for (int e = 0; e < 4; ++e) o.push_back(0.0f);
      continue;
    }
    const int j = others[slot].second;
    o.push_back(static_cast<float>((env.position(j).first - xi) / dx));
    o.push_back(static_cast<float>((env.position(j).second - yi) / dy));
    o.push_back(static_cast<float>(env.condition(j)));
    o.push_back(1.0f);
  }
  // 6. History; 7. own condition.
  for (int slot = 0; slot < kHistoryLength; ++slot) {
    for (int a = 0; a < 4; ++a) o.push_back(env.history(i)[slot] == a ? 1.0f : 0.0f);
  }
  o.push_back(static_cast<float>(env.condition(i)));
  // 8. Swarm: active others / (n-1); their mean condition (conditions are
  // whole hundredths: summed exactly); unvisited free cells / free cells.
  int active_others = 0, hundredths = 0;
  for (int j = 0; j < n; ++j) {
    if (j == i || !env.active(j)) continue;
    ++active_others;
    hundredths += env.condition_hundredths(j);
  }
  o.push_back(n == 1 ? 0.0f : static_cast<float>(static_cast<double>(active_others) / (n - 1)));
  o.push_back(active_others == 0 ? 0.0f : static_cast<float>(hundredths / (100.0 * active_others)));
  int free = 0, zero = 0;
  for (int c = 0; c < w * h; ++c) {
    if (env.obstacle(c)) continue;
    ++free;
    if (env.visits(c) == 0) ++zero;
  }
  o.push_back(static_cast<float>(static_cast<double>(zero) / free));
  // 9. Wind.
  o.push_back(static_cast<float>(env.wind()[0]));
  o.push_back(static_cast<float>(env.wind()[1]));
  return o;
}

std::vector<float> reference_observation(const CoverageEnv& env, int i) {
  return env.scenario().observation == ObservationKind::Local ? local_reference(env, i)
                                                              : paper_reference(env, i);
}

// Returns the number of UAV observations compared.
long compare_over_rollouts(const pb::EnvConfig& config, int episodes) {
  const Scenario s = Scenario::from_config(config);
  CoverageEnv env(s);
  RandomPolicy policy(11);
  std::vector<float> obs(s.num_uavs * s.obs_size());
  std::vector<std::int32_t> actions(s.num_uavs);
  long compared = 0;
  for (int e = 0; e < episodes; ++e) {
    env.reset(static_cast<std::uint64_t>(e), obs.data());
    while (true) {
      for (int i = 0; i < s.num_uavs; ++i) {
        const auto expected = reference_observation(env, i);
        if (static_cast<int>(expected.size()) != s.obs_size()) {
          ADD_FAILURE() << "reference size " << expected.size() << ", obs_size " << s.obs_size();
          return compared;
        }
        for (int k = 0; k < s.obs_size(); ++k) {
          if (obs[i * s.obs_size() + k] != expected[k]) {
            ADD_FAILURE() << "episode " << e << " step " << env.steps() << " uav " << i << " entry "
                          << k << ": " << obs[i * s.obs_size() + k] << " != " << expected[k];
            return compared;
          }
        }
        ++compared;
      }
      if (env.done()) break;
      // Mostly sensible moves (avoid the border) so episodes get long.
      policy.act(env, obs.data(), actions.data());
      for (int i = 0; i < s.num_uavs; ++i) {
        const auto [x, y] = env.position(i);
        for (int tries = 0; tries < 4; ++tries) {
          const int a = (actions[i] + tries) % 4;
          const int nx = x + kActionDx[a], ny = y + kActionDy[a];
          if (nx >= 0 && ny >= 0 && nx < s.width && ny < s.height &&
              !env.obstacle(ny * s.width + nx)) {
            actions[i] = a;
            break;
          }
        }
      }
      env.step(actions.data(), obs.data(), nullptr);
    }
  }
  return compared;
}

TEST(ObservationReference, PaperScenario) {
  EXPECT_GT(compare_over_rollouts(pb::EnvConfig{}, 60), 1000);
}

TEST(ObservationReference, LargeGridFourUavsContinuousWind) {
  pb::EnvConfig c;
  c.set_width(23);
  c.set_height(17);
  c.set_num_uavs(4);
  c.set_num_obstacles(40);
  c.set_max_visits(4);
  c.set_wind(pb::CONTINUOUS);
  EXPECT_GT(compare_over_rollouts(c, 60), 1000);
}

TEST(ObservationReference, LongEpisodesReachTheListScan) {
  // One UAV, many steps: few unvisited cells are left, far apart.
  pb::EnvConfig c;
  c.set_width(15);
  c.set_height(12);
  c.set_num_uavs(1);
  c.set_num_obstacles(20);
  c.set_max_visits(1000);
  c.set_max_steps(1500);
  EXPECT_GT(compare_over_rollouts(c, 3), 1000);
}

TEST(ObservationReference, OneWideGrid) {
  pb::EnvConfig c;
  c.set_width(1);
  c.set_height(9);
  c.set_num_uavs(2);
  c.set_num_obstacles(0);
  EXPECT_GT(compare_over_rollouts(c, 150), 1000);
}

// Both observations at 1, 5, 16 and 64 UAVs on a one-wide grid (sides hold
// one start each there: up to 4 UAVs), 7x9 and 64x64, over many random steps.
struct SwarmCase {
  int width, height, uavs, max_steps, episodes;
  long min_compared;
};

pb::EnvConfig swarm_config(const SwarmCase& k, pb::ObservationKind kind) {
  pb::EnvConfig c;
  c.set_width(k.width);
  c.set_height(k.height);
  c.set_num_uavs(k.uavs);
  c.set_num_obstacles(k.width == 1 ? 0 : k.width * k.height / 12);
  // Random walks end INEFFICIENT soon on a small max_visits: keep them going
  // on the big grid.
  c.set_max_visits(k.width * k.height > 100 ? 60 : 4);
  c.set_max_steps(k.max_steps);
  c.set_observation(kind);
  return c;
}

TEST(ObservationReference, SwarmsOf1To64BothKinds) {
  const SwarmCase cases[] = {
      {1, 20, 1, 0, 60, 500},   {1, 20, 3, 0, 60, 500},   {1, 20, 4, 0, 60, 300},
      {7, 9, 1, 0, 30, 1000},   {7, 9, 5, 0, 30, 1000},   {7, 9, 16, 0, 30, 1000},
      {64, 64, 1, 300, 2, 300}, {64, 64, 5, 100, 2, 500}, {64, 64, 16, 40, 2, 600},
      {64, 64, 64, 12, 1, 500},
  };
  for (const SwarmCase& k : cases) {
    for (const pb::ObservationKind kind : {pb::PAPER, pb::LOCAL}) {
      SCOPED_TRACE(std::to_string(k.width) + "x" + std::to_string(k.height) + ", " +
                   std::to_string(k.uavs) + " UAVs, " + pb::ObservationKind_Name(kind));
      EXPECT_GE(compare_over_rollouts(swarm_config(k, kind), k.episodes), k.min_compared);
    }
  }
}

// LOCAL's sizes at their edges: the smallest view, more blocks than cells
// along a side (blocks without cells), no neighbour slots, and every other
// UAV in a slot.
TEST(ObservationReference, LocalSizesAtTheirEdges) {
  pb::EnvConfig c;
  c.set_observation(pb::LOCAL);
  c.set_width(5);
  c.set_height(12);
  c.set_num_uavs(6);
  c.set_num_obstacles(4);
  c.set_view_radius(1);
  c.set_coarse_blocks(16);
  c.set_neighbours(0);
  EXPECT_GT(compare_over_rollouts(c, 40), 1000);
  c.set_view_radius(15);
  c.set_coarse_blocks(1);
  c.set_neighbours(63);
  c.set_wind(pb::CONTINUOUS);
  EXPECT_GT(compare_over_rollouts(c, 40), 1000);
}

}  // namespace
}  // namespace swarmrl::env
