// StopRule against an in-memory Control reader (no DDS): a stop of this run
// from its leader stops and keeps stopping, a stop of another run, from
// another learner or a non-stop command does not, a stop that came before its
// sender became the leader counts once it is, the signal flag stops, and every
// pending sample is drained per call.
#include "runtime/process/stop_rule.h"

#include <gtest/gtest.h>

#include <atomic>
#include <deque>
#include <string>

namespace swarmrl::process {
namespace {

using transport::Control;
using transport::ControlCommand;

constexpr std::uint64_t kLeader = 0xA11CE;
constexpr std::uint64_t kSecondLearner = 0xB0B;

// Hands out queued samples; counts take() calls that returned one.
class FakeControlReader final : public transport::Reader<Control> {
 public:
  bool take(Control& out, std::chrono::milliseconds) override {
    if (pending.empty()) return false;
    out = pending.front();
    pending.pop_front();
    ++taken;
    return true;
  }
  int matched() const override { return 1; }
  bool wait_for_matched(int, std::chrono::milliseconds) const override { return true; }

  void send(const std::string& run, ControlCommand command, std::uint64_t issuer = kLeader) {
    Control c;
    c.run_id = run;
    c.command = command;
    c.learner_id = issuer;
    pending.push_back(c);
  }
  std::deque<Control> pending;
  int taken = 0;
};

class StopRuleTest : public ::testing::Test {
 protected:
  FakeControlReader control_;
  std::atomic<bool> signal_{false};
  std::uint64_t leader_ = kLeader;
  StopRule rule_{control_, "run-a", signal_, [this] { return leader_; }};
};

TEST_F(StopRuleTest, NothingPendingDoesNotStop) {
  EXPECT_FALSE(rule_());
  EXPECT_FALSE(rule_());
}

TEST_F(StopRuleTest, AStopOfThisRunStopsAndStaysStopped) {
  control_.send("run-a", ControlCommand::stop);
  EXPECT_TRUE(rule_());
  EXPECT_TRUE(control_.pending.empty());
  EXPECT_TRUE(rule_());  // no new sample: still stopped
}

TEST_F(StopRuleTest, AStopOfAnotherRunDoesNotStop) {
  control_.send("run-b", ControlCommand::stop);
  control_.send("run-a-2", ControlCommand::stop);
  control_.send("", ControlCommand::stop);
  EXPECT_FALSE(rule_());
  EXPECT_EQ(control_.taken, 3);  // drained, not left for later
  EXPECT_FALSE(rule_());
}

TEST_F(StopRuleTest, ACommandOtherThanStopDoesNotStop) {
  control_.send("run-a", ControlCommand::none);
  EXPECT_FALSE(rule_());
  EXPECT_EQ(control_.taken, 1);
}

TEST_F(StopRuleTest, AStopBehindOtherSamplesIsSeenInTheSameCall) {
  control_.send("run-b", ControlCommand::stop);
  control_.send("run-a", ControlCommand::none);
  control_.send("run-a", ControlCommand::stop);
  control_.send("run-b", ControlCommand::none);
  EXPECT_TRUE(rule_());
  EXPECT_EQ(control_.taken, 4);
}

TEST_F(StopRuleTest, AStopFromAnotherLearnerOfTheRunDoesNotStop) {
  control_.send("run-a", ControlCommand::stop, kSecondLearner);
  control_.send("run-a", ControlCommand::stop, 0);
  EXPECT_FALSE(rule_());
  EXPECT_EQ(control_.taken, 2);
  control_.send("run-a", ControlCommand::stop, kLeader);
  EXPECT_TRUE(rule_());
}

TEST_F(StopRuleTest, AStopBeforeItsSenderLeadsCountsOnceItLeads) {
  leader_ = 0;  // an actor that has not used any weights yet
  control_.send("run-a", ControlCommand::stop, kSecondLearner);
  EXPECT_FALSE(rule_());
  leader_ = kLeader;
  EXPECT_FALSE(rule_());
  leader_ = kSecondLearner;  // the run's learner, known now: its stop came first
  EXPECT_TRUE(rule_());
}

TEST_F(StopRuleTest, AFloodOfForgedStopsDoesNotHideTheLeadersStop) {
  for (std::uint64_t id = 1; id <= 100; ++id)
    control_.send("run-a", ControlCommand::stop, 1000 + id);
  EXPECT_FALSE(rule_());
  control_.send("run-a", ControlCommand::stop, kLeader);
  for (std::uint64_t id = 1; id <= 100; ++id)
    control_.send("run-a", ControlCommand::stop, 2000 + id);
  EXPECT_TRUE(rule_());
}

TEST_F(StopRuleTest, TheSignalFlagStops) {
  EXPECT_FALSE(rule_());
  signal_ = true;
  EXPECT_TRUE(rule_());
}

}  // namespace
}  // namespace swarmrl::process
