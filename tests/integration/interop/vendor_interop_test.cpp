// Mixed-vendor interop at the transport level: a writer of one vendor and a
// reader of another in one process, on their own domain id,
// for every topic type (incl. 0.8 MB and 8 MB weights), TRANSIENT_LOCAL late
// joiners, partition isolation, lost actors and a stream of fragments.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <cstdint>
#include <string>
#include <thread>
#include <vector>

#include "runtime/transport/transport.h"
#include "tests/integration/wire_samples.h"

namespace swarmrl::transport {
namespace {

using namespace std::chrono_literals;
using swarmrl::testing::expect_same;
using swarmrl::testing::sample_control;
using swarmrl::testing::sample_fragment;
using swarmrl::testing::sample_progress;
using swarmrl::testing::sample_status;
using swarmrl::testing::sample_weights;

struct Pair {
  const char* writer;
  const char* reader;
};

const Pair kPairs[] = {
    {"fastdds", "cyclonedds"}, {"cyclonedds", "fastdds"}, {"cyclonedds", "cyclonedds"}};
constexpr int kSlotsPerPair = 7;

std::string pair_name(const ::testing::TestParamInfo<int>& info) {
  const Pair& p = kPairs[info.param];
  return std::string(p.writer) + "_to_" + p.reader;
}

class VendorInterop : public ::testing::TestWithParam<int> {
 protected:
  // Domain 200 + pair * 7 + slot: every test of every pair on its own domain.
  TransportOptions options(const char* vendor, int slot, const std::string& partition = "") const {
    TransportOptions o;
    o.vendor = vendor;
    o.domain = 200 + GetParam() * kSlotsPerPair + slot;
    // The samples' run (wire_samples.h): a reader admits only its run's
    // (runtime/transport/admission.h); the domain keeps the tests apart.
    o.partition = partition.empty() ? swarmrl::testing::kSampleRun : partition;
    o.participant_name = std::string("interop_") + vendor;
    o.liveliness_lease_s = 2.0;
    return o;
  }
  // The writing and the reading participant of one test slot.
  std::pair<std::unique_ptr<Transport>, std::unique_ptr<Transport>> sides(int slot) {
    return {writer_side(slot), reader_side(slot)};
  }
  std::unique_ptr<Transport> writer_side(int slot) {
    return make_transport(options(kPairs[GetParam()].writer, slot));
  }
  std::unique_ptr<Transport> reader_side(int slot) {
    return make_transport(options(kPairs[GetParam()].reader, slot));
  }
};

// Volatile topics (trajectories, actor_status): a Cyclone reader takes a
// Fast DDS writer's data only once it has discovered that writer itself, and
// starts the stream at the first HEARTBEAT it gets from it (docs/design.md,
// "Two vendors, one wire"). The writer matching first is not enough: volatile
// data is written once both ends matched and a moment passed, as the actors
// do (they write after the weights arrived).
void settle_volatile() { std::this_thread::sleep_for(100ms); }

// Both ends of a volatile topic matched, then settle_volatile(); false if
// either did not match in time.
template <class W, class R>
bool matched_and_settled(const W& writer, const R& reader) {
  if (!writer.wait_for_matched(1, 15s) || !reader.wait_for_matched(1, 15s)) return false;
  settle_volatile();
  return true;
}

// Writes `sent` and expects it back from `reader`, every field equal.
template <class Msg>
void expect_arrives(Writer<Msg>& writer, Reader<Msg>& reader, const Msg& sent) {
  ASSERT_TRUE(writer.write(sent));
  Msg got;
  ASSERT_TRUE(reader.take(got, 10s));
  expect_same(sent, got);
}

TEST_P(VendorInterop, EveryTopicTypeArrivesIntact) {
  auto [a, b] = sides(0);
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

  expect_arrives(*ww, *wr, sample_weights(1000, 3));
  EXPECT_EQ(wr->matched(), 1);  // its learner (over Cyclone DDS: once heard, transport.h)
  expect_arrives(*tw, *tr, sample_fragment(11, 64));
  expect_arrives(*sw, *sr, sample_status(5));
  expect_arrives(*pw, *pr, sample_progress(4));
  expect_arrives(*cw, *cr, sample_control(77));
}

// 0.8 MB: the default network's weights; 8 MB: a [1024, 1024] network's.
void large_weights(std::unique_ptr<Transport> a, std::unique_ptr<Transport> b, std::size_t floats) {
  auto writer = a->make_weights_writer();
  auto reader = b->make_weights_reader();
  ASSERT_TRUE(writer->wait_for_matched(1, 15s));
  for (std::uint64_t version = 1; version <= 3; ++version) {
    const PolicyWeights w = sample_weights(floats, version);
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
    ASSERT_TRUE(ww->write(sample_weights(50'000, v)));
    ASSERT_TRUE(pw->write(sample_progress(v)));
  }
  ASSERT_TRUE(cw->write(sample_control(1)));

  auto b = reader_side(3);  // joins after everything was written
  auto wr = b->make_weights_reader();
  auto pr = b->make_progress_reader();
  auto cr = b->make_control_reader();
  PolicyWeights w;
  ASSERT_TRUE(wr->take(w, 15s));
  EXPECT_EQ(w.policy_version, 3u) << "KEEP_LAST 1: only the latest weights";
  expect_same(sample_weights(50'000, 3), w);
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
  ASSERT_TRUE(writer->wait_for_matched(1, 15s));  // `own` only
  ASSERT_TRUE(writer->write(sample_weights(100, 1, "run-a")));
  PolicyWeights in;
  ASSERT_TRUE(own->take(in, 10s));
  EXPECT_EQ(in.policy_version, 1u);
  EXPECT_EQ(foreign->matched(), 0);
  EXPECT_FALSE(foreign->take(in, 500ms)) << "a reader of another run's partition got weights";
}

TEST_P(VendorInterop, DeletedStatusWriterIsReportedLost) {
  auto [a, b] = sides(5);
  auto reader = b->make_actor_status_reader();
  {
    auto writer = a->make_actor_status_writer();
    ASSERT_TRUE(matched_and_settled(*writer, *reader));
    ASSERT_TRUE(writer->write(sample_status(2)));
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
  auto [a, b] = sides(6);
  auto writer = a->make_trajectory_writer();
  auto reader = b->make_trajectory_reader();
  ASSERT_TRUE(matched_and_settled(*writer, *reader));
  constexpr int kFragments = 60;
  int received = 0;
  std::uint64_t next = 0;
  TrajectoryFragment in;
  for (int i = 0; i < kFragments; ++i) {
    const TrajectoryFragment f = sample_fragment(static_cast<std::uint64_t>(i), 2000);  // ~100 KB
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
  expect_same(sample_fragment(kFragments - 1, 2000), in);
}

INSTANTIATE_TEST_SUITE_P(Pairs, VendorInterop, ::testing::Range(0, int(std::size(kPairs))),
                         pair_name);

}  // namespace
}  // namespace swarmrl::transport
