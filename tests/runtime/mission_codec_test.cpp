// runtime/mission/mission_codec.h: the mission state on the wire and which
// UAV commands the mission process accepts.
#include <gtest/gtest.h>

#include <string>

#include "env/coverage_env.h"
#include "runtime/mission/mission_codec.h"

namespace swarmrl::process {
namespace {

TEST(MissionCodec, FieldStateSurvivesTheMissionStateMessage) {
  const env::Scenario s = env::Scenario::paper();
  env::CoverageEnv env(s);
  env.reset(9, nullptr);
  const std::int32_t actions[2] = {0, 2};
  env.step(actions, nullptr, nullptr);
  env::FieldState field, back;
  env.field_state(field);
  transport::MissionState message;
  put_field(field, s.width, s.height, message);
  EXPECT_EQ(message.width, s.width);
  EXPECT_EQ(message.height, s.height);
  EXPECT_EQ(message.step, 1);
  get_field(message, back);
  EXPECT_EQ(back.steps, field.steps);
  EXPECT_EQ(back.visits, field.visits);
  EXPECT_EQ(back.x, field.x);
  EXPECT_EQ(back.y, field.y);
  EXPECT_EQ(back.active, field.active);
  EXPECT_EQ(back.conditions, field.conditions);
  EXPECT_EQ(back.history, field.history);
  EXPECT_EQ(back.wind, field.wind);
}

// Built by initialisation, not assignment: GCC 12 at -O3 warns falsely
// (-Wrestrict) on assigning short literals to a std::string here.
class JudgeCommand : public ::testing::Test {
 protected:
  CommandContext context{.run_id = std::string("m"),
                         .config_hash = 7,
                         .mission_id = 99,
                         .episode = 2,
                         .step = 5,
                         .num_uavs = 2};
  transport::UavCommand command{.uav_id = 1,
                                .run_id = std::string("m"),
                                .config_hash = 7,
                                .mission_id = 99,
                                .episode = 2,
                                .step = 5,
                                .action = 3};
};

TEST_F(JudgeCommand, AcceptsTheCommandOfTheStepWaitedOn) {
  EXPECT_EQ(judge_command(command, context, command.uav_id), CommandVerdict::accepted);
}

TEST_F(JudgeCommand, DropsForeignStaleUnknownAndOutOfRange) {
  auto c = command;
  c.run_id = std::string("other");
  EXPECT_EQ(judge_command(c, context, command.uav_id), CommandVerdict::foreign);
  c = command;
  c.config_hash = 8;
  EXPECT_EQ(judge_command(c, context, command.uav_id), CommandVerdict::foreign);
  c = command;
  c.mission_id = 98;  // a restarted mission process
  EXPECT_EQ(judge_command(c, context, command.uav_id), CommandVerdict::foreign);
  c = command;
  c.step = 4;  // a step that has passed
  EXPECT_EQ(judge_command(c, context, command.uav_id), CommandVerdict::stale);
  c = command;
  c.episode = 1;
  EXPECT_EQ(judge_command(c, context, command.uav_id), CommandVerdict::stale);
  c = command;
  c.uav_id = 2;
  EXPECT_EQ(judge_command(c, context, command.uav_id), CommandVerdict::unknown_uav);
  c.uav_id = -1;
  EXPECT_EQ(judge_command(c, context, command.uav_id), CommandVerdict::unknown_uav);
  c = command;
  c.action = 4;
  EXPECT_EQ(judge_command(c, context, command.uav_id), CommandVerdict::bad_action);
  c.action = -1;
  EXPECT_EQ(judge_command(c, context, command.uav_id), CommandVerdict::bad_action);
  EXPECT_STREQ(command_verdict_name(CommandVerdict::stale), "stale");
}

// With DDS-Security only uav-I may write in UAV I's partition; a command
// there that names another UAV is not that UAV's.
TEST_F(JudgeCommand, DropsACommandNamingAnotherUavThanItsPartitions) {
  EXPECT_EQ(judge_command(command, context, 1 - command.uav_id), CommandVerdict::other_uav);
  EXPECT_STREQ(command_verdict_name(CommandVerdict::other_uav), "other_uav");
}

}  // namespace
}  // namespace swarmrl::process
