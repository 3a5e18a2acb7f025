#include "runtime/training/fragment_codec.h"

#include <gtest/gtest.h>

#include <cmath>

#include "env/scenario.h"
#include "tests/common/fragment_builder.h"

namespace swarmrl::process {
namespace {

const RunIdentity kRun{"run", 99};
constexpr std::uint64_t kLearner = 0x1EA7;

// The message an actor following kLearner sends.
transport::TrajectoryFragment message_of(const learner::TrajectoryFragment& f) {
  auto m = to_message(f, kRun);
  m.learner_id = kLearner;
  return m;
}

// Two transitions of 3 observations and 4 actions, the last truncated.
learner::TrajectoryFragment sample() {
  return testing::learner_fragment(
      {.policy_version = 4, .actor_id = 2, .sequence = 6, .obs_size = 3, .num_actions = 4}, 2,
      {{12.5, 30, true, 0.95, 1, 20, 15, 30, 6}});
}

TEST(FragmentCodecTest, RoundTripsThroughTheMessage) {
  const auto f = sample();
  auto m = to_message(f, kRun);
  EXPECT_EQ(m.run_id, "run");
  EXPECT_EQ(m.config_hash, 99u);
  const auto g = to_learner(std::move(m));
  EXPECT_EQ(g.policy_version, f.policy_version);
  EXPECT_EQ(g.actor_id, f.actor_id);
  EXPECT_EQ(g.sequence, f.sequence);
  EXPECT_EQ(g.obs, f.obs);
  EXPECT_EQ(g.actions, f.actions);
  EXPECT_EQ(g.logits, f.logits);
  EXPECT_EQ(g.truncated, f.truncated);
  EXPECT_EQ(g.bootstrap_values, f.bootstrap_values);
  ASSERT_EQ(g.episodes.size(), 1u);
  EXPECT_EQ(g.episodes[0].length, 30);
  EXPECT_TRUE(g.episodes[0].complete);
  EXPECT_DOUBLE_EQ(g.episodes[0].coverage, 0.95);
  EXPECT_EQ(g.episodes[0].crashed_uavs, 1);
  EXPECT_EQ(g.episodes[0].moves_bad, 20);
  EXPECT_EQ(g.episodes[0].cross_bad, 15);
  EXPECT_EQ(g.episodes[0].moves_good, 30);
  EXPECT_EQ(g.episodes[0].cross_good, 6);
}

TEST(FragmentCodecTest, ValidatorAcceptsAGoodFragment) {
  const FragmentValidator v(kRun, kLearner, 3, 4);
  EXPECT_EQ(v.check(message_of(sample())), FragmentFault::none);
}

TEST(FragmentCodecTest, ValidatorNamesEachFault) {
  const FragmentValidator v(kRun, kLearner, 3, 4);
  // Each case breaks one thing of a good fragment and names the fault.
  struct Case {
    const char* what;
    void (*breaks)(transport::TrajectoryFragment&);
    FragmentFault fault;
  };
  using M = transport::TrajectoryFragment;
  const Case cases[] = {
      {"foreign", [](M& m) { m.run_id = "other"; }, FragmentFault::foreign_run},
      {"hash", [](M& m) { m.config_hash = 1; }, FragmentFault::config_hash},
      {"second_learner", [](M& m) { m.learner_id = kLearner + 1; }, FragmentFault::other_learner},
      {"no_learner: sampled before any weights: never sent by an actor",
       [](M& m) { m.learner_id = 0; }, FragmentFault::other_learner},
      {"obs", [](M& m) { m.obs.pop_back(); }, FragmentFault::bad_shape},
      {"action", [](M& m) { m.actions[0] = 4; }, FragmentFault::bad_shape},
      {"negative", [](M& m) { m.actions[1] = -1; }, FragmentFault::bad_shape},
      {"open_end", [](M& m) { m.truncated.back() = 0; }, FragmentFault::bad_shape},
      {"crashes: one count per finished episode", [](M& m) { m.episode_crashed_uavs.push_back(0); },
       FragmentFault::bad_shape},
      {"too_many: a mission has at most kMaxUavs",
       [](M& m) { m.episode_crashed_uavs[0] = env::kMaxUavs + 1; }, FragmentFault::bad_shape},
      {"moves: one count of moves per finished episode",
       [](M& m) { m.episode_moves_good.push_back(0); }, FragmentFault::bad_shape},
      {"more_cross: more crosswind moves than moves", [](M& m) { m.episode_cross_bad[0] = 21; },
       FragmentFault::bad_shape},
      {"negative_cross", [](M& m) { m.episode_cross_good[0] = -1; }, FragmentFault::bad_shape},
      {"empty", [](M& m) { m.actions.clear(); }, FragmentFault::bad_shape},
      {"nan", [](M& m) { m.values[0] = std::nanf(""); }, FragmentFault::non_finite},
      {"inf", [](M& m) { m.obs[1] = INFINITY; }, FragmentFault::non_finite},
      {"reward", [](M& m) { m.rewards[1] = -INFINITY; }, FragmentFault::non_finite},
      {"logp", [](M& m) { m.logp[0] = std::nanf(""); }, FragmentFault::non_finite},
  };
  for (const Case& c : cases) {
    auto m = message_of(sample());
    c.breaks(m);
    EXPECT_EQ(v.check(m), c.fault) << c.what;
  }
}

TEST(FragmentCodecTest, DropCountsAddUp) {
  DropCounts d;
  d.count(FragmentFault::foreign_run);
  d.count(FragmentFault::non_finite);
  d.count(FragmentFault::none);
  d.count(FragmentFault::other_learner);
  ++d.stale;
  EXPECT_EQ(d.foreign_run, 1u);
  EXPECT_EQ(d.non_finite, 1u);
  EXPECT_EQ(d.other_learner, 1u);
  EXPECT_EQ(d.total(), 4u);
  learner::TransportMetrics t;
  d.report(t);
  EXPECT_EQ(t.dropped.foreign_run, 1u);
  EXPECT_EQ(t.dropped.non_finite, 1u);
  EXPECT_EQ(t.dropped.other_learner, 1u);
  EXPECT_EQ(t.dropped.stale, 1u);
  EXPECT_EQ(t.dropped.config_hash + t.dropped.bad_shape, 0u);
}

TEST(FragmentCodecTest, WeightsChecksumSeesEveryBit) {
  std::vector<float> w{1.f, 2.f, 3.f};
  const auto a = weights_checksum(w);
  EXPECT_EQ(a, weights_checksum(w));
  w[2] = std::nextafter(3.f, 4.f);
  EXPECT_NE(a, weights_checksum(w));
}

}  // namespace
}  // namespace swarmrl::process
