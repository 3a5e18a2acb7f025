// Mixed-vendor interop at the transport level: a writer of one vendor and a
// reader of another in one process, on their own domain id and partition,
// for every topic type (incl. 0.8 MB and 8 MB weights), TRANSIENT_LOCAL late
// joiners, partition isolation, lost actors and a stream of fragments.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <cstdint>
#include <string>
#include <thread>
#include <vector>

#include "transport.h"

namespace swarmrl::transport {
namespace {

using namespace std::chrono_literals;

struct Pair {
  const char* writer;
  const char* reader;
};

const Pair kPairs[] = {{"fastdds", "cyclonedds"}, {"cyclonedds", "fastdds"}, {"cyclonedds", "cyclonedds"}};
constexpr int kSlotsPerPair = 7;

std::string pair_name(const testing::TestParamInfo<int>& info) {
  const Pair& p = kPairs[info.param];
  return std::string(p.writer) + "_to_" + p.reader;
}

class VendorInterop : public testing::TestWithParam<int> {
 protected:
  // Domain 200 + pair * 7 + slot: every test of every pair on its own domain.
  TransportOptions options(const char* vendor, int slot, const std::string& partition = "") const {
    TransportOptions o;
    o.vendor = vendor;
    o.domain = 200 + GetParam() * kSlotsPerPair + slot;
    o.partition = partition.empty() ? "interop_" + std::to_string(o.domain) : partition;
    o.participant_name = std::string("interop_") + vendor;
    o.liveliness_lease_s = 2.0;
    return o;
  }
  std::unique_ptr<Transport> writer_side(int slot) { return make_transport(options(kPairs[GetParam()].writer, slot)); }
  std::unique_ptr<Transport> reader_side(int slot) { return make_transport(options(kPairs[GetParam()].reader, slot)); }
};

// Volatile topics (trajectories, actor_status): a Cyclone reader takes a
// Fast DDS writer's data only once it has discovered that writer itself, and
// starts the stream at the first HEARTBEAT it gets from it (README,
// "Mixed-vendor swarms"). The writer matching first is not enough: volatile
// data is written once both ends matched and a moment passed, as the actors
// do (they write after the weights arrived).
void settle_volatile() { std::this_thread::sleep_for(100ms); }

PolicyWeights weights(std::size_t count, std::uint64_t version) {
  PolicyWeights w;
  w.run_id = "interop-run";
  w.config_hash = 0xC0FFEE0123456789ULL;
  w.policy_version = version;
  w.iteration = version + 1;
  w.params.resize(count);
  for (std::size_t i = 0; i < count; ++i) w.params[i] = static_cast<float>(std::sin(0.001 * double(i)) * double(version + 1));
  w.checksum = count * 31 + version;
  return w;
}

void expect_same(const PolicyWeights& a, const PolicyWeights& b) {
  EXPECT_EQ(a.run_id, b.run_id);
  EXPECT_EQ(a.config_hash, b.config_hash);
  EXPECT_EQ(a.policy_version, b.policy_version);
  EXPECT_EQ(a.checksum, b.checksum);
  EXPECT_EQ(a.iteration, b.iteration);
  ASSERT_EQ(a.params.size(), b.params.size());
  EXPECT_TRUE(a.params == b.params) << "params differ";
}

TrajectoryFragment fragment(std::uint64_t seq, int transitions) {
  TrajectoryFragment f;
  f.run_id = "interop-run";
  f.config_hash = 42;
  f.policy_version = 7;
  f.actor_id = 3;
  f.fragment_seq = seq;
  f.obs_size = 5;
  f.num_actions = 4;
  f.env_steps = static_cast<std::uint64_t>(transitions) * 2;
  for (int t = 0; t < transitions; ++t) {
    for (int k = 0; k < f.obs_size; ++k) f.obs.push_back(float(t) + 0.1f * float(k));
    f.actions.push_back(t % 4);
    f.rewards.push_back(-1.5f * float(t));
    f.logp.push_back(-0.25f * float(t));
    for (int k = 0; k < f.num_actions; ++k) f.logits.push_back(float(k) - float(t));
    f.values.push_back(0.5f * float(t));
    f.terminated.push_back(static_cast<std::uint8_t>(t % 7 == 6));
    f.truncated.push_back(static_cast<std::uint8_t>(t % 11 == 10));
    f.bootstrap_values.push_back(t % 11 == 10 ? 2.0f : 0.0f);
  }
  f.episode_returns = {12.5, -99.0};
  f.episode_lengths = {17, 200};
  f.episode_complete = {1, 0};
  f.episode_coverage = {1.0, 0.375};
  return f;
}

void expect_same(const TrajectoryFragment& a, const TrajectoryFragment& b) {
  EXPECT_EQ(a.run_id, b.run_id);
  EXPECT_EQ(a.config_hash, b.config_hash);
  EXPECT_EQ(a.policy_version, b.policy_version);
  EXPECT_EQ(a.actor_id, b.actor_id);
  EXPECT_EQ(a.fragment_seq, b.fragment_seq);
  EXPECT_EQ(a.obs_size, b.obs_size);
  EXPECT_EQ(a.num_actions, b.num_actions);
  EXPECT_EQ(a.env_steps, b.env_steps);
  EXPECT_EQ(a.obs, b.obs);
  EXPECT_EQ(a.actions, b.actions);
  EXPECT_EQ(a.rewards, b.rewards);
  EXPECT_EQ(a.logp, b.logp);
  EXPECT_EQ(a.logits, b.logits);
  EXPECT_EQ(a.values, b.values);
  EXPECT_EQ(a.terminated, b.terminated);
  EXPECT_EQ(a.truncated, b.truncated);
  EXPECT_EQ(a.bootstrap_values, b.bootstrap_values);
  EXPECT_EQ(a.episode_returns, b.episode_returns);
  EXPECT_EQ(a.episode_lengths, b.episode_lengths);
  EXPECT_EQ(a.episode_complete, b.episode_complete);
  EXPECT_EQ(a.episode_coverage, b.episode_coverage);
}

ActorStatus status(std::int32_t actor) {
  ActorStatus s;
  s.actor_id = actor;
  s.run_id = "interop-run";
  s.config_hash = 42;
  s.policy_version = 9;
  s.steps_total = 123456789012ULL;
  s.steps_per_s = 4321.5;
  s.policy_lag = 1;
  s.num_envs = 8;
  s.pid = 31337;
  s.hostname = "uav-host-" + std::to_string(actor);
  s.state = ActorState::running;
  return s;
}

TrainingProgress progress(std::uint64_t iteration) {
  TrainingProgress p;
  p.run_id = "interop-run";
  p.config_hash = 42;
  p.policy_version = iteration;
  p.iteration = iteration;
  p.timesteps_total = iteration * 4000;
  p.episode_reward_mean = -12.25;
  p.episode_len_mean = 88.5;
  p.coverage_mean = 0.875;
  p.steps_per_s = 15000.0;
  p.transport_wait_share = 0.125;
  p.alive_actors = 2;
  p.dropped_total = 5;
  p.version_diff_min = 0;
  p.version_diff_avg = 0.5;
  p.version_diff_max = 1;
  p.state = LearnerState::training;
  return p;
}

TEST_P(VendorInterop, EveryTopicTypeArrivesIntact) {
  auto a = writer_side(0);
  auto b = reader_side(0);
  auto ww = a->make_weights_writer();
  auto tw = a->make_trajectory_writer();
  auto sw = a->make_actor_status_writer();
  auto pw = a->make_progress_writer();
  auto cw = a->make_control_writer();
  auto wr = b->make_weights_reader();
  auto tr = b->make_trajectory_reader();
  auto sr = b->make_actor_status_reader();
  auto pr = b->make_progress_reader();
  auto cr = b->make_control_reader();
  ASSERT_TRUE(ww->wait_for_matched(1, 15s));
  ASSERT_TRUE(tw->wait_for_matched(1, 15s));
  ASSERT_TRUE(sw->wait_for_matched(1, 15s));
  ASSERT_TRUE(pw->wait_for_matched(1, 15s));
  ASSERT_TRUE(cw->wait_for_matched(1, 15s));
  ASSERT_TRUE(tr->wait_for_matched(1, 15s));
  ASSERT_TRUE(sr->wait_for_matched(1, 15s));
  settle_volatile();
  EXPECT_EQ(wr->matched(), 1);

  const PolicyWeights w = weights(1000, 3);
  ASSERT_TRUE(ww->write(w));
  PolicyWeights w_in;
  ASSERT_TRUE(wr->take(w_in, 10s));
  expect_same(w, w_in);

  const TrajectoryFragment f = fragment(11, 64);
  ASSERT_TRUE(tw->write(f));
  TrajectoryFragment f_in;
  ASSERT_TRUE(tr->take(f_in, 10s));
  expect_same(f, f_in);

  const ActorStatus s = status(5);
  ASSERT_TRUE(sw->write(s));
  ActorStatus s_in;
  ASSERT_TRUE(sr->take(s_in, 10s));
  EXPECT_EQ(s_in.actor_id, 5);
  EXPECT_EQ(s_in.run_id, s.run_id);
  EXPECT_EQ(s_in.config_hash, s.config_hash);
  EXPECT_EQ(s_in.policy_version, s.policy_version);
  EXPECT_EQ(s_in.steps_total, s.steps_total);
  EXPECT_EQ(s_in.steps_per_s, s.steps_per_s);
  EXPECT_EQ(s_in.policy_lag, s.policy_lag);
  EXPECT_EQ(s_in.num_envs, s.num_envs);
  EXPECT_EQ(s_in.pid, s.pid);
  EXPECT_EQ(s_in.hostname, s.hostname);
  EXPECT_EQ(s_in.state, ActorState::running);

  const TrainingProgress p = progress(4);
  ASSERT_TRUE(pw->write(p));
  TrainingProgress p_in;
  ASSERT_TRUE(pr->take(p_in, 10s));
  EXPECT_EQ(p_in.run_id, p.run_id);
  EXPECT_EQ(p_in.iteration, 4u);
  EXPECT_EQ(p_in.timesteps_total, p.timesteps_total);
  EXPECT_EQ(p_in.episode_reward_mean, p.episode_reward_mean);
  EXPECT_EQ(p_in.episode_len_mean, p.episode_len_mean);
  EXPECT_EQ(p_in.coverage_mean, p.coverage_mean);
  EXPECT_EQ(p_in.steps_per_s, p.steps_per_s);
  EXPECT_EQ(p_in.transport_wait_share, p.transport_wait_share);
  EXPECT_EQ(p_in.alive_actors, p.alive_actors);
  EXPECT_EQ(p_in.dropped_total, p.dropped_total);
  EXPECT_EQ(p_in.version_diff_min, p.version_diff_min);
  EXPECT_EQ(p_in.version_diff_avg, p.version_diff_avg);
  EXPECT_EQ(p_in.version_diff_max, p.version_diff_max);
  EXPECT_EQ(p_in.state, LearnerState::training);

  Control c;
  c.run_id = "interop-run";
  c.config_hash = 42;
  c.policy_version = 4;
  c.seq = 77;
  c.command = ControlCommand::stop;
  ASSERT_TRUE(cw->write(c));
  Control c_in;
  ASSERT_TRUE(cr->take(c_in, 10s));
  EXPECT_EQ(c_in.run_id, c.run_id);
  EXPECT_EQ(c_in.seq, 77u);
  EXPECT_EQ(c_in.command, ControlCommand::stop);
}

// 0.8 MB: the default network's weights; 8 MB: a [1024, 1024] network's.
void large_weights(std::unique_ptr<Transport> a, std::unique_ptr<Transport> b, std::size_t floats) {
  auto writer = a->make_weights_writer();
  auto reader = b->make_weights_reader();
  ASSERT_TRUE(writer->wait_for_matched(1, 15s));
  for (std::uint64_t version = 1; version <= 3; ++version) {
    const PolicyWeights w = weights(floats, version);
    ASSERT_TRUE(writer->write(w)) << "version " << version;
    PolicyWeights in;
    ASSERT_TRUE(reader->take(in, 20s)) << "version " << version;
    expect_same(w, in);
  }
}

TEST_P(VendorInterop, Weights800KB) { large_weights(writer_side(1), reader_side(1), 200'000); }

TEST_P(VendorInterop, Weights8MB) { large_weights(writer_side(2), reader_side(2), 2'000'000); }

TEST_P(VendorInterop, LateJoinerGetsTransientLocalHistory) {
  auto a = writer_side(3);
  auto ww = a->make_weights_writer();
  auto pw = a->make_progress_writer();
  auto cw = a->make_control_writer();
  for (std::uint64_t v = 1; v <= 3; ++v) {
    ASSERT_TRUE(ww->write(weights(50'000, v)));
    ASSERT_TRUE(pw->write(progress(v)));
  }
  Control c;
  c.run_id = "interop-run";
  c.seq = 1;
  ASSERT_TRUE(cw->write(c));

  auto b = reader_side(3);  // joins after everything was written
  auto wr = b->make_weights_reader();
  auto pr = b->make_progress_reader();
  auto cr = b->make_control_reader();
  PolicyWeights w;
  ASSERT_TRUE(wr->take(w, 15s));
  EXPECT_EQ(w.policy_version, 3u) << "KEEP_LAST 1: only the latest weights";
  expect_same(weights(50'000, 3), w);
  EXPECT_FALSE(wr->take(w, 300ms));
  // progress keeps KEEP_LAST 100: all three iterations, in order.
  for (std::uint64_t v = 1; v <= 3; ++v) {
    TrainingProgress p;
    ASSERT_TRUE(pr->take(p, 10s)) << "iteration " << v;
    EXPECT_EQ(p.iteration, v);
  }
  Control c_in;
  ASSERT_TRUE(cr->take(c_in, 10s));
  EXPECT_EQ(c_in.seq, 1u);
}

TEST_P(VendorInterop, PartitionsDoNotMix) {
  const Pair& pair = kPairs[GetParam()];
  auto a = make_transport(options(pair.writer, 4, "run-a"));
  auto b = make_transport(options(pair.reader, 4, "run-b"));
  auto b_same = make_transport(options(pair.reader, 4, "run-a"));
  auto writer = a->make_weights_writer();
  auto foreign = b->make_weights_reader();
  auto own = b_same->make_weights_reader();
  ASSERT_TRUE(own->wait_for_matched(1, 15s));
  ASSERT_TRUE(writer->write(weights(100, 1)));
  PolicyWeights in;
  ASSERT_TRUE(own->take(in, 10s));
  EXPECT_EQ(in.policy_version, 1u);
  EXPECT_EQ(foreign->matched(), 0);
  EXPECT_FALSE(foreign->take(in, 500ms)) << "a reader of another run's partition got weights";
}

TEST_P(VendorInterop, DeletedStatusWriterIsReportedLost) {
  auto a = writer_side(5);
  auto b = reader_side(5);
  auto reader = b->make_actor_status_reader();
  {
    auto writer = a->make_actor_status_writer();
    ASSERT_TRUE(writer->wait_for_matched(1, 15s));
    ASSERT_TRUE(reader->wait_for_matched(1, 15s));
    settle_volatile();
    ASSERT_TRUE(writer->write(status(2)));
    ActorStatus in;
    ASSERT_TRUE(reader->take(in, 10s));
    EXPECT_EQ(in.actor_id, 2);
    EXPECT_TRUE(reader->take_lost_actors().empty());
  }  // the actor's writer goes away
  std::vector<std::int32_t> lost;
  const auto deadline = std::chrono::steady_clock::now() + 15s;
  while (lost.empty() && std::chrono::steady_clock::now() < deadline) {
    ActorStatus ignored;
    (void)reader->take(ignored, 50ms);
    lost = reader->take_lost_actors();
  }
  ASSERT_EQ(lost.size(), 1u);
  EXPECT_EQ(lost[0], 2);
  EXPECT_TRUE(reader->take_lost_actors().empty()) << "each loss is reported once";
}

TEST_P(VendorInterop, FragmentStreamArrivesInOrderWithoutLoss) {
  auto a = writer_side(6);
  auto b = reader_side(6);
  auto writer = a->make_trajectory_writer();
  auto reader = b->make_trajectory_reader();
  ASSERT_TRUE(writer->wait_for_matched(1, 15s));
  ASSERT_TRUE(reader->wait_for_matched(1, 15s));
  settle_volatile();
  constexpr int kFragments = 60;
  int received = 0;
  std::uint64_t next = 0;
  TrajectoryFragment in;
  for (int i = 0; i < kFragments; ++i) {
    const TrajectoryFragment f = fragment(static_cast<std::uint64_t>(i), 2000);  // ~100 KB
    // Back-pressure may refuse a write for max_blocking: drain and retry.
    int attempts = 0;
    while (!writer->write(f)) {
      ASSERT_LT(++attempts, 100) << "fragment " << i << " never accepted";
      while (reader->take(in, 10ms)) {
        EXPECT_EQ(in.fragment_seq, next++);
        ++received;
      }
    }
    while (reader->take(in, 0ms)) {
      EXPECT_EQ(in.fragment_seq, next++);
      ++received;
    }
  }
  while (received < kFragments && reader->take(in, 10s)) {
    EXPECT_EQ(in.fragment_seq, next++);
    ++received;
  }
  EXPECT_EQ(received, kFragments);
  expect_same(fragment(kFragments - 1, 2000), in);
}

INSTANTIATE_TEST_SUITE_P(Pairs, VendorInterop, testing::Range(0, int(std::size(kPairs))), pair_name);

}  // namespace
}  // namespace swarmrl::transport
