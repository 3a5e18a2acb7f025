#include "scenario.h"

#include <gtest/gtest.h>

#include <functional>
#include <limits>
#include <string>

namespace swarmrl::env {
namespace {

TEST(Scenario, PaperDefaults) {
  const Scenario s = Scenario::paper();
  EXPECT_EQ(s.width, 10);
  EXPECT_EQ(s.height, 10);
  EXPECT_EQ(s.num_uavs, 2);
  EXPECT_EQ(s.num_obstacles, 3);
  EXPECT_EQ(s.max_visits, 10);
  EXPECT_EQ(s.max_steps, 200);  // 0 resolves to 2 * w * h
  EXPECT_DOUBLE_EQ(s.condition_min, 0.1);
  EXPECT_DOUBLE_EQ(s.condition_max, 1.0);
  EXPECT_DOUBLE_EQ(s.good_condition, 0.5);
  EXPECT_EQ(s.wind, WindMode::Cardinal);
  EXPECT_DOUBLE_EQ(s.r_new, 1);
  EXPECT_DOUBLE_EQ(s.r_revisit, -1);
  EXPECT_DOUBLE_EQ(s.r_coop, 1);
  EXPECT_DOUBLE_EQ(s.r_usage_good_aligned, 1);
  EXPECT_DOUBLE_EQ(s.r_usage_good_cross, -5);
  EXPECT_DOUBLE_EQ(s.r_usage_bad_aligned, -1);
  EXPECT_DOUBLE_EQ(s.r_usage_bad_cross, 5);
  EXPECT_DOUBLE_EQ(s.r_fail_base, -100);
  EXPECT_DOUBLE_EQ(s.r_complete, 0);
  EXPECT_EQ(s.obs_size(), 135);
}

TEST(Scenario, ReadsEveryField) {
  pb::EnvConfig c;
  c.set_width(7);
  c.set_height(5);
  c.set_num_uavs(4);
  c.set_num_obstacles(2);
  c.set_max_visits(3);
  c.set_max_steps(17);
  c.set_condition_min(0.2);
  c.set_condition_max(0.8);
  c.set_good_condition(0.6);
  c.set_wind(pb::CONTINUOUS);
  c.set_r_new(2);
  c.set_r_revisit(-2);
  c.set_r_coop(0.5);
  c.set_r_usage_good_aligned(3);
  c.set_r_usage_good_cross(-3);
  c.set_r_usage_bad_aligned(-4);
  c.set_r_usage_bad_cross(4);
  c.set_r_fail_base(-50);
  c.set_r_complete(10);
  const Scenario s = Scenario::from_config(c);
  EXPECT_EQ(s.width, 7);
  EXPECT_EQ(s.height, 5);
  EXPECT_EQ(s.num_uavs, 4);
  EXPECT_EQ(s.num_obstacles, 2);
  EXPECT_EQ(s.max_visits, 3);
  EXPECT_EQ(s.max_steps, 17);
  EXPECT_DOUBLE_EQ(s.condition_min, 0.2);
  EXPECT_DOUBLE_EQ(s.condition_max, 0.8);
  EXPECT_DOUBLE_EQ(s.good_condition, 0.6);
  EXPECT_EQ(s.wind, WindMode::Continuous);
  EXPECT_DOUBLE_EQ(s.r_new, 2);
  EXPECT_DOUBLE_EQ(s.r_revisit, -2);
  EXPECT_DOUBLE_EQ(s.r_coop, 0.5);
  EXPECT_DOUBLE_EQ(s.r_usage_good_aligned, 3);
  EXPECT_DOUBLE_EQ(s.r_usage_good_cross, -3);
  EXPECT_DOUBLE_EQ(s.r_usage_bad_aligned, -4);
  EXPECT_DOUBLE_EQ(s.r_usage_bad_cross, 4);
  EXPECT_DOUBLE_EQ(s.r_fail_base, -50);
  EXPECT_DOUBLE_EQ(s.r_complete, 10);
  EXPECT_EQ(s.obs_size(), 35 + 31 + 12);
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

struct Invalid {
  const char* name;
  std::function<void(pb::EnvConfig&)> set;
  const char* field;
};

class ScenarioRejects : public ::testing::TestWithParam<Invalid> {};

TEST_P(ScenarioRejects, NamingTheField) {
  pb::EnvConfig c;
  GetParam().set(c);
  try {
    Scenario::from_config(c);
    FAIL() << "accepted " << GetParam().name;
  } catch (const ScenarioError& e) {
    const std::string message = e.what();
    EXPECT_NE(message.find(std::string("env.") + GetParam().field + "="), std::string::npos)
        << message;
    EXPECT_NE(message.find("expected"), std::string::npos) << message;
  }
}

const double kNan = std::numeric_limits<double>::quiet_NaN();
const double kInf = std::numeric_limits<double>::infinity();

INSTANTIATE_TEST_SUITE_P(
    EveryField, ScenarioRejects,
    ::testing::Values(
        Invalid{"num_uavs_0", [](pb::EnvConfig& c) { c.set_num_uavs(0); }, "num_uavs"},
        Invalid{"num_uavs_5", [](pb::EnvConfig& c) { c.set_num_uavs(5); }, "num_uavs"},
        Invalid{"width_0", [](pb::EnvConfig& c) { c.set_width(0); }, "width"},
        Invalid{"width_negative", [](pb::EnvConfig& c) { c.set_width(-3); }, "width"},
        Invalid{"width_huge", [](pb::EnvConfig& c) { c.set_width(100000); }, "width"},
        Invalid{"height_0", [](pb::EnvConfig& c) { c.set_height(0); }, "height"},
        Invalid{"more_uavs_than_cells",
                [](pb::EnvConfig& c) {
                  c.set_width(1);
                  c.set_height(1);
                  c.set_num_obstacles(0);
                },
                "num_uavs"},
        Invalid{"obstacles_negative", [](pb::EnvConfig& c) { c.set_num_obstacles(-1); },
                "num_obstacles"},
        Invalid{"obstacles_fill_grid", [](pb::EnvConfig& c) { c.set_num_obstacles(99); },
                "num_obstacles"},
        Invalid{"obstacles_disconnect_free_space",
                [](pb::EnvConfig& c) { c.set_num_obstacles(70); }, "num_obstacles"},
        Invalid{"obstacles_block_every_start",
                [](pb::EnvConfig& c) {
                  // 4 connected free cells cannot reach all four sides of 3x3.
                  c.set_width(3);
                  c.set_height(3);
                  c.set_num_uavs(4);
                  c.set_num_obstacles(5);
                },
                "num_obstacles"},
        Invalid{"max_visits_0", [](pb::EnvConfig& c) { c.set_max_visits(0); }, "max_visits"},
        Invalid{"max_steps_negative", [](pb::EnvConfig& c) { c.set_max_steps(-1); },
                "max_steps"},
        Invalid{"condition_min_above_max",
                [](pb::EnvConfig& c) {
                  c.set_condition_min(0.9);
                  c.set_condition_max(0.3);
                },
                "condition_min"},
        Invalid{"condition_min_negative", [](pb::EnvConfig& c) { c.set_condition_min(-0.1); },
                "condition_min"},
        Invalid{"condition_max_above_1", [](pb::EnvConfig& c) { c.set_condition_max(1.5); },
                "condition_max"},
        Invalid{"condition_min_nan", [](pb::EnvConfig& c) { c.set_condition_min(kNan); },
                "condition_min"},
        Invalid{"good_condition_nan", [](pb::EnvConfig& c) { c.set_good_condition(kNan); },
                "good_condition"},
        Invalid{"r_new_inf", [](pb::EnvConfig& c) { c.set_r_new(kInf); }, "r_new"},
        Invalid{"r_revisit_nan", [](pb::EnvConfig& c) { c.set_r_revisit(kNan); }, "r_revisit"},
        Invalid{"r_coop_nan", [](pb::EnvConfig& c) { c.set_r_coop(kNan); }, "r_coop"},
        Invalid{"r_usage_good_aligned_nan",
                [](pb::EnvConfig& c) { c.set_r_usage_good_aligned(kNan); },
                "r_usage_good_aligned"},
        Invalid{"r_usage_good_cross_nan", [](pb::EnvConfig& c) { c.set_r_usage_good_cross(kNan); },
                "r_usage_good_cross"},
        Invalid{"r_usage_bad_aligned_nan",
                [](pb::EnvConfig& c) { c.set_r_usage_bad_aligned(kNan); }, "r_usage_bad_aligned"},
        Invalid{"r_usage_bad_cross_nan", [](pb::EnvConfig& c) { c.set_r_usage_bad_cross(kNan); },
                "r_usage_bad_cross"},
        Invalid{"r_fail_base_inf", [](pb::EnvConfig& c) { c.set_r_fail_base(-kInf); },
                "r_fail_base"},
        Invalid{"r_complete_nan", [](pb::EnvConfig& c) { c.set_r_complete(kNan); },
                "r_complete"}),
    [](const ::testing::TestParamInfo<Invalid>& info) { return std::string(info.param.name); });

}  // namespace
}  // namespace swarmrl::env
