#include "env/scenario.h"

#include <google/protobuf/text_format.h>
#include <gtest/gtest.h>

#include <string>

namespace swarmrl::env {
namespace {

// Every env field: its text-format setting for ReadsEveryField, where the
// Scenario holds it, its paper default and its value after the setting.
struct Field {
  const char* setting;
  double (*read)(const Scenario&);
  double paper;
  double set;
};
#define SCENARIO_MEMBER(m) [](const Scenario& s) { return static_cast<double>(s.m); }
const Field kFields[] = {
    {"width: 7", SCENARIO_MEMBER(width), 10, 7},
    {"height: 5", SCENARIO_MEMBER(height), 10, 5},
    {"num_uavs: 4", SCENARIO_MEMBER(num_uavs), 2, 4},
    {"num_obstacles: 2", SCENARIO_MEMBER(num_obstacles), 3, 2},
    {"max_visits: 3", SCENARIO_MEMBER(max_visits), 10, 3},
    {"max_steps: 17", SCENARIO_MEMBER(max_steps), 200, 17},  // paper: 0 resolves to 2 * w * h
    {"condition_min: 0.2", SCENARIO_MEMBER(condition_min), 0.1, 0.2},
    {"condition_max: 0.8", SCENARIO_MEMBER(condition_max), 1.0, 0.8},
    {"good_condition: 0.6", SCENARIO_MEMBER(good_condition), 0.5, 0.6},
    {"wind: CONTINUOUS", SCENARIO_MEMBER(wind), double(WindMode::Cardinal),
     double(WindMode::Continuous)},
    {"r_new: 2", SCENARIO_MEMBER(r_new), 1, 2},
    {"r_revisit: -2", SCENARIO_MEMBER(r_revisit), -1, -2},
    {"r_coop: 0.5", SCENARIO_MEMBER(r_coop), 1, 0.5},
    {"r_usage_good_aligned: 3", SCENARIO_MEMBER(r_usage_good_aligned), 1, 3},
    {"r_usage_good_cross: -3", SCENARIO_MEMBER(r_usage_good_cross), -5, -3},
    {"r_usage_bad_aligned: -4", SCENARIO_MEMBER(r_usage_bad_aligned), -1, -4},
    {"r_usage_bad_cross: 4", SCENARIO_MEMBER(r_usage_bad_cross), 5, 4},
    {"r_fail_base: -50", SCENARIO_MEMBER(r_fail_base), -100, -50},
    {"r_complete: 10", SCENARIO_MEMBER(r_complete), 0, 10},
    {"observation: LOCAL", SCENARIO_MEMBER(observation), double(ObservationKind::Paper),
     double(ObservationKind::Local)},
    {"view_radius: 2", SCENARIO_MEMBER(view_radius), 5, 2},
    {"coarse_blocks: 4", SCENARIO_MEMBER(coarse_blocks), 8, 4},
    {"neighbours: 0", SCENARIO_MEMBER(neighbours), 3, 0},
};
#undef SCENARIO_MEMBER

TEST(Scenario, PaperDefaults) {
  const Scenario s = Scenario::paper();
  for (const Field& f : kFields) EXPECT_DOUBLE_EQ(f.read(s), f.paper) << f.setting;
  EXPECT_EQ(s.obs_size(), 135);
}

TEST(Scenario, ReadsEveryField) {
  std::string text;
  for (const Field& f : kFields) text += std::string(f.setting) + "\n";
  pb::EnvConfig c;
  ASSERT_TRUE(google::protobuf::TextFormat::ParseFromString(text, &c)) << text;
  const Scenario s = Scenario::from_config(c);
  for (const Field& f : kFields) {
    EXPECT_NE(f.set, f.paper) << f.setting << " would not show that it was read";
    EXPECT_DOUBLE_EQ(f.read(s), f.set) << f.setting;
  }
  EXPECT_EQ(s.obs_size(), 5 * 5 + 4 * 4 + 4 * 0 + 30);  // LOCAL: r = 2, G = 4, k = 0
}

TEST(Scenario, DynamicsFieldsOffByDefaultAndRead) {
  const Scenario paper = Scenario::paper();
  EXPECT_FALSE(paper.wear_on() || paper.wearout_on() || paper.sudden_failure_on() ||
               paper.wind_shift_on());
  EXPECT_EQ(paper.sudden_failure_last_step, 50);  // 0: width * height / num_uavs
  EXPECT_EQ(paper.wind_shift_last_step, 50);
  pb::EnvConfig c;
  c.set_width(3);
  c.set_height(1);
  c.set_num_uavs(2);
  c.set_num_obstacles(0);
  c.set_wear_head(7);
  c.set_wear_cross(2);
  c.set_wear_tail(100);
  c.set_wearout_max(0.35);
  c.set_r_wearout(-20);
  c.set_sudden_failure_prob(0.25);
  c.set_wind_shift_prob(1);
  c.set_wind_shift_last_step(9);
  const Scenario s = Scenario::from_config(c);
  EXPECT_EQ(s.wear_head, 7);
  EXPECT_EQ(s.wear_cross, 2);
  EXPECT_EQ(s.wear_tail, 100);
  EXPECT_EQ(s.wearout_max, 35);  // hundredths
  EXPECT_DOUBLE_EQ(s.r_wearout, -20);
  EXPECT_DOUBLE_EQ(s.sudden_failure_prob, 0.25);
  EXPECT_EQ(s.sudden_failure_last_step, 1);  // 3 / 2 = 1, at least 1
  EXPECT_DOUBLE_EQ(s.wind_shift_prob, 1);
  EXPECT_EQ(s.wind_shift_last_step, 9);
  EXPECT_TRUE(s.wear_on() && s.wearout_on() && s.sudden_failure_on() && s.wind_shift_on());
}

TEST(Scenario, SmallestGridsAreValid) {
  pb::EnvConfig c;
  c.set_width(2);
  c.set_height(2);
  c.set_num_obstacles(0);
  c.set_num_uavs(4);
  EXPECT_NO_THROW(Scenario::from_config(c));
  c.set_width(1);
  c.set_height(5);
  c.set_num_uavs(2);
  EXPECT_NO_THROW(Scenario::from_config(c));
}

TEST(Scenario, SwarmSizeUpToKMaxUavs) {
  pb::EnvConfig c;
  c.set_width(64);
  c.set_height(64);
  c.set_num_uavs(kMaxUavs);
  EXPECT_EQ(Scenario::from_config(c).num_uavs, 64);
  c.set_num_uavs(kMaxUavs + 1);
  try {
    Scenario::from_config(c);
    FAIL() << "accepted 65 UAVs";
  } catch (const ScenarioError& e) {
    EXPECT_STREQ(e.what(), "env.num_uavs=65: expected an integer from 1 to 64");
  }
}

// Reset rule 2: each side must hold ceil(num_uavs/4) start cells; exactly
// that long is enough, one shorter is refused naming both fields.
TEST(Scenario, SidesMustHoldTheirShareOfStarts) {
  pb::EnvConfig c;
  c.set_num_obstacles(0);
  c.set_width(3);
  c.set_height(30);
  c.set_num_uavs(12);  // ceil(12/4) = 3
  EXPECT_NO_THROW(Scenario::from_config(c));
  c.set_num_uavs(13);  // ceil(13/4) = 4 > 3
  std::string message = "accepted 13 UAVs on a 3-wide grid";
  EXPECT_THROW(
      {
        try {
          Scenario::from_config(c);
        } catch (const ScenarioError& e) {
          message = e.what();
          throw;
        }
      },
      ScenarioError);
  for (const char* part : {"env.width=3", "env.height=30", "env.num_uavs=13",
                           "expected width and height of at least 4"}) {
    EXPECT_NE(message.find(part), std::string::npos) << message;
  }
  c.set_width(4);
  EXPECT_NO_THROW(Scenario::from_config(c));
}

// docs/environment.md "Local observation": (2r+1)^2 + G^2 + 4k + 30, 227 by
// default; the same for every grid and swarm.
TEST(Scenario, LocalObservationSize) {
  pb::EnvConfig c;
  c.set_observation(pb::LOCAL);
  EXPECT_EQ(Scenario::from_config(c).obs_size(), 227);
  c.set_width(64);
  c.set_height(40);
  c.set_num_uavs(33);
  EXPECT_EQ(Scenario::from_config(c).obs_size(), 227);
  c.set_view_radius(2);
  c.set_coarse_blocks(3);
  c.set_neighbours(0);
  EXPECT_EQ(Scenario::from_config(c).obs_size(), 25 + 9 + 0 + 30);
  c.set_neighbours(63);
  EXPECT_EQ(Scenario::from_config(c).obs_size(), 25 + 9 + 4 * 63 + 30);
}

struct Invalid {
  const char* name;
  const char* settings;  // text format of pb::EnvConfig
  const char* field;
};

// The settings are refused with a message naming env.<field>=<value> and
// what was expected.
void expect_refused(const std::string& settings, const std::string& field) {
  pb::EnvConfig c;
  ASSERT_TRUE(google::protobuf::TextFormat::ParseFromString(settings, &c)) << settings;
  try {
    Scenario::from_config(c);
    FAIL() << "accepted " << settings;
  } catch (const ScenarioError& e) {
    const std::string message = e.what();
    EXPECT_NE(message.find("env." + field + "="), std::string::npos) << message;
    EXPECT_NE(message.find("expected"), std::string::npos) << message;
  }
}

class ScenarioRejects : public ::testing::TestWithParam<Invalid> {};

TEST_P(ScenarioRejects, NamingTheField) { expect_refused(GetParam().settings, GetParam().field); }

INSTANTIATE_TEST_SUITE_P(
    EveryField, ScenarioRejects,
    ::testing::Values(
        Invalid{"num_uavs_0", "num_uavs: 0", "num_uavs"},
        Invalid{"num_uavs_65", "num_uavs: 65", "num_uavs"}, Invalid{"width_0", "width: 0", "width"},
        // Reset rule 2: 13 UAVs put up to 4 on a side; a 3-wide grid's N side is too short.
        Invalid{"side_too_short_width", "width: 3 height: 20 num_uavs: 13", "width"},
        Invalid{"side_too_short_height", "width: 20 height: 3 num_uavs: 13", "height"},
        Invalid{"view_radius_0", "view_radius: 0", "view_radius"},
        Invalid{"view_radius_16", "view_radius: 16", "view_radius"},
        Invalid{"coarse_blocks_0", "coarse_blocks: 0", "coarse_blocks"},
        Invalid{"coarse_blocks_17", "coarse_blocks: 17", "coarse_blocks"},
        Invalid{"neighbours_negative", "neighbours: -1", "neighbours"},
        Invalid{"neighbours_64", "neighbours: 64", "neighbours"},
        Invalid{"width_negative", "width: -3", "width"},
        Invalid{"width_huge", "width: 100000", "width"}, Invalid{"height_0", "height: 0", "height"},
        Invalid{"more_uavs_than_cells", "width: 1 height: 1 num_obstacles: 0", "num_uavs"},
        Invalid{"obstacles_negative", "num_obstacles: -1", "num_obstacles"},
        Invalid{"obstacles_fill_grid", "num_obstacles: 99", "num_obstacles"},
        Invalid{"obstacles_disconnect_free_space", "num_obstacles: 70", "num_obstacles"},
        // 4 connected free cells cannot reach all four sides of 3x3.
        Invalid{"obstacles_block_every_start", "width: 3 height: 3 num_uavs: 4 num_obstacles: 5",
                "num_obstacles"},
        Invalid{"max_visits_0", "max_visits: 0", "max_visits"},
        Invalid{"max_steps_negative", "max_steps: -1", "max_steps"},
        Invalid{"condition_min_above_max", "condition_min: 0.9 condition_max: 0.3",
                "condition_min"},
        Invalid{"condition_min_negative", "condition_min: -0.1", "condition_min"},
        Invalid{"condition_max_above_1", "condition_max: 1.5", "condition_max"},
        Invalid{"r_new_inf", "r_new: inf", "r_new"},
        Invalid{"r_fail_base_inf", "r_fail_base: -inf", "r_fail_base"},
        // Dynamics: wear in whole hundredths 0..100, wearout_max 0..1 in
        // hundredths, probabilities 0..1, last steps >= 0.
        Invalid{"wear_head_negative", "wear_head: -1", "wear_head"},
        Invalid{"wear_cross_101", "wear_cross: 101", "wear_cross"},
        Invalid{"wear_tail_101", "wear_tail: 101", "wear_tail"},
        Invalid{"wearout_max_3_decimals", "wearout_max: 0.255", "wearout_max"},
        Invalid{"wearout_max_above_1", "wearout_max: 1.01", "wearout_max"},
        Invalid{"r_wearout_inf", "r_wearout: inf", "r_wearout"},
        Invalid{"sudden_failure_prob_negative", "sudden_failure_prob: -0.1", "sudden_failure_prob"},
        Invalid{"sudden_failure_last_step_negative", "sudden_failure_last_step: -1",
                "sudden_failure_last_step"},
        Invalid{"wind_shift_prob_above_1", "wind_shift_prob: 1.5", "wind_shift_prob"},
        Invalid{"wind_shift_last_step_negative", "wind_shift_last_step: -2",
                "wind_shift_last_step"}),
    [](const ::testing::TestParamInfo<Invalid>& info) { return std::string(info.param.name); });

// Every real-valued field refuses NaN.
class ScenarioRejectsNan : public ::testing::TestWithParam<const char*> {};

TEST_P(ScenarioRejectsNan, NamingTheField) {
  expect_refused(std::string(GetParam()) + ": nan", GetParam());
}

INSTANTIATE_TEST_SUITE_P(EveryRealField, ScenarioRejectsNan,
                         ::testing::Values("condition_min", "good_condition", "r_revisit", "r_coop",
                                           "r_usage_good_aligned", "r_usage_good_cross",
                                           "r_usage_bad_aligned", "r_usage_bad_cross", "r_complete",
                                           "wearout_max", "sudden_failure_prob", "wind_shift_prob"),
                         [](const ::testing::TestParamInfo<const char*>& info) {
                           return std::string(info.param);
                         });

}  // namespace
}  // namespace swarmrl::env
