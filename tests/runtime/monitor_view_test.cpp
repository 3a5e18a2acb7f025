#include "monitor_view.h"

#include <gtest/gtest.h>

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
  v.on_status(status(3));
  transport::TrainingProgress p;
  p.run_id = "r";
  p.iteration = 12;
  p.episode_reward_mean = -3.5;
  p.coverage_mean = 0.25;
  p.state = transport::LearnerState::training;
  v.on_progress(p);
  p.iteration = 11;  // older sample arriving late is ignored
  v.on_progress(p);
  const auto text = v.render();
  EXPECT_NE(text.find("iteration 12"), std::string::npos) << text;
  EXPECT_NE(text.find("reward -3.500"), std::string::npos) << text;
  EXPECT_NE(text.find("1 actor(s) alive"), std::string::npos) << text;
  EXPECT_NE(text.find("1234"), std::string::npos) << text;
}

}  // namespace
}  // namespace swarmrl::process
