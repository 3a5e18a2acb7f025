// resolve_config (app/config_options.h) and validate_config
// (app/config_validation.h), in-process: the file, then every --set in order,
// then the command's own flags, then defaults, then one validation whose
// message names the refused field and what was expected.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <vector>

#include "app/config_options.h"
#include "app/config_validation.h"
#include "idl/config_io.h"
#include "tests/common/files.h"

namespace swarmrl::cli {
namespace {

pb::Config resolve(const std::vector<std::string>& overrides, const ConfigAdjustment& adjust = {}) {
  return resolve_config(ConfigOptions{"", overrides}, adjust);
}

// The message resolve_config throws for these --set values; "" if accepted.
std::string refusal(const std::vector<std::string>& overrides) {
  try {
    resolve(overrides);
  } catch (const std::exception& e) {
    return e.what();
  }
  return "";
}

TEST(ResolveConfig, FillsEveryDefault) {
  const pb::Config c = resolve({});
  EXPECT_TRUE(c.env().has_width());
  EXPECT_EQ(c.env().width(), 10);
  EXPECT_TRUE(c.actor().has_num_envs());
  EXPECT_EQ(c.actor().num_envs(), 8);
  EXPECT_TRUE(c.trainer().has_iterations());
  EXPECT_EQ(c.trainer().iterations(), 100);
  EXPECT_TRUE(c.transport().has_shm_segment_bytes());
  EXPECT_EQ(c.model().hidden_sizes_size(), 2);
  EXPECT_EQ(c.model().hidden_sizes(0), 256);
  // Nothing is left to fill: resolving again changes nothing.
  pb::Config again = c;
  config::resolve_defaults(again);
  EXPECT_EQ(config::to_text(again), config::to_text(c));
}

TEST(ResolveConfig, AppliesEverySetInOrderAfterTheFile) {
  const testing::ScratchDir dir("config_resolution");
  testing::spit(dir.file("c.pbtxt"), "env { width: 6 height: 7 }\nactor { num_envs: 3 }\n");
  const pb::Config c = resolve_config(
      ConfigOptions{dir.file("c.pbtxt"), {"env.width=5", "actor.num_envs=4", "env.width=8"}});
  EXPECT_EQ(c.env().width(), 8);       // the last --set of a field wins
  EXPECT_EQ(c.actor().num_envs(), 4);  // --set over the file
  EXPECT_EQ(c.env().height(), 7);      // the file where no --set says otherwise
}

TEST(ResolveConfig, TheCommandsFlagsComeAfterSetAndBeforeDefaults) {
  bool saw_set = false, saw_default = true;
  const pb::Config c = resolve({"trainer.iterations=5"}, [&](pb::Config& config) {
    saw_set = config.trainer().iterations() == 5;
    saw_default = config.actor().has_num_envs();
    config.mutable_trainer()->set_iterations(9);
  });
  EXPECT_TRUE(saw_set);
  EXPECT_FALSE(saw_default);
  EXPECT_EQ(c.trainer().iterations(), 9);
}

TEST(ResolveConfig, TheAdjustedConfigIsValidatedToo) {
  EXPECT_THROW(resolve({}, [](pb::Config& c) { c.mutable_actor()->set_num_envs(0); }),
               std::invalid_argument);
}

TEST(ResolveConfig, AnUnknownFieldIsNamed) {
  const std::string message = refusal({"actor.num_env=3"});
  EXPECT_NE(message.find("num_env"), std::string::npos) << message;
}

TEST(ResolveConfig, AGoodConfigPasses) {
  EXPECT_EQ(refusal({"actor.num_envs=4096", "actor.num_actors=256", "transport.domain=232",
                     "trainer.iterations=0", "trainer.time_budget_s=60"}),
            "");
  EXPECT_NO_THROW(validate_config(resolve({})));
}

// Every config the project ships resolves and validates as it is: a typo in
// one of them would otherwise show only when a user runs it.
TEST(ResolveConfig, EveryShippedConfigPasses) {
  const std::filesystem::path dir = std::filesystem::path(SWARMRL_SOURCE_DIR) / "configs";
  int checked = 0;
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    if (entry.path().extension() != ".pbtxt") continue;
    EXPECT_NO_THROW(resolve_config(ConfigOptions{entry.path().string(), {}})) << entry.path();
    ++checked;
  }
  EXPECT_GE(checked, 6);  // paper, quickstart, unmasked, dynamic, dynamic_train, swarm
}

// Issue 12, part 3: the unmasked config may tune the learner and r_complete,
// the one reward parameter part 3 lists, not the paper's mission or its other
// rewards (the crash penalty included).
TEST(ResolveConfig, TheUnmaskedConfigKeepsThePapersMission) {
  const std::string dir = std::string(SWARMRL_SOURCE_DIR) + "/configs/";
  const pb::Config paper = resolve_config(ConfigOptions{dir + "paper.pbtxt", {}});
  const pb::Config unmasked = resolve_config(ConfigOptions{dir + "unmasked.pbtxt", {}});
  EXPECT_EQ(paper.model().action_mask(), pb::ModelConfig::NO_MASK);
  EXPECT_EQ(unmasked.model().action_mask(), pb::ModelConfig::NO_MASK);
  pb::Config paper_env, unmasked_env;
  *paper_env.mutable_env() = paper.env();
  paper_env.mutable_env()->set_r_complete(unmasked.env().r_complete());
  *unmasked_env.mutable_env() = unmasked.env();
  EXPECT_EQ(config::to_text(unmasked_env), config::to_text(paper_env));
}

// Issue 28, part 1: the swarm config flies configs/dynamic.pbtxt's dynamics
// (wear, wear-out, a sudden failure, wind shifts) with 8 UAVs on 20x20, 12
// obstacles and the LOCAL observation.
TEST(ResolveConfig, TheSwarmConfigKeepsTheDynamicRules) {
  const std::string dir = std::string(SWARMRL_SOURCE_DIR) + "/configs/";
  const pb::Config dynamic = resolve_config(ConfigOptions{dir + "dynamic.pbtxt", {}});
  const pb::Config swarm = resolve_config(ConfigOptions{dir + "swarm.pbtxt", {}});
  const auto& d = dynamic.env();
  const auto& s = swarm.env();
  EXPECT_EQ(s.num_uavs(), 8);
  EXPECT_EQ(s.width(), 20);
  EXPECT_EQ(s.height(), 20);
  EXPECT_EQ(s.num_obstacles(), 12);
  EXPECT_EQ(s.observation(), pb::LOCAL);
  EXPECT_EQ(s.wear_head(), d.wear_head());
  EXPECT_EQ(s.wear_cross(), d.wear_cross());
  EXPECT_EQ(s.wear_tail(), d.wear_tail());
  EXPECT_EQ(s.wearout_max(), d.wearout_max());
  EXPECT_EQ(s.r_wearout(), d.r_wearout());
  EXPECT_EQ(s.sudden_failure_prob(), d.sudden_failure_prob());
  EXPECT_EQ(s.wind_shift_prob(), d.wind_shift_prob());
  EXPECT_EQ(s.condition_min(), d.condition_min());
  EXPECT_EQ(s.good_condition(), d.good_condition());
  EXPECT_GT(s.sudden_failure_prob(), 0);
  EXPECT_GT(s.wind_shift_prob(), 0);
}

struct BadValue {
  const char* name;
  std::vector<std::string> overrides;
  std::vector<std::string> message_parts;  // field, value and what was expected
};

class RefusedValue : public ::testing::TestWithParam<BadValue> {};

TEST_P(RefusedValue, NamesTheFieldAndTheExpectedRange) {
  const std::string message = refusal(GetParam().overrides);
  ASSERT_FALSE(message.empty()) << "accepted";
  for (const std::string& part : GetParam().message_parts) {
    EXPECT_NE(message.find(part), std::string::npos) << "'" << part << "' missing in: " << message;
  }
}

// validate_config itself, on a resolved config: what every process accepts.
TEST_P(RefusedValue, ByTheValidatorAlone) {
  pb::Config c;
  for (const auto& o : GetParam().overrides) config::apply_override(c, o);
  config::resolve_defaults(c);
  EXPECT_ANY_THROW(validate_config(c));
}

INSTANTIATE_TEST_SUITE_P(
    EverySection, RefusedValue,
    ::testing::Values(
        BadValue{"num_envs_0", {"actor.num_envs=0"}, {"actor.num_envs", "0", "expected 1 to 4096"}},
        BadValue{"num_envs_4097",
                 {"actor.num_envs=4097"},
                 {"actor.num_envs", "4097", "expected 1 to 4096"}},
        BadValue{"fragment_length_0",
                 {"actor.fragment_length=0"},
                 {"actor.fragment_length", "expected 1 to 100000"}},
        BadValue{"fragment_length_huge",
                 {"actor.fragment_length=100001"},
                 {"actor.fragment_length", "100001"}},
        BadValue{"num_actors_0", {"actor.num_actors=0"}, {"actor.num_actors", "expected 1 to 256"}},
        BadValue{"num_actors_257",
                 {"actor.num_actors=257"},
                 {"actor.num_actors", "257", "expected 1 to 256"}},
        BadValue{"iterations_negative",
                 {"trainer.iterations=-1"},
                 {"trainer.iterations", "-1", "expected 0 to"}},
        BadValue{"time_budget_negative",
                 {"trainer.time_budget_s=-5"},
                 {"trainer.time_budget_s", "-5", ">= 0"}},
        BadValue{"time_budget_nan",
                 {"trainer.time_budget_s=nan"},
                 {"trainer.time_budget_s", "expected"}},
        BadValue{"never_stops",
                 {"trainer.iterations=0"},
                 {"trainer.iterations", "--time-budget", "--timesteps"}},
        BadValue{"timesteps_negative",
                 {"trainer.timesteps_total=-1"},
                 {"trainer.timesteps_total", "-1", ">= 0"}},
        BadValue{"max_policy_lag_1001",
                 {"trainer.max_policy_lag=1001"},
                 {"trainer.max_policy_lag", "expected 0 to 1000"}},
        BadValue{"learner_threads_3",
                 {"trainer.learner_threads=3"},
                 {"trainer.learner_threads", "3", "expected 1 to 2"}},
        BadValue{"learner_threads_0",
                 {"trainer.learner_threads=0"},
                 {"trainer.learner_threads", "expected 1 to 2"}},
        BadValue{"checkpoint_every_0",
                 {"trainer.checkpoint_every=0"},
                 {"trainer.checkpoint_every", "expected 1 to"}},
        BadValue{"keep_checkpoints_0",
                 {"trainer.keep_checkpoints=0"},
                 {"trainer.keep_checkpoints", "expected 1 to 1000"}},
        BadValue{"best_window_0",
                 {"trainer.best_window_episodes=0"},
                 {"trainer.best_window_episodes", "expected 1 to 100000"}},
        BadValue{"eval_episodes_negative",
                 {"trainer.eval_episodes=-1"},
                 {"trainer.eval_episodes", "expected 0 to"}},
        BadValue{"domain_233",
                 {"transport.domain=233"},
                 {"transport.domain", "233", "expected 0 to 232"}},
        BadValue{
            "domain_negative", {"transport.domain=-1"}, {"transport.domain", "expected 0 to 232"}},
        BadValue{"lease_0",
                 {"transport.liveliness_lease_s=0"},
                 {"transport.liveliness_lease_s", "expected > 0"}},
        BadValue{"lease_negative",
                 {"transport.liveliness_lease_s=-2"},
                 {"transport.liveliness_lease_s=-2", "> 0"}},
        BadValue{"lease_inf",
                 {"transport.liveliness_lease_s=inf"},
                 {"transport.liveliness_lease_s", "> 0"}},
        BadValue{"shm_tiny",
                 {"transport.shm_segment_bytes=100"},
                 {"transport.shm_segment_bytes", "expected 65536 to"}},
        BadValue{"security_dir_missing",
                 {"transport.security_dir=\"/nonexistent/swarm-keys\""},
                 {"transport.security_dir='/nonexistent/swarm-keys'", "not a directory",
                  "security init"}},
        BadValue{"security_dir_without_governance",
                 {"transport.security_dir=\"/tmp\""},
                 {"transport.security_dir='/tmp'", "identity_ca.pem: missing"}},
        BadValue{"env_num_uavs_65", {"env.num_uavs=65"}, {"env.num_uavs=65", "expected"}}),
    [](const ::testing::TestParamInfo<BadValue>& info) { return std::string(info.param.name); });

}  // namespace
}  // namespace swarmrl::cli
