#include "runtime/monitor/monitor_view.h"

#include <gtest/gtest.h>

#include <cmath>

namespace swarmrl::process {
namespace {

transport::ActorStatus status(int id, const std::string& run = "r") {
  transport::ActorStatus s;
  s.actor_id = id;
  s.run_id = run;
  s.state = transport::ActorState::running;
  s.steps_per_s = 1234;
  s.policy_lag = 1;
  return s;
}

TEST(MonitorViewTest, TracksAliveActorsOfItsRunOnly) {
  MonitorView v("r");
  v.on_status(status(0));
  v.on_status(status(1));
  v.on_status(status(2, "other"));
  EXPECT_EQ(v.alive_actors(), 2);
  v.on_lost(1);
  EXPECT_EQ(v.alive_actors(), 1);
  auto stopping = status(0);
  stopping.state = transport::ActorState::stopping;
  v.on_status(stopping);
  EXPECT_EQ(v.alive_actors(), 0);
}

TEST(MonitorViewTest, RendersTheLearnerAndActors) {
  MonitorView v("r");
  EXPECT_NE(v.render().find("learner: not seen"), std::string::npos);
  auto watched = status(3);
  watched.dropped_weights = 17;
  watched.other_learner_weights = 5;
  v.on_status(watched);
  transport::TrainingProgress p;
  p.run_id = "r";
  p.iteration = 12;
  p.episode_reward_mean = -3.5;
  p.full_coverage_rate = 0.25;
  p.crash_rate = 0.125;
  p.cross_bad = 0.781;
  p.cross_good = std::nan("");  // no good UAV's move counted
  p.state = transport::LearnerState::training;
  p.timesteps_total = 4800;
  p.version_diff_avg = 0.5;
  p.version_diff_max = 1;
  p.transport_wait_share = 0.25;
  v.on_progress(p);
  p.iteration = 11;  // older sample arriving late is ignored
  v.on_progress(p);
  const auto text = v.render();
  EXPECT_NE(text.find("iteration 12"), std::string::npos) << text;
  EXPECT_NE(text.find("reward -3.500"), std::string::npos) << text;
  EXPECT_NE(text.find("coverage 0.250  crashes 0.125  cross bad 0.78 good -"), std::string::npos)
      << text;
  EXPECT_NE(text.find("1 actor(s) alive"), std::string::npos) << text;
  EXPECT_NE(text.find("1234"), std::string::npos) << text;
  EXPECT_NE(text.find("dropped  2nd"), std::string::npos) << text;
  EXPECT_NE(text.find("     17    5"), std::string::npos) << text;
  // Policy lag and time shares from the progress topic, and what follows from them.
  EXPECT_NE(text.find("policy lag mean 0.50 max 1"), std::string::npos) << text;
  EXPECT_NE(text.find("sampling 25%  learning+recording 75%"), std::string::npos) << text;
  EXPECT_NE(text.find("agent-steps/iteration 400"), std::string::npos) << text;
}

}  // namespace
}  // namespace swarmrl::process
