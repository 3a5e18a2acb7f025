// Reset invariants (docs/environment.md "Reset") over 10,000 seeds.
#include "env/layout.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <set>
#include <vector>

#include "env/coverage_env.h"
#include "tests/common/grid_fill.h"

namespace swarmrl::env {
namespace {

bool on_side(int side, int x, int y, const Scenario& s) {
  switch (side) {
    case kSideN:
      return y == s.height - 1;
    case kSideE:
      return x == s.width - 1;
    case kSideS:
      return y == 0;
    default:
      return x == 0;
  }
}

int connected_free_cells(const CoverageEnv& env) {
  const Scenario& s = env.scenario();
  int first_free = 0;
  while (first_free < s.num_cells() && env.obstacle(first_free)) ++first_free;
  if (first_free == s.num_cells()) return 0;
  return testing::reachable_cells(s.width, s.height, first_free,
                                  [&](int c) { return !env.obstacle(c); });
}

void check_invariants(const Scenario& s, int seeds) {
  CoverageEnv env(s);
  LayoutSampler sampler(s.width, s.height, s.num_uavs, s.num_obstacles);
  std::vector<float> obs(s.num_uavs * s.obs_size());
  std::set<std::pair<int, int>> winds;
  for (int seed = 0; seed < seeds; ++seed) {
    env.reset(static_cast<std::uint64_t>(seed), obs.data());
    int obstacles = 0;
    for (int c = 0; c < s.num_cells(); ++c) obstacles += env.obstacle(c);
    ASSERT_EQ(obstacles, s.num_obstacles) << "seed " << seed;
    ASSERT_EQ(connected_free_cells(env), s.num_cells() - s.num_obstacles) << "seed " << seed;

    // Distinct sides: recover each UAV's side from a fresh sampler drawing the
    // same way as reset does (rules 1-2 use the RNG first).
    Rng rng(static_cast<std::uint64_t>(seed));
    ASSERT_TRUE(sampler.draw(rng, 1000));
    std::set<int> sides;
    std::set<int> starts;
    for (int i = 0; i < s.num_uavs; ++i) {
      const auto [x, y] = env.start(i);
      ASSERT_EQ(env.position(i), env.start(i));
      const int cell = y * s.width + x;
      ASSERT_EQ(cell, sampler.start()[i]);
      ASSERT_TRUE(on_side(sampler.side()[i], x, y, s)) << "seed " << seed;
      sides.insert(sampler.side()[i]);
      starts.insert(cell);
      ASSERT_FALSE(env.obstacle(cell)) << "start on an obstacle, seed " << seed;
      ASSERT_EQ(env.visits(cell), 1);
      ASSERT_TRUE(env.active(i));
      for (int k = 0; k < kHistoryLength; ++k) ASSERT_EQ(env.history(i)[k], -1);
      const double c = env.condition(i);
      ASSERT_GE(c, s.condition_min - 0.005);
      ASSERT_LE(c, s.condition_max + 0.005);
      ASSERT_NEAR(c * 100.0, std::round(c * 100.0), 1e-9) << "not 2 decimals: " << c;
    }
    // Reset rule 2: UAV k on side order[k mod 4]: up to 4 UAVs on distinct
    // sides, more take turns, so a side holds at most ceil(num_uavs/4).
    ASSERT_EQ(static_cast<int>(sides.size()), std::min(s.num_uavs, kSides))
        << "sides not distinct, seed " << seed;
    std::array<int, kSides> per_side{};
    for (int i = 0; i < s.num_uavs; ++i) {
      ASSERT_EQ(sampler.side()[i], sampler.side()[i % kSides]) << "UAV " << i << " seed " << seed;
      ++per_side[sampler.side()[i]];
    }
    for (int side = 0; side < kSides; ++side) {
      ASSERT_LE(per_side[side], (s.num_uavs + kSides - 1) / kSides) << "seed " << seed;
    }
    ASSERT_EQ(static_cast<int>(starts.size()), s.num_uavs) << "starts not distinct";
    int visited = 0;
    for (int c = 0; c < s.num_cells(); ++c) visited += env.visits(c);
    ASSERT_EQ(visited, s.num_uavs);  // only the start cells
    const auto w = env.wind();
    ASSERT_NEAR(std::hypot(w[0], w[1]), 1.0, 1e-12);
    if (s.wind == WindMode::Cardinal) {
      ASSERT_TRUE((std::abs(w[0]) == 1 && w[1] == 0) || (w[0] == 0 && std::abs(w[1]) == 1));
      winds.insert({static_cast<int>(w[0]), static_cast<int>(w[1])});
    }
    ASSERT_EQ(env.steps(), 0);
    ASSERT_FALSE(env.done());
  }
  if (s.wind == WindMode::Cardinal) {
    EXPECT_EQ(winds.size(), 4u);
  }
}

TEST(ResetInvariants, PaperScenario10000Seeds) { check_invariants(Scenario::paper(), 10000); }

TEST(ResetInvariants, FourUavsContinuousWindDenseObstacles) {
  pb::EnvConfig c;
  c.set_num_uavs(4);
  c.set_num_obstacles(12);
  c.set_width(6);
  c.set_height(5);
  c.set_wind(pb::CONTINUOUS);
  c.set_condition_min(0.123);
  c.set_condition_max(0.877);
  check_invariants(Scenario::from_config(c), 3000);
}

TEST(ResetInvariants, NineUavsTakeTheSidesInTurn) {
  pb::EnvConfig c;
  c.set_num_uavs(9);  // sides hold 3, 2, 2, 2
  c.set_num_obstacles(6);
  check_invariants(Scenario::from_config(c), 2000);
  LayoutSampler sampler(10, 10, 9, 6);
  std::set<int> crowded;  // the side holding 3: order[0], so any side
  for (int seed = 0; seed < 200; ++seed) {
    Rng rng(static_cast<std::uint64_t>(seed));
    ASSERT_TRUE(sampler.draw(rng, 100));
    std::array<int, kSides> per_side{};
    for (int i = 0; i < 9; ++i) ++per_side[sampler.side()[i]];
    EXPECT_EQ(per_side[sampler.side()[0]], 3);
    crowded.insert(sampler.side()[0]);
  }
  EXPECT_EQ(crowded.size(), 4u);
}

TEST(ResetInvariants, SixtyFourUavsOn64x64) {
  pb::EnvConfig c;
  c.set_width(64);
  c.set_height(64);
  c.set_num_uavs(64);
  c.set_num_obstacles(300);
  check_invariants(Scenario::from_config(c), 200);
}

// The tightest grid the rule accepts: 16 UAVs, 4 a side, on 4x9 sides
// whose corners N and S may take from E and W.
TEST(ResetInvariants, SidesExactlyLongEnough) {
  pb::EnvConfig c;
  c.set_width(4);
  c.set_height(9);
  c.set_num_uavs(16);
  c.set_num_obstacles(0);
  check_invariants(Scenario::from_config(c), 500);
}

TEST(ResetInvariants, SameSeedSameEpisodeStart) {
  CoverageEnv a(Scenario::paper()), b(Scenario::paper());
  std::vector<float> oa(270), ob(270);
  a.reset(123, oa.data());
  b.reset(7, ob.data());
  b.reset(123, ob.data());
  EXPECT_EQ(oa, ob);
  a.reset(124, oa.data());
  EXPECT_NE(oa, ob);
}

TEST(ResetInvariants, SideOrderIsAPermutationCoveringAllSides) {
  // Every side appears for UAV 0 over many seeds (a random order, not fixed).
  LayoutSampler sampler(10, 10, 2, 3);
  std::set<int> first_sides;
  for (int seed = 0; seed < 200; ++seed) {
    Rng rng(static_cast<std::uint64_t>(seed));
    ASSERT_TRUE(sampler.draw(rng, 100));
    first_sides.insert(sampler.side()[0]);
  }
  EXPECT_EQ(first_sides.size(), 4u);
}

}  // namespace
}  // namespace swarmrl::env
