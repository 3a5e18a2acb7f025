// What a reader admits on the keyed topics (runtime/transport/admission.h):
// a well-formed sample is admitted, and each field the rule reads,
// made wrong alone, refuses it.
#include "runtime/transport/admission.h"

#include <gtest/gtest.h>

#include <functional>
#include <string>
#include <vector>

#include "runtime/transport/topics.h"
#include "runtime/transport/weights_checksum.h"

namespace swarmrl::transport {
namespace {

constexpr const char* kRun = "run-a";

PolicyWeights weights() {
  PolicyWeights w{.run_id = kRun, .config_hash = 7, .learner_id = 0xA11CE};
  w.params = {0.5f, -1.0f, 2.0f};
  w.checksum = weights_checksum(w.params);
  return w;
}

// Admitted as made, refused after each change.
template <class Message>
void expect_rule(const Message& good, const std::vector<std::function<void(Message&)>>& breaks) {
  EXPECT_TRUE(admitted(good));
  for (std::size_t i = 0; i < breaks.size(); ++i) {
    Message bad = good;
    breaks[i](bad);
    EXPECT_FALSE(admitted(bad)) << "change " << i;
  }
}

TEST(Admission, WeightsNeedALearnerAndTheirChecksum) {
  using M = PolicyWeights;
  expect_rule<M>(weights(), {[](M& m) { m.learner_id = 0; }, [](M& m) { m.checksum ^= 1u; },
                             [](M& m) { m.params[1] = 3.0f; }, [](M& m) { m.params.pop_back(); }});
}

// A reader's partition keeps other runs out; their ids, config and version
// are for the processes to judge (and count).
TEST(Admission, TheRunConfigAndVersionAreLeftToTheProcesses) {
  auto w = weights();
  w.run_id = "another-run";
  w.config_hash = 99;
  w.policy_version = 1u << 30;
  EXPECT_TRUE(admitted(w));
}

TEST(Admission, ControlNeedsALearnerAndAKnownCommand) {
  using M = Control;
  const M stop{.run_id = kRun, .learner_id = 0xA11CE, .command = ControlCommand::stop};
  expect_rule<M>(stop, {[](M& m) { m.learner_id = 0; },
                        [](M& m) { m.command = static_cast<ControlCommand>(2); },
                        [](M& m) { m.command = static_cast<ControlCommand>(255); }});
  M none = stop;
  none.command = ControlCommand::none;
  EXPECT_TRUE(admitted(none));
}

TEST(Admission, StatusNeedsAMemberIdAndAKnownState) {
  using M = ActorStatus;
  const M status{.actor_id = kMaxKeyedMembers - 1, .run_id = kRun, .state = ActorState::stopping};
  expect_rule<M>(status,
                 {[](M& m) { m.actor_id = -1; }, [](M& m) { m.actor_id = kMaxKeyedMembers; },
                  [](M& m) { m.state = static_cast<ActorState>(4); }});
}

TEST(Admission, UavTopicsNeedAMemberId) {
  using C = UavCommand;
  expect_rule<C>(C{.uav_id = 0, .run_id = kRun},
                 {[](C& m) { m.uav_id = -2; }, [](C& m) { m.uav_id = 1 << 20; }});
  using H = UavHealth;
  expect_rule<H>(H{.uav_id = 63, .run_id = kRun, .state = UavState::stopping},
                 {[](H& m) { m.uav_id = kMaxKeyedMembers; },
                  [](H& m) { m.state = static_cast<UavState>(3); }});
}

// The ids admitted are exactly as many as a reader keeps instances of.
TEST(Admission, MemberIdsAreAsManyAsAReadersInstances) {
  EXPECT_TRUE(member_id(0));
  EXPECT_TRUE(member_id(kMaxKeyedMembers - 1));
  EXPECT_FALSE(member_id(kMaxKeyedMembers));
  EXPECT_FALSE(member_id(-1));
}

// Only the keyed topics have a rule; the keyless ones hold one instance.
static_assert(Admitted<PolicyWeights> && Admitted<Control> && Admitted<ActorStatus> &&
              Admitted<UavCommand> && Admitted<UavHealth>);
static_assert(!Admitted<TrajectoryFragment> && !Admitted<TrainingProgress> &&
              !Admitted<MissionState>);

}  // namespace
}  // namespace swarmrl::transport
