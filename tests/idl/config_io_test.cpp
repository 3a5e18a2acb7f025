#include "idl/config_io.h"

#include <gtest/gtest.h>

namespace swarmrl::config {
namespace {

TEST(ConfigIo, EmptyConfigResolvesToPaperDefaults) {
  pb::Config config = parse_config("", "empty");
  resolve_defaults(config);
  EXPECT_EQ(config.env().width(), 10);
  EXPECT_EQ(config.env().num_uavs(), 2);
  EXPECT_TRUE(config.env().has_r_fail_base());
  EXPECT_DOUBLE_EQ(config.ppo().lr(), 5e-5);
  ASSERT_EQ(config.model().hidden_sizes_size(), 2);
  EXPECT_EQ(config.model().hidden_sizes(0), 256);
}

TEST(ConfigIo, UnknownFieldNamesSourceLineAndField) {
  try {
    parse_config("env {\n  width: 4\n  wdth: 5\n}\n", "my.pbtxt");
    FAIL() << "expected ConfigError";
  } catch (const ConfigError& e) {
    const std::string message = e.what();
    EXPECT_NE(message.find("my.pbtxt:3:"), std::string::npos) << message;
    EXPECT_NE(message.find("wdth"), std::string::npos) << message;
  }
}

TEST(ConfigIo, OverrideSetsScalarEnumAndList) {
  pb::Config config;
  apply_override(config, "env.num_uavs=3");
  apply_override(config, "env.wind=CONTINUOUS");
  apply_override(config, "model.hidden_sizes=64,32");
  apply_override(config, "ppo.lr=1e-4");
  EXPECT_EQ(config.env().num_uavs(), 3);
  EXPECT_EQ(config.env().wind(), pb::CONTINUOUS);
  ASSERT_EQ(config.model().hidden_sizes_size(), 2);
  EXPECT_EQ(config.model().hidden_sizes(1), 32);
  EXPECT_DOUBLE_EQ(config.ppo().lr(), 1e-4);
}

TEST(ConfigIo, BadOverridesNameWhatWasWrong) {
  pb::Config config;
  EXPECT_THROW(
      {
        try {
          apply_override(config, "env.nope=1");
        } catch (const ConfigError& e) {
          EXPECT_NE(std::string(e.what()).find("'nope'"), std::string::npos);
          throw;
        }
      },
      ConfigError);
  EXPECT_THROW(apply_override(config, "env.width=abc"), ConfigError);
  EXPECT_THROW(apply_override(config, "env.wind=SIDEWAYS"), ConfigError);
  EXPECT_THROW(apply_override(config, "env=3"), ConfigError);
  EXPECT_THROW(apply_override(config, "noequals"), ConfigError);
}

TEST(ConfigIo, HashDependsOnEnvAndModelOnly) {
  pb::Config a;
  pb::Config b;
  EXPECT_EQ(config_hash(a), config_hash(b));
  b.mutable_transport()->set_domain(7);
  b.mutable_ppo()->set_lr(1.0);
  EXPECT_EQ(config_hash(a), config_hash(b));
  b.mutable_env()->set_num_uavs(3);
  EXPECT_NE(config_hash(a), config_hash(b));
  pb::Config c;
  c.mutable_env()->set_num_uavs(2);  // explicit default == implicit default
  EXPECT_EQ(config_hash(a), config_hash(c));
}

TEST(ConfigIo, ResolvedTextRoundTrips) {
  pb::Config config;
  apply_override(config, "env.width=7");
  resolve_defaults(config);
  const pb::Config again = parse_config(to_text(config), "resolved");
  EXPECT_EQ(to_text(again), to_text(config));
  EXPECT_EQ(again.env().width(), 7);
}

}  // namespace
}  // namespace swarmrl::config
