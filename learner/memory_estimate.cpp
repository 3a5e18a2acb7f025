#include "learner/memory_estimate.h"

#include <algorithm>
#include <cstdio>

#include "env/scenario.h"
#include "idl/swarmrl.pb.h"
#include "learner/trainer.h"

namespace swarmrl::learner {
namespace {

constexpr std::int64_t kFloat = 4;
// Per-cell arrays of one CoverageEnv (env/coverage_env.h: obstacle 1, count
// 4, base map 4, four unvisited indices 16, three all-cells indices 12 = 37
// bytes), rounded up.
constexpr std::int64_t kEnvBytesPerCell = 40;

// Activations and deltas of one MlpWorkspace (mlp.h) for `batch` samples.
std::int64_t workspace_bytes(const Mlp& mlp, std::int64_t batch) {
  std::int64_t units = 0;
  for (int l = 0; l < mlp.num_layers(); ++l) units += mlp.layer_out(l);
  return 2 * units * batch * kFloat;
}

}  // namespace

std::int64_t fragment_bytes_per_transition(int obs_size, int num_actions) {
  // obs, logits; action, reward, logp, value, bootstrap value (4 bytes each);
  // terminated, truncated (1 byte each).
  return kFloat * (obs_size + num_actions) + 5 * 4 + 2;
}

MemoryEstimate estimate_memory(const pb::Config& resolved, const ModelSpec& spec,
                               const MemoryPlan& plan) {
  const env::Scenario scenario = env::Scenario::from_config(resolved.env());
  const PpoParams ppo = PpoParams::from_config(resolved.ppo());
  const ActorCritic model(spec);
  const std::int64_t d = spec.obs_size;
  const std::int64_t k = spec.num_actions;
  const std::int64_t params = model.num_params();
  const std::int64_t num_actors = std::max(1, resolved.actor().num_actors());
  const std::int64_t num_envs = resolved.actor().num_envs();
  const std::int64_t fragment_length = resolved.actor().fragment_length();
  const std::int64_t agents = num_envs * scenario.num_uavs;  // of one actor
  const std::int64_t per_transition =
      fragment_bytes_per_transition(spec.obs_size, spec.num_actions);
  const std::int64_t fragment_transitions =
      fragment_length * agents;  // at most: every UAV acts every step
  const std::int64_t fragment_bytes = fragment_transitions * per_transition;

  MemoryEstimate e;
  e.num_actors = static_cast<int>(num_actors);
  LearnerMemory& l = e.learner;
  // Fragments come in rounds of one per actor until the batch counts
  // train_batch_size steps (train --local; the sync quota of
  // fragments_per_actor, runtime/training/batch_assembler.h, is no larger).
  // Env steps per fragment are fixed; agent-steps may fall short of
  // fragment_transitions when UAVs crash, so the last round may start just
  // below the target.
  const std::int64_t round_transitions = num_actors * fragment_transitions;
  if (ppo.count_steps_by == StepCount::kEnvSteps) {
    const std::int64_t round_env_steps = num_actors * num_envs * fragment_length;
    l.batch_transitions =
        (ppo.train_batch_size + round_env_steps - 1) / round_env_steps * round_transitions;
  } else {
    l.batch_transitions = ppo.train_batch_size - 1 + round_transitions;
  }
  l.batch_fragments = l.batch_transitions * per_transition;
  // obs, old log-probabilities; actions, logp, values, advantages, targets,
  // shuffle order; the mask's allowed moves.
  l.train_batch = l.batch_transitions * (kFloat * (d + k) + 6 * 4 + 1);
  l.fragments_in_flight = plan.learner_fragments_in_flight * fragment_bytes;
  l.network = 2 * params * kFloat;  // weights, gradient
  l.adam = 2 * params * kFloat;     // m, v
  // Weights, m and v in the Checkpoint message, its payload and the envelope's bytes.
  l.checkpoint = 3 * (3 * params * kFloat);
  // Two halves of a minibatch (learner/trainer.h), each: obs, old
  // log-probabilities, d_logits; actions, old logp, advantages, targets, old
  // values, d_values; allowed moves; both nets' workspaces and a gradient.
  const std::int64_t half = ppo.minibatch_size - ppo.minibatch_size / 2;
  l.minibatch =
      2 * (half * (kFloat * (d + 2 * k) + 6 * 4 + 1) + workspace_bytes(model.policy(), half) +
           workspace_bytes(model.value(), half) + params * kFloat);

  ActorMemory& a = e.actor;
  // Per-cell state of each env, and the batch's observations and final observations.
  a.envs = num_envs * scenario.width * scenario.height * kEnvBytesPerCell + 2 * agents * d * kFloat;
  // obs, logits; logp, values, rewards, bootstrap, actions (4 bytes); acted,
  // terminated, truncated (1 byte); the final observations gathered once.
  a.rollout_buffers = fragment_transitions * (kFloat * (d + k) + 5 * 4 + 3) + agents * d * kFloat;
  // The fragment, and its DDS sample when the actor is a process.
  a.fragment = (plan.local ? 1 : 2) * fragment_bytes;
  a.fragments_in_flight = plan.actor_fragments_in_flight * fragment_bytes;
  // Weights, both nets' workspaces, and the filtered observations.
  a.network = params * kFloat + workspace_bytes(model.policy(), agents) +
              workspace_bytes(model.value(), agents) +
              (spec.observation_filter ? agents * d * kFloat : 0);
  return e;
}

std::string format_bytes(std::int64_t bytes) {
  char buf[32];
  const double b = static_cast<double>(bytes);
  if (b >= 1e9) {
    std::snprintf(buf, sizeof buf, "%.2f GB", b / 1e9);
  } else if (b >= 1e6) {
    std::snprintf(buf, sizeof buf, "%.1f MB", b / 1e6);
  } else {
    std::snprintf(buf, sizeof buf, "%.1f kB", b / 1e3);
  }
  return buf;
}

std::int64_t LearnerMemory::total() const {
  std::int64_t sum = 0;
  visit([&sum](const char*, std::int64_t bytes) { sum += bytes; });
  return sum;
}

std::int64_t ActorMemory::total() const {
  std::int64_t sum = 0;
  visit([&sum](const char*, std::int64_t bytes) { sum += bytes; });
  return sum;
}

std::string resources_json(const MemoryEstimate& e, std::int64_t limit_bytes,
                           const std::string& limit_source) {
  std::string out = "{\n";
  const auto field = [&out](const char* indent, const char* name, std::int64_t v) {
    out += std::string(indent) + "\"" + name + "\": " + std::to_string(v) + ",\n";
  };
  const auto terms = [&](const char* name, const auto& memory) {
    out += std::string("  \"") + name + "\": {\n";
    memory.visit([&](const char* term, std::int64_t bytes) { field("    ", term, bytes); });
    out += "    \"total\": " + std::to_string(memory.total()) + "\n  },\n";
  };
  out += "  \"learner_batch_transitions\": " + std::to_string(e.learner.batch_transitions) + ",\n";
  terms("learner_bytes", e.learner);
  terms("actor_bytes", e.actor);
  field("  ", "num_actors", e.num_actors);
  field("  ", "total_bytes", e.total());
  field("  ", "limit_bytes", limit_bytes);
  out += "  \"limit_source\": \"" + limit_source + "\"\n}\n";
  return out;
}

}  // namespace swarmrl::learner
