// CoverageEnv::field_state / restore_field (env/field_state.h): a UAV of a
// fielded mission restores the published state into its own env and must
// write exactly the observation the mission's env writes.
#include <gtest/gtest.h>

#include <cstring>
#include <stdexcept>
#include <vector>

#include "env/coverage_env.h"
#include "env/random_policy.h"

namespace swarmrl::env {
namespace {

Scenario dynamic_scenario(int num_uavs) {
  Scenario s = Scenario::paper();
  s.num_uavs = num_uavs;
  s.wear_head = 3;
  s.wear_cross = 2;
  s.wear_tail = 1;
  s.wearout_max = 60;
  s.wind_shift_prob = 1.0;
  s.wind_shift_last_step = 5;
  s.wind = WindMode::Continuous;
  return s;
}

// Every step of several random episodes: restored observations equal the
// original bit for bit, for every UAV (inactive ones included).
void expect_restored_observations_equal(const Scenario& s, std::uint64_t seed) {
  CoverageEnv original(s), restored(s);
  RandomPolicy policy(seed);
  const std::size_t size = static_cast<std::size_t>(s.num_uavs) * s.obs_size();
  std::vector<float> obs(size), again(size);
  std::vector<std::int32_t> actions(s.num_uavs);
  FieldState field;
  int steps = 0;
  for (int episode = 0; episode < 5; ++episode) {
    original.reset(seed + episode, obs.data());
    while (true) {
      original.field_state(field);
      restored.restore_field(field);
      restored.write_observations(again.data());
      ASSERT_EQ(0, std::memcmp(obs.data(), again.data(), size * sizeof(float)))
          << "episode " << episode << " step " << original.steps();
      EXPECT_EQ(original.steps(), restored.steps());
      EXPECT_EQ(original.unvisited_cells(), restored.unvisited_cells());
      EXPECT_EQ(original.free_cells(), restored.free_cells());
      if (original.done()) break;
      policy.act(original, obs.data(), actions.data());
      original.step(actions.data(), obs.data(), nullptr);
      ++steps;
    }
  }
  EXPECT_GT(steps, 20);
}

TEST(FieldState, RestoredEnvWritesTheSameObservationsPaper) {
  expect_restored_observations_equal(Scenario::paper(), 11);
}

TEST(FieldState, RestoredEnvWritesTheSameObservationsDynamicFourUavs) {
  expect_restored_observations_equal(dynamic_scenario(4), 23);
}

// A fielded mission of a swarm with LOCAL observations: the coverage map's
// blocks and the swarm summary are rebuilt from the field.
TEST(FieldState, RestoredEnvWritesTheSameObservationsLocalSwarm) {
  pb::EnvConfig c;
  c.set_num_uavs(12);
  c.set_width(20);
  c.set_height(14);
  c.set_num_obstacles(15);
  c.set_observation(pb::LOCAL);
  c.set_neighbours(5);
  expect_restored_observations_equal(Scenario::from_config(c), 31);
}

TEST(FieldState, CarriesObstaclesHistoriesAndConditions) {
  const Scenario s = dynamic_scenario(2);
  CoverageEnv env(s);
  env.reset(3, nullptr);
  const std::int32_t actions[2] = {1, 3};
  env.step(actions, nullptr, nullptr);
  FieldState field;
  env.field_state(field);
  int obstacles = 0;
  for (int c = 0; c < env.num_cells(); ++c) {
    if (env.obstacle(c)) {
      ++obstacles;
      EXPECT_EQ(FieldState::kObstacleCell, field.visits[c]);
    } else {
      EXPECT_EQ(env.visits(c), field.visits[c]);
    }
  }
  EXPECT_EQ(s.num_obstacles, obstacles);
  for (int i = 0; i < 2; ++i) {
    EXPECT_EQ(env.condition_hundredths(i), field.conditions[i]);
    EXPECT_EQ(env.history(i)[0], field.history[i * kHistoryLength]);
  }
  EXPECT_EQ(1, field.steps);
}

TEST(FieldState, RestoreRefusesStatesThatDoNotFitTheScenario) {
  const Scenario s = Scenario::paper();
  CoverageEnv env(s);
  env.reset(1, nullptr);
  FieldState good;
  env.field_state(good);
  CoverageEnv other(s);
  EXPECT_NO_THROW(other.restore_field(good));

  FieldState f = good;
  f.visits.pop_back();
  EXPECT_THROW(other.restore_field(f), std::invalid_argument);
  f = good;
  f.x[0] = s.width;
  EXPECT_THROW(other.restore_field(f), std::invalid_argument);
  f = good;
  f.conditions[1] = 101;
  EXPECT_THROW(other.restore_field(f), std::invalid_argument);
  f = good;
  f.history[0] = 4;
  EXPECT_THROW(other.restore_field(f), std::invalid_argument);
  f = good;
  f.wind = {2.0, 0.0};
  EXPECT_THROW(other.restore_field(f), std::invalid_argument);
  f = good;
  f.visits[0] = -2;
  EXPECT_THROW(other.restore_field(f), std::invalid_argument);
}

}  // namespace
}  // namespace swarmrl::env
