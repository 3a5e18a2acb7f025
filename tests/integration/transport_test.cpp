// The transport contract of transport.h against every vendor built in, over
// real DDS on this host: QoS of each topic, partitions, large samples over
// shared memory and over UDPv4 alone, back-pressure, lost liveliness.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <ostream>
#include <thread>

#include "dds_test_util.h"
#include "transport.h"

namespace swarmrl {
namespace {

using namespace std::chrono_literals;
using testing::test_options;
using transport::make_transport;

class TransportTest : public ::testing::TestWithParam<std::string> {};

transport::PolicyWeights weights(std::uint64_t version, std::size_t count, const std::string& run) {
  transport::PolicyWeights w;
  w.run_id = run;
  w.config_hash = 42;
  w.policy_version = version;
  w.iteration = version;
  w.params.resize(count);
  for (std::size_t i = 0; i < count; ++i) w.params[i] = static_cast<float>(i % 1000) * 0.5f + version;
  return w;
}

TEST_P(TransportTest, LateWeightsReaderGetsOnlyTheLatest) {
  auto options = test_options(GetParam(), 100, "late_weights");
  auto learner = make_transport(options);
  auto writer = learner->make_weights_writer();
  ASSERT_TRUE(writer->write(weights(1, 10, options.partition)));
  ASSERT_TRUE(writer->write(weights(2, 10, options.partition)));

  auto actor = make_transport(options);
  auto reader = actor->make_weights_reader();
  transport::PolicyWeights got;
  ASSERT_TRUE(reader->take(got, 5s));
  EXPECT_EQ(got.policy_version, 2u);
  EXPECT_EQ(got.run_id, options.partition);
  EXPECT_EQ(got.params, weights(2, 10, options.partition).params);
  EXPECT_FALSE(reader->take(got, 300ms));
}

TEST_P(TransportTest, PartitionsOfTwoRunsDoNotMix) {
  auto a = test_options(GetParam(), 104, "run_a");
  auto b = a;
  b.partition = testing::test_partition("run_b");
  auto ta = make_transport(a);
  auto tb = make_transport(b);
  auto reader_a = ta->make_progress_reader();
  auto reader_b = tb->make_progress_reader();
  auto writer_a = ta->make_progress_writer();
  ASSERT_TRUE(writer_a->wait_for_matched(1, 5s));
  transport::TrainingProgress p;
  p.run_id = a.partition;
  p.iteration = 7;
  ASSERT_TRUE(writer_a->write(p));
  transport::TrainingProgress got;
  ASSERT_TRUE(reader_a->take(got, 5s));
  EXPECT_EQ(got.iteration, 7u);
  EXPECT_FALSE(reader_b->take(got, 500ms));
  EXPECT_EQ(writer_a->matched(), 1);
}

TEST_P(TransportTest, TrajectoryFragmentRoundTripsEveryField) {
  auto options = test_options(GetParam(), 108, "fragment");
  auto t = make_transport(options);
  auto reader = t->make_trajectory_reader();
  auto writer = t->make_trajectory_writer();
  ASSERT_TRUE(writer->wait_for_matched(1, 5s));
  transport::TrajectoryFragment f;
  f.run_id = options.partition;
  f.config_hash = 0xdeadbeefcafeULL;
  f.policy_version = 3;
  f.actor_id = 5;
  f.fragment_seq = 11;
  f.obs_size = 3;
  f.num_actions = 2;
  f.env_steps = 4;
  f.obs = {1, 2, 3, 4, 5, 6};
  f.actions = {0, 1};
  f.rewards = {0.5f, -1};
  f.logp = {-0.1f, -0.2f};
  f.logits = {1, 2, 3, 4};
  f.values = {0.25f, 0.75f};
  f.terminated = {0, 1};
  f.truncated = {1, 0};
  f.bootstrap_values = {0.3f, 0};
  f.episode_returns = {12.5};
  f.episode_lengths = {40};
  f.episode_complete = {1};
  f.episode_coverage = {0.9};
  ASSERT_TRUE(writer->write(f));
  transport::TrajectoryFragment g;
  ASSERT_TRUE(reader->take(g, 5s));
  EXPECT_EQ(g.run_id, f.run_id);
  EXPECT_EQ(g.config_hash, f.config_hash);
  EXPECT_EQ(g.policy_version, f.policy_version);
  EXPECT_EQ(g.actor_id, f.actor_id);
  EXPECT_EQ(g.fragment_seq, f.fragment_seq);
  EXPECT_EQ(g.obs_size, f.obs_size);
  EXPECT_EQ(g.num_actions, f.num_actions);
  EXPECT_EQ(g.env_steps, f.env_steps);
  EXPECT_EQ(g.obs, f.obs);
  EXPECT_EQ(g.actions, f.actions);
  EXPECT_EQ(g.rewards, f.rewards);
  EXPECT_EQ(g.logp, f.logp);
  EXPECT_EQ(g.logits, f.logits);
  EXPECT_EQ(g.values, f.values);
  EXPECT_EQ(g.terminated, f.terminated);
  EXPECT_EQ(g.truncated, f.truncated);
  EXPECT_EQ(g.bootstrap_values, f.bootstrap_values);
  EXPECT_EQ(g.episode_returns, f.episode_returns);
  EXPECT_EQ(g.episode_lengths, f.episode_lengths);
  EXPECT_EQ(g.episode_complete, f.episode_complete);
  EXPECT_EQ(g.episode_coverage, f.episode_coverage);
}

TEST_P(TransportTest, TrajectoryWriterBlocksWhenTheLearnerStopsTaking) {
  auto options = test_options(GetParam(), 112, "backpressure");
  options.trajectory_history_depth = 2;
  options.max_blocking = 50ms;
  auto learner = make_transport(options);
  auto reader = learner->make_trajectory_reader();  // never takes
  auto actor = make_transport(options);
  auto writer = actor->make_trajectory_writer();
  ASSERT_TRUE(writer->wait_for_matched(1, 5s));
  transport::TrajectoryFragment f;
  f.run_id = options.partition;
  f.obs.assign(1000, 1.0f);
  int accepted = 0;
  bool refused = false;
  for (int i = 0; i < 500 && !refused; ++i) {
    f.fragment_seq = static_cast<std::uint64_t>(i);
    if (writer->write(f)) {
      ++accepted;
    } else {
      refused = true;
    }
  }
  EXPECT_TRUE(refused) << "accepted " << accepted << " fragments without back-pressure";
  EXPECT_LT(accepted, 200);
  // The learner then drains what it holds, oldest first.
  transport::TrajectoryFragment g;
  ASSERT_TRUE(reader->take(g, 2s));
  EXPECT_EQ(g.fragment_seq, 0u);
}

TEST_P(TransportTest, ActorStatusReportsLostLivelinessOnce) {
  auto options = test_options(GetParam(), 116, "liveliness");
  auto learner = make_transport(options);
  auto reader = learner->make_actor_status_reader();
  {
    auto actor = make_transport(options);
    auto writer = actor->make_actor_status_writer();
    ASSERT_TRUE(writer->wait_for_matched(1, 5s));
    transport::ActorStatus s;
    s.actor_id = 3;
    s.run_id = options.partition;
    s.state = transport::ActorState::running;
    ASSERT_TRUE(writer->write(s));
    transport::ActorStatus got;
    ASSERT_TRUE(reader->take(got, 5s));
    EXPECT_EQ(got.actor_id, 3);
    EXPECT_EQ(got.state, transport::ActorState::running);
    EXPECT_TRUE(reader->take_lost_actors().empty());
  }  // the actor's participant goes away
  std::vector<std::int32_t> lost;
  const auto deadline = std::chrono::steady_clock::now() + 10s;
  while (lost.empty() && std::chrono::steady_clock::now() < deadline) {
    transport::ActorStatus ignored;
    reader->take(ignored, 50ms);
    lost = reader->take_lost_actors();
  }
  ASSERT_EQ(lost, std::vector<std::int32_t>{3});
  std::this_thread::sleep_for(200ms);
  EXPECT_TRUE(reader->take_lost_actors().empty());
}

TEST_P(TransportTest, LateMonitorGetsTheLast100ProgressRows) {
  auto options = test_options(GetParam(), 120, "progress");
  auto learner = make_transport(options);
  auto writer = learner->make_progress_writer();
  for (std::uint64_t i = 1; i <= 120; ++i) {
    transport::TrainingProgress p;
    p.run_id = options.partition;
    p.iteration = i;
    ASSERT_TRUE(writer->write(p));
  }
  auto monitor = make_transport(options);
  auto reader = monitor->make_progress_reader();
  std::vector<std::uint64_t> iterations;
  transport::TrainingProgress got;
  while (reader->take(got, 1s)) iterations.push_back(got.iteration);
  ASSERT_EQ(iterations.size(), 100u);
  EXPECT_EQ(iterations.front(), 21u);
  EXPECT_EQ(iterations.back(), 120u);
}

TEST_P(TransportTest, LateControlReaderGetsTheLastCommand) {
  auto options = test_options(GetParam(), 124, "control");
  auto cli = make_transport(options);
  auto writer = cli->make_control_writer();
  transport::Control c;
  c.run_id = options.partition;
  c.seq = 1;
  c.command = transport::ControlCommand::stop;
  ASSERT_TRUE(writer->write(c));
  auto actor = make_transport(options);
  auto reader = actor->make_control_reader();
  transport::Control got;
  ASSERT_TRUE(reader->take(got, 5s));
  EXPECT_EQ(got.command, transport::ControlCommand::stop);
  EXPECT_EQ(got.seq, 1u);
}

INSTANTIATE_TEST_SUITE_P(Vendors, TransportTest, ::testing::ValuesIn(testing::vendors()),
                         [](const auto& info) { return info.param; });

// Weights of the default network (~0.8 MB) and of a [1024, 1024] one (~8 MB)
// over shared memory alone and over UDPv4 alone.
struct LargeCase {
  std::string vendor;
  bool shm;
  std::size_t floats;
  friend void PrintTo(const LargeCase& c, std::ostream* os) {
    *os << c.vendor << (c.shm ? " shm " : " udp ") << c.floats * 4 << " bytes";
  }
};

class LargeWeightsTest : public ::testing::TestWithParam<LargeCase> {};

TEST_P(LargeWeightsTest, ArriveIntactAndReliably) {
  const auto& c = GetParam();
  const int base = 128 + (c.shm ? 0 : 4) + (c.floats > 1000000 ? 8 : 0);
  auto options = test_options(c.vendor, base, "large");
  options.shared_memory = c.shm;
  options.udp = !c.shm;
  auto learner = make_transport(options);
  auto actor = make_transport(options);
  auto reader = actor->make_weights_reader();
  auto writer = learner->make_weights_writer();
  ASSERT_TRUE(writer->wait_for_matched(1, 5s));
  for (std::uint64_t v = 1; v <= 3; ++v) {
    const auto w = weights(v, c.floats, options.partition);
    ASSERT_TRUE(writer->write(w));
    transport::PolicyWeights got;
    ASSERT_TRUE(reader->take(got, 10s)) << "version " << v << " not delivered";
    EXPECT_EQ(got.policy_version, v);
    ASSERT_EQ(got.params.size(), c.floats);
    EXPECT_EQ(got.params, w.params);
  }
}

std::vector<LargeCase> large_cases() {
  std::vector<LargeCase> cases;
  for (const auto& v : testing::vendors()) {
    for (bool shm : {true, false}) {
      cases.push_back({v, shm, 200'000});     // 0.8 MB
      cases.push_back({v, shm, 2'100'000});   // 8.4 MB
    }
  }
  return cases;
}

INSTANTIATE_TEST_SUITE_P(Vendors, LargeWeightsTest, ::testing::ValuesIn(large_cases()),
                         [](const auto& info) {
                           return info.param.vendor + (info.param.shm ? "_shm_" : "_udp_") +
                                  (info.param.floats > 1000000 ? "8MB" : "800kB");
                         });

}  // namespace
}  // namespace swarmrl
