// The optimised observation writer (incremental map, ring search for the
// closest unvisited cell, tables) against a naive transcription of docs/environment.md
// built only from the env's public state, over random rollouts.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <vector>

#include "env/coverage_env.h"
#include "env/random_policy.h"

namespace swarmrl::env {
namespace {

std::vector<float> reference_observation(const CoverageEnv& env, int i) {
  const Scenario& s = env.scenario();
  const int w = s.width, h = s.height, n = s.num_uavs;
  const double dx = std::max(w - 1, 1), dy = std::max(h - 1, 1);
  const auto [xi, yi] = env.position(i);
  const auto value = [&](int x, int y) -> float {
    if (x < 0 || y < 0 || x >= w || y >= h) return 1.0f;
    const int c = y * w + x;
    if (env.obstacle(c)) return 1.0f;
    for (int j = 0; j < n; ++j) {
      if (j != i && env.active(j) && env.position(j) == std::make_pair(x, y)) return 1.0f;
    }
    return static_cast<float>(static_cast<double>(std::min(env.visits(c), s.max_visits)) / s.max_visits);
  };
  std::vector<float> o;
  for (int c = 0; c < w * h; ++c) o.push_back(value(c % w, c / w));
  o.push_back(static_cast<float>(xi / dx));
  o.push_back(static_cast<float>(yi / dy));
  for (int j = 0; j < n; ++j) {
    if (j == i) continue;
    o.push_back(env.active(j) ? static_cast<float>((env.position(j).first - xi) / dx) : 0.0f);
    o.push_back(env.active(j) ? static_cast<float>((env.position(j).second - yi) / dy) : 0.0f);
  }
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

void compare_over_rollouts(const pb::EnvConfig& config, int episodes) {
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
        ASSERT_EQ(static_cast<int>(expected.size()), s.obs_size());
        for (int k = 0; k < s.obs_size(); ++k) {
          ASSERT_EQ(obs[i * s.obs_size() + k], expected[k])
              << "episode " << e << " step " << env.steps() << " uav " << i << " entry " << k;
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
          if (nx >= 0 && ny >= 0 && nx < s.width && ny < s.height && !env.obstacle(ny * s.width + nx)) {
            actions[i] = a;
            break;
          }
        }
      }
      env.step(actions.data(), obs.data(), nullptr);
    }
  }
  EXPECT_GT(compared, 1000);
}

TEST(ObservationReference, PaperScenario) { compare_over_rollouts(pb::EnvConfig{}, 60); }

TEST(ObservationReference, LargeGridFourUavsContinuousWind) {
  pb::EnvConfig c;
  c.set_width(23);
  c.set_height(17);
  c.set_num_uavs(4);
  c.set_num_obstacles(40);
  c.set_max_visits(4);
  c.set_wind(pb::CONTINUOUS);
  compare_over_rollouts(c, 60);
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
  compare_over_rollouts(c, 3);
}

TEST(ObservationReference, OneWideGrid) {
  pb::EnvConfig c;
  c.set_width(1);
  c.set_height(9);
  c.set_num_uavs(2);
  c.set_num_obstacles(0);
  compare_over_rollouts(c, 150);
}

}  // namespace
}  // namespace swarmrl::env
