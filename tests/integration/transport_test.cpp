// The transport contract of transport.h against every vendor built in, over
// real DDS on this host: QoS of each topic, partitions, large samples over
// shared memory and over UDPv4 alone, back-pressure, lost liveliness.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <fstream>
#include <functional>
#include <map>
#include <memory>
#include <ostream>
#include <thread>

#include "runtime/process/memory_policy.h"
#include "runtime/transport/topics.h"
#include "runtime/transport/transport.h"
#include "tests/integration/dds_test_util.h"
#include "tests/integration/wire_samples.h"

namespace swarmrl {
namespace {

using namespace std::chrono_literals;
using testing::test_options;
using transport::make_transport;

class TransportTest : public ::testing::TestWithParam<std::string> {};

TEST_P(TransportTest, LateWeightsReaderGetsOnlyTheLatest) {
  auto options = test_options(GetParam(), 100, "late_weights");
  auto learner = make_transport(options);
  auto writer = learner->make_weights_writer();
  ASSERT_TRUE(writer->write(testing::sample_weights(10, 1, options.partition)));
  ASSERT_TRUE(writer->write(testing::sample_weights(10, 2, options.partition)));

  auto actor = make_transport(options);
  auto reader = actor->make_weights_reader();
  transport::PolicyWeights got;
  ASSERT_TRUE(reader->take(got, 5s));
  EXPECT_EQ(got.policy_version, 2u);
  EXPECT_EQ(got.run_id, options.partition);
  EXPECT_EQ(got.params, testing::sample_weights(10, 2, options.partition).params);
  EXPECT_FALSE(reader->take(got, 300ms));
}

// Two learners' participants, each with a writer of `Message` matched to the
// readers made before; send() writes one sample from each and waits until
// both are in the readers' caches, before anyone takes.
template <class Message>
class TwoSenders {
 public:
  using MakeWriter =
      std::function<std::unique_ptr<transport::Writer<Message>>(transport::Transport&)>;
  TwoSenders(const transport::TransportOptions& options, const MakeWriter& make)
      : first_(make_transport(options)),
        second_(make_transport(options)),
        first_writer_(make(*first_)),
        second_writer_(make(*second_)) {}
  void send(const Message& first, const Message& second) {
    ASSERT_TRUE(first_writer_->wait_for_matched(1, 5s));
    ASSERT_TRUE(second_writer_->wait_for_matched(1, 5s));
    ASSERT_TRUE(first_writer_->write(first));
    ASSERT_TRUE(second_writer_->write(second));
    std::this_thread::sleep_for(500ms);
  }

 private:
  std::unique_ptr<transport::Transport> first_, second_;
  std::unique_ptr<transport::Writer<Message>> first_writer_, second_writer_;
};

// learner_id -> policy_version of every sample `reader` delivers.
template <class Message>
std::map<std::uint64_t, std::uint64_t> versions_by_learner(transport::Reader<Message>& reader) {
  std::map<std::uint64_t, std::uint64_t> got;
  Message m;
  while (reader.take(m, got.size() < 2 ? 5s : 300ms)) got[m.learner_id] = m.policy_version;
  return got;
}

// Weights are keyed by learner_id: a second learner's sample, arriving
// before the first one's was taken, sits beside it instead of replacing it,
// and a late reader gets the newest sample of each learner.
TEST_P(TransportTest, WeightsOfTwoLearnersAreKeptApart) {
  auto options = test_options(GetParam(), 132, "two_learners");
  auto actor = make_transport(options);
  auto early = actor->make_weights_reader();
  TwoSenders<transport::PolicyWeights> learners(
      options, [](transport::Transport& t) { return t.make_weights_writer(); });
  auto mine = testing::sample_weights(10, 5, options.partition);
  auto other = testing::sample_weights(10, 0, options.partition);
  other.learner_id = mine.learner_id + 1;
  learners.send(mine, other);
  const std::map<std::uint64_t, std::uint64_t> expected{{mine.learner_id, 5},
                                                        {other.learner_id, 0}};
  EXPECT_EQ(versions_by_learner(*early), expected);
  auto late = actor->make_weights_reader();
  EXPECT_EQ(versions_by_learner(*late), expected);
}

// A stop of one sender cannot be replaced by another sender's control sample.
TEST_P(TransportTest, ControlOfTwoSendersIsKeptApart) {
  auto options = test_options(GetParam(), 136, "two_controls");
  auto actor = make_transport(options);
  auto reader = actor->make_control_reader();
  TwoSenders<transport::Control> senders(
      options, [](transport::Transport& t) { return t.make_control_writer(); });
  transport::Control stop;
  stop.run_id = options.partition;
  stop.learner_id = 0x5EC0DULL;
  stop.policy_version = 3;
  stop.command = transport::ControlCommand::stop;
  transport::Control forged = stop;
  forged.learner_id = 0xBADULL;
  forged.policy_version = 4;
  senders.send(stop, forged);
  const std::map<std::uint64_t, std::uint64_t> expected{{0x5EC0DULL, 3}, {0xBADULL, 4}};
  EXPECT_EQ(versions_by_learner(*reader), expected);
}

TEST_P(TransportTest, PartitionsOfTwoRunsDoNotMix) {
  auto a = test_options(GetParam(), 104, "run_a");
  auto b = a;
  b.partition = testing::test_partition("run_b");
  auto ta = make_transport(a);
  auto tb = make_transport(b);
  // One reader in each run's partition; only run a writes.
  const auto reader_a = ta->make_progress_reader(), reader_b = tb->make_progress_reader();
  const auto writer_a = ta->make_progress_writer();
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
  const auto f = testing::sample_fragment(11, 20, options.partition);
  ASSERT_TRUE(writer->write(f));
  transport::TrajectoryFragment g;
  ASSERT_TRUE(reader->take(g, 5s));
  testing::expect_same(f, g);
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

long rss_anon_kb() {
  std::ifstream status("/proc/self/status");
  std::string key;
  long kb = -1;
  while (status >> key) {
    if (key == "RssAnon:") {
      status >> kb;
      break;
    }
  }
  return kb;
}

// Issue 30 (found by bench/soak.sh): a learner that once held a burst of
// fragments kept that memory resident for good, so a resumed learner ran
// 12 MB above a fresh one. A reader that held 30 fragments of 1 MB returns
// them when they are taken.
TEST_P(TransportTest, AReaderThatHeldABurstOfFragmentsReturnsTheirMemory) {
  process::return_large_blocks_when_freed();  // as main() does
  auto options = test_options(GetParam(), 114, "burst");
  options.trajectory_history_depth = 2;  // the reader holds 32
  auto learner = make_transport(options);
  auto reader = learner->make_trajectory_reader();
  auto actor = make_transport(options);
  auto writer = actor->make_trajectory_writer();
  ASSERT_TRUE(writer->wait_for_matched(1, 5s));
  transport::TrajectoryFragment f;
  f.run_id = options.partition;
  f.obs.assign(250'000, 0.5f);
  transport::TrajectoryFragment g;
  ASSERT_TRUE(writer->write(f));  // one first: what a learner holds at steady state
  ASSERT_TRUE(reader->take(g, 5s));
  const long before = rss_anon_kb();
  constexpr int kBurst = 30;
  for (int i = 0; i < kBurst; ++i) {
    f.fragment_seq = static_cast<std::uint64_t>(i);
    ASSERT_TRUE(writer->write(f)) << "fragment " << i;
  }
  std::this_thread::sleep_for(500ms);  // all delivered into the reader
  const long held = rss_anon_kb();
  int taken = 0;
  while (taken < kBurst && reader->take(g, 2s)) ++taken;
  ASSERT_EQ(taken, kBurst);
  g = {};
  const long after = rss_anon_kb();
  EXPECT_GT(held - before, 20'000) << "the burst was not held (kB)";
  EXPECT_LT(after - before, 8'000) << "kB still resident after the burst was taken (before "
                                   << before << ", holding " << held << ", after " << after << ")";
}

// The same for weights: an actor's reader holds a sample per learner id (40
// here, 1 MB each, from 5 participants of 8 ids: a writer keys at most 8) and
// gives their memory back once it took them and the learners are gone.
TEST_P(TransportTest, AWeightsReaderThatHeldManyLearnersReturnsTheirMemory) {
  process::return_large_blocks_when_freed();
  auto options = test_options(GetParam(), 172, "many_learners");
  auto actor = make_transport(options);
  auto reader = actor->make_weights_reader();
  auto w = testing::sample_weights(250'000, 1, options.partition);
  transport::PolicyWeights got;
  auto first = make_transport(options);
  auto first_writer = first->make_weights_writer();
  ASSERT_TRUE(first_writer->write(w));  // one first: what an actor holds at steady state
  ASSERT_TRUE(reader->take(got, 5s));
  const long before = rss_anon_kb();
  std::vector<std::unique_ptr<transport::Transport>> learners;
  std::vector<std::unique_ptr<transport::Writer<transport::PolicyWeights>>> writers;
  constexpr int kParticipants = 5, kIdsEach = 8;
  for (int p = 0; p < kParticipants; ++p) {
    learners.push_back(make_transport(options));
    writers.push_back(learners.back()->make_weights_writer());
    ASSERT_TRUE(writers.back()->wait_for_matched(1, 5s));
    for (int k = 0; k < kIdsEach; ++k) {
      w.learner_id = 0xA000ULL + static_cast<std::uint64_t>(p * kIdsEach + k);
      ASSERT_TRUE(writers.back()->write(w)) << "learner " << p << "/" << k;
    }
  }
  std::this_thread::sleep_for(500ms);  // all delivered into the reader
  const long held = rss_anon_kb();
  int taken = 0;
  while (taken < kParticipants * kIdsEach && reader->take(got, 2s)) ++taken;
  ASSERT_EQ(taken, kParticipants * kIdsEach);
  got = {};
  writers.clear();  // the learners' own histories hold their samples too
  learners.clear();
  std::this_thread::sleep_for(500ms);
  const long after = rss_anon_kb();
  EXPECT_GT(held - before, 20'000) << "the samples were not held (kB)";
  EXPECT_LT(after - before, 8'000) << "kB still resident after the samples were taken (before "
                                   << before << ", holding " << held << ", after " << after << ")";
}

// The keyed liveliness reader reports `id` lost once (within 10 s), then
// not again.
template <class Msg>
void expect_lost_once(transport::LivelinessReader<Msg>& reader, std::int32_t id) {
  std::vector<std::int32_t> lost;
  const auto deadline = std::chrono::steady_clock::now() + 10s;
  while (lost.empty() && std::chrono::steady_clock::now() < deadline) {
    Msg ignored;
    reader.take(ignored, 50ms);
    lost = reader.take_lost();
  }
  ASSERT_EQ(lost, std::vector<std::int32_t>{id});
  std::this_thread::sleep_for(200ms);
  EXPECT_TRUE(reader.take_lost().empty()) << "each loss is reported once";
}

// A second participant runs `while_alive` on it (which checks that nothing
// is lost while its writers live: a writer's end unregisters its instance);
// when the participant goes away, `reader` reports `id` lost exactly once.
template <class Msg, class WhileAlive>
void expect_lost_once_after(const transport::TransportOptions& options,
                            transport::LivelinessReader<Msg>& reader, std::int32_t id,
                            WhileAlive&& while_alive) {
  {
    auto other = make_transport(options);
    while_alive(*other);
  }  // its participant goes away
  expect_lost_once(reader, id);
}

// A fielded mission's topics (domains 228..229): the state and a command
// arrive whole, and a UAV whose participant goes away is reported lost once
// on uav_health, by the same reader code as actor_status.
TEST_P(TransportTest, MissionTopicsCarryStateCommandsAndLostUavs) {
  auto options = test_options(GetParam(), 228, "mission");
  auto mission = make_transport(options);
  const std::string own = transport::uav_partition(options.partition, 1);
  auto state_writer = mission->make_mission_state_writer();
  auto commands = mission->make_uav_command_reader(own);
  auto health = mission->make_uav_health_reader(own);
  expect_lost_once_after(options, *health, 1, [&](transport::Transport& uav) {
    auto states = uav.make_mission_state_reader();
    auto command_writer = uav.make_uav_command_writer(own);
    auto health_writer = uav.make_uav_health_writer(own);
    ASSERT_TRUE(state_writer->wait_for_matched(1, 5s));
    ASSERT_TRUE(command_writer->wait_for_matched(1, 5s));
    ASSERT_TRUE(health_writer->wait_for_matched(1, 5s));
    const std::string& run = options.partition;
    testing::expect_delivered(*state_writer, *states, testing::sample_mission_state(run));
    testing::expect_delivered(*command_writer, *commands, testing::sample_uav_command(1, run));
    testing::expect_delivered(*health_writer, *health, testing::sample_uav_health(1, run));
    EXPECT_TRUE(health->take_lost().empty());
  });
}

// An endpoint in another partition than the run's (domains 66..67): a UAV's
// commands reach the mission's reader of that UAV's partition and no other,
// and the run's partition does not see them.
TEST_P(TransportTest, AUavsPartitionKeepsItsCommandsApart) {
  auto options = test_options(GetParam(), 66, "partitions");
  auto mission = make_transport(options);
  auto of_uav0 = mission->make_uav_command_reader(transport::uav_partition(options.partition, 0));
  auto of_uav1 = mission->make_uav_command_reader(transport::uav_partition(options.partition, 1));
  auto of_run = mission->make_uav_command_reader();
  auto uav = make_transport(options);
  auto writer = uav->make_uav_command_writer(transport::uav_partition(options.partition, 1));
  ASSERT_TRUE(writer->wait_for_matched(1, 5s));
  testing::expect_delivered(*writer, *of_uav1, testing::sample_uav_command(1, options.partition));
  EXPECT_EQ(writer->matched(), 1);  // only UAV 1's reader
  transport::UavCommand got;
  EXPECT_FALSE(of_uav0->take(got, 300ms));
  EXPECT_FALSE(of_run->take(got, 0ms));
  EXPECT_EQ(of_uav0->matched() + of_run->matched(), 0);
}

TEST_P(TransportTest, ActorStatusReportsLostLivelinessOnce) {
  auto options = test_options(GetParam(), 116, "liveliness");
  auto learner = make_transport(options);
  auto reader = learner->make_actor_status_reader();
  expect_lost_once_after(options, *reader, 3, [&](transport::Transport& actor) {
    auto writer = actor.make_actor_status_writer();
    ASSERT_TRUE(writer->wait_for_matched(1, 5s));
    // Every field, actor_id 3 and running included.
    testing::expect_delivered(*writer, *reader, testing::sample_status(3, options.partition));
    EXPECT_TRUE(reader->take_lost_actors().empty());
  });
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
  c.learner_id = 0x5EC0DULL;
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

// A rogue writing malformed weights under ever new learner ids, more than a
// reader has instances (issue 30's flood): a learner's weights written after
// it still arrive. Cyclone DDS stalled the whole participant on the refused
// instance until its reader admitted only well-formed weights (admission.h);
// there the rogue's writer is also not counted as a matched learner.
TEST_P(TransportTest, MalformedWeightsUnderEverNewIdsDoNotKeepALearnerOut) {
  auto options = test_options(GetParam(), 168, "rogue_ids");
  auto actor = make_transport(options);
  auto reader = actor->make_weights_reader();
  auto rogue = make_transport(options);
  auto rogue_writer = rogue->make_weights_writer();
  ASSERT_TRUE(rogue_writer->wait_for_matched(1, 5s));
  auto bad = testing::sample_weights(10, 1, options.partition);
  bad.checksum ^= 1u;
  for (std::uint64_t id = 1; id <= 3 * transport::kMaxKeyedLearners; ++id) {
    bad.learner_id = 0xBAD00000ULL + id;
    (void)rogue_writer->write(bad);  // Fast DDS refuses past the writer's 8 instances
  }
  auto learner = make_transport(options);
  auto writer = learner->make_weights_writer();
  ASSERT_TRUE(writer->wait_for_matched(1, 5s));
  const auto good = testing::sample_weights(10, 2, options.partition);
  ASSERT_TRUE(writer->write(good));
  transport::PolicyWeights got;
  bool arrived = false;
  const auto deadline = std::chrono::steady_clock::now() + 5s;
  while (!arrived && std::chrono::steady_clock::now() < deadline) {
    arrived = reader->take(got, 100ms) && got.learner_id == good.learner_id;
  }
  ASSERT_TRUE(arrived);
  EXPECT_EQ(got.params, good.params);
  if (GetParam() == "cyclonedds") {
    EXPECT_EQ(reader->matched(), 1);  // the learner only
  }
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
  testing::WeightsLink link(options);
  ASSERT_TRUE(link.writer->wait_for_matched(1, 5s));
  for (std::uint64_t v = 1; v <= 3; ++v) {
    const auto w = testing::sample_weights(c.floats, v, options.partition);
    ASSERT_TRUE(link.writer->write(w));
    transport::PolicyWeights got;
    ASSERT_TRUE(link.reader->take(got, 10s)) << "version " << v << " not delivered";
    EXPECT_EQ(got.policy_version, v);
    ASSERT_EQ(got.params.size(), c.floats);
    EXPECT_EQ(got.params, w.params);
  }
}

std::vector<LargeCase> large_cases() {
  std::vector<LargeCase> cases;
  for (const auto& v : testing::vendors()) {
    for (bool shm : {true, false}) {
      cases.push_back({v, shm, 200'000});    // 0.8 MB
      cases.push_back({v, shm, 2'100'000});  // 8.4 MB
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
