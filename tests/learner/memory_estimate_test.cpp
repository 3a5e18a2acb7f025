// The memory estimate's arithmetic on a small config, computed by hand from
// the buffers each term names (learner/memory_estimate.h), and the parsing of
// the limits it is checked against.
#include "learner/memory_estimate.h"

#include <gtest/gtest.h>

#include "idl/config_io.h"
#include "learner/memory_limit.h"

namespace swarmrl::learner {
namespace {

// 5x4 grid, 2 UAVs: obs_size = 20 + 31 + 4 = 55, 4 actions. Policy 55-8-4
// has 484 parameters, value 55-8-1 has 457: 941 in all.
pb::Config small_config() {
  pb::Config c = config::parse_config(
      "env { width: 5 height: 4 num_uavs: 2 num_obstacles: 1 }\n"
      "model { hidden_sizes: [8] }\n"
      "ppo { train_batch_size: 100 minibatch_size: 16 }\n"
      "actor { num_envs: 2 fragment_length: 10 num_actors: 2 }\n",
      "small");
  config::resolve_defaults(c);
  return c;
}

TEST(MemoryEstimate, SmallConfigByHand) {
  const pb::Config c = small_config();
  const ModelSpec spec = ModelSpec::from_config(c);
  ASSERT_EQ(spec.obs_size, 55);
  ASSERT_EQ(ActorCritic(spec).num_params(), 941);
  // One transition: 4 * (55 + 4) floats + 5 scalars of 4 bytes + 2 flags.
  EXPECT_EQ(fragment_bytes_per_transition(55, 4), 258);

  const MemoryEstimate e = estimate_memory(c, spec, MemoryPlan{});
  // Agent-steps: up to 99 counted, then one more round of 2 actors x 2 envs x
  // 2 UAVs x 10 steps = 80 transitions.
  EXPECT_EQ(e.learner.batch_transitions, 179);
  EXPECT_EQ(e.learner.batch_fragments, 179 * 258);
  EXPECT_EQ(e.learner.train_batch, 179 * (4 * 59 + 25));
  EXPECT_EQ(e.learner.fragments_in_flight, 0);
  EXPECT_EQ(e.learner.network, 2 * 941 * 4);
  EXPECT_EQ(e.learner.adam, 2 * 941 * 4);
  EXPECT_EQ(e.learner.checkpoint, 9 * 941 * 4);
  // Two halves of 8 rows, each: 8 x (obs 55 + 2 x 4 floats, 6 scalars, 1
  // byte) + workspaces 2 x (8 + 4) and 2 x (8 + 1) units x 8 samples x 4
  // bytes + a gradient of 941 floats.
  EXPECT_EQ(e.learner.minibatch, 2 * (8 * 277 + 768 + 576 + 941 * 4));
  EXPECT_EQ(e.learner.total(), 156481);

  EXPECT_EQ(e.actor.envs, 2 * 20 * 40 + 2 * 4 * 55 * 4);
  EXPECT_EQ(e.actor.rollout_buffers, 40 * 259 + 4 * 55 * 4);
  EXPECT_EQ(e.actor.fragment, 40 * 258);
  EXPECT_EQ(e.actor.network, 941 * 4 + 2 * 12 * 4 * 4 + 2 * 9 * 4 * 4);
  EXPECT_EQ(e.actor.total(), 29356);
  EXPECT_EQ(e.total(), 156481 + 2 * 29356);
}

TEST(MemoryEstimate, EnvStepsAndDdsFragments) {
  pb::Config c = small_config();
  c.mutable_ppo()->set_count_steps_by(pb::PpoConfig::ENV_STEPS);
  const ModelSpec spec = ModelSpec::from_config(c);
  MemoryPlan dds;
  dds.local = false;
  dds.learner_fragments_in_flight = 32;
  dds.actor_fragments_in_flight = 4;
  const MemoryEstimate e = estimate_memory(c, spec, dds);
  // 40 env steps per round: 3 rounds reach 100, 80 transitions each.
  EXPECT_EQ(e.learner.batch_transitions, 240);
  EXPECT_EQ(e.learner.fragments_in_flight, 32 * 40 * 258);
  EXPECT_EQ(e.actor.fragment, 2 * 40 * 258);  // the fragment and its DDS sample
  EXPECT_EQ(e.actor.fragments_in_flight, 4 * 40 * 258);
}

TEST(MemoryEstimate, HugeBatchIsTerabytes) {
  pb::Config c = small_config();
  c.mutable_ppo()->set_train_batch_size(2000000000);
  const MemoryEstimate e = estimate_memory(c, ModelSpec::from_config(c), MemoryPlan{});
  EXPECT_GT(e.learner.total(), std::int64_t{2000000000} * (258 + 260));
  EXPECT_EQ(format_bytes(e.learner.total()).substr(format_bytes(e.learner.total()).size() - 2),
            "GB");
}

TEST(MemoryEstimate, ResourcesJsonHasEveryTerm) {
  const pb::Config c = small_config();
  const MemoryEstimate e = estimate_memory(c, ModelSpec::from_config(c), MemoryPlan{});
  const std::string json = resources_json(e, 1000, "test");
  for (const char* key :
       {"\"learner_batch_transitions\": 179", "\"train_batch\": 46719", "\"total_bytes\": 215193",
        "\"limit_bytes\": 1000", "\"limit_source\": \"test\"", "\"rollout_buffers\": 11240"}) {
    EXPECT_NE(json.find(key), std::string::npos) << key << " in " << json;
  }
}

TEST(MemoryLimit, ParsesMeminfoAndCgroupFiles) {
  EXPECT_EQ(meminfo_available(
                "MemTotal:       32000000 kB\nMemFree:  100 kB\nMemAvailable:   20819072 kB\n"),
            std::int64_t{20819072} * 1024);
  EXPECT_FALSE(meminfo_available("MemTotal: 1 kB\n").has_value());
  EXPECT_EQ(cgroup_limit("4294967296\n"), std::int64_t{4294967296});
  EXPECT_FALSE(cgroup_limit("max\n").has_value());
  EXPECT_FALSE(cgroup_limit("9223372036854771712\n").has_value());  // v1 "unlimited"
  EXPECT_FALSE(cgroup_limit("lots").has_value());
}

TEST(MemoryLimit, ThisHostHasALimit) {
  const auto limit = available_memory();
  ASSERT_TRUE(limit.has_value());  // Linux: /proc/meminfo is always there
  EXPECT_GT(limit->bytes, 0);
  EXPECT_FALSE(limit->source.empty());
}

}  // namespace
}  // namespace swarmrl::learner
