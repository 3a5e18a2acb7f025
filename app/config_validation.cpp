#include "app/config_validation.h"

#include <cmath>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "env/scenario.h"
#include "learner/actor_critic.h"
#include "learner/memory_estimate.h"
#include "learner/memory_limit.h"
#include "learner/trainer.h"
#include "runtime/security/identity_check.h"
#include "runtime/security/security_error.h"
#include "runtime/transport/topics.h"

namespace swarmrl::cli {
namespace {

std::string number(double v) {
  std::string s = std::to_string(v);
  s.erase(s.find_last_not_of('0') + 1);
  if (!s.empty() && s.back() == '.') s.pop_back();
  return s;
}

void require_range(const char* field, long long value, long long lo, long long hi) {
  if (value < lo || value > hi) {
    throw std::invalid_argument(std::string(field) + ": " + std::to_string(value) + "; expected " +
                                std::to_string(lo) + " to " + std::to_string(hi));
  }
}

void validate_trainer(const pb::TrainerConfig& t) {
  require_range("trainer.iterations", t.iterations(), 0, 1'000'000'000);
  if (!std::isfinite(t.time_budget_s()) || t.time_budget_s() < 0) {
    throw std::invalid_argument("trainer.time_budget_s: " + number(t.time_budget_s()) +
                                "; expected a number of seconds >= 0 (0: no limit)");
  }
  if (t.timesteps_total() < 0) {
    throw std::invalid_argument("trainer.timesteps_total: " + std::to_string(t.timesteps_total()) +
                                "; expected a number of agent-steps >= 0 (0: no limit)");
  }
  if (t.iterations() == 0 && t.time_budget_s() <= 0 && t.timesteps_total() == 0) {
    throw std::invalid_argument(
        "trainer.iterations is 0 (no limit) and no time or agent-step budget: the run would never "
        "stop; set --iterations N, --time-budget SEC or --timesteps N");
  }
  require_range("trainer.max_policy_lag", t.max_policy_lag(), 0, 1000);
  require_range("trainer.learner_threads", t.learner_threads(), 1, 2);
  require_range("trainer.checkpoint_every", t.checkpoint_every(), 1, 1'000'000'000);
  require_range("trainer.keep_checkpoints", t.keep_checkpoints(), 1, 1000);
  require_range("trainer.eval_episodes", t.eval_episodes(), 0, 1'000'000);
  require_range("trainer.best_window_episodes", t.best_window_episodes(), 1, 100'000);
}

void validate_actor(const pb::ActorConfig& a) {
  require_range("actor.num_envs", a.num_envs(), 1, 4096);
  require_range("actor.fragment_length", a.fragment_length(), 1, 100000);
  require_range("actor.num_actors", a.num_actors(), 1, 256);
}

void validate_transport(const pb::TransportConfig& t) {
  require_range("transport.domain", t.domain(), 0, 232);
  if (!(t.liveliness_lease_s() > 0) || !std::isfinite(t.liveliness_lease_s())) {
    throw std::invalid_argument("transport.liveliness_lease_s=" + number(t.liveliness_lease_s()) +
                                ": expected > 0 seconds");
  }
  require_range("transport.shm_segment_bytes", t.shm_segment_bytes(), 65536, 1LL << 34);
  if (!t.security_dir().empty()) {
    try {
      security::check_swarm_dir(t.security_dir());
    } catch (const security::SecurityError& e) {
      throw std::invalid_argument("transport.security_dir='" + t.security_dir() + "': " + e.what());
    }
  }
}

void validate_mission(const pb::MissionConfig& m) {
  const auto seconds = [](const char* name, double value, double max) {
    if (!(value > 0 && value <= max)) {
      throw std::invalid_argument(std::string(name) + "=" + number(value) +
                                  ": expected seconds in (0, " + number(max) + "]");
    }
  };
  seconds("mission.command_deadline_s", m.command_deadline_s(), 3600);
  seconds("mission.join_timeout_s", m.join_timeout_s(), 86400);
  require_range("mission.lost_after_missed", m.lost_after_missed(), 1, 1000);
}

}  // namespace

void validate_config(const pb::Config& resolved) {
  // env and model: their factories are their validators (the model's also
  // checks the mask against the env's observation layout).
  (void)learner::ModelSpec::from_config(resolved);
  (void)learner::PpoParams::from_config(resolved.ppo());
  validate_trainer(resolved.trainer());
  validate_actor(resolved.actor());
  validate_transport(resolved.transport());
  validate_mission(resolved.mission());
}

namespace {

learner::MemoryPlan memory_plan(MemoryRole role) {
  learner::MemoryPlan plan;
  plan.local = role == MemoryRole::kLocalTraining;
  if (!plan.local) {
    const transport::TransportOptions dds;  // the trajectory QoS every backend uses
    using transport::Endpoint;
    plan.learner_fragments_in_flight =
        transport::topic_qos(transport::TopicKind::trajectories, Endpoint::reader, dds).max_samples;
    plan.actor_fragments_in_flight =
        transport::topic_qos(transport::TopicKind::trajectories, Endpoint::writer, dds).max_samples;
  }
  return plan;
}

}  // namespace

void check_memory(const pb::Config& resolved, MemoryRole role) {
  if (role == MemoryRole::kNone) return;
  const auto limit = learner::available_memory();
  if (!limit) return;  // nothing to check against (no /proc): the run decides
  const learner::MemoryEstimate e =
      learner::estimate_memory(resolved, learner::ModelSpec::from_config(resolved), memory_plan(role));
  std::int64_t needed = e.total();
  std::string what = "the learner and " + std::to_string(e.num_actors) + " actor(s)";
  if (role == MemoryRole::kLearner) {
    needed = e.learner.total();
    what = "the learner";
  } else if (role == MemoryRole::kActor) {
    needed = e.actor.total();
    what = "the actor";
  }
  if (needed <= limit->bytes) return;
  // The largest term says what to lower.
  std::vector<std::pair<std::int64_t, std::string>> terms = {
      {e.learner.batch_fragments + e.learner.train_batch,
       "the train batch of " + std::to_string(e.learner.batch_transitions) +
           " transitions (ppo.train_batch_size, ppo.count_steps_by)"},
      {e.learner.fragments_in_flight, "the learner's fragments in flight (actor.num_envs, actor.fragment_length)"},
      {e.learner.network + e.learner.adam + e.learner.checkpoint, "the network and its Adam state (model.hidden_sizes)"},
      {e.learner.minibatch, "the minibatch workspaces (ppo.minibatch_size)"},
      {e.num_actors * e.actor.total(), "the actors (actor.num_actors, actor.num_envs, actor.fragment_length)"}};
  if (role == MemoryRole::kActor) terms = {{e.actor.total(), "the actor (actor.num_envs, actor.fragment_length)"}};
  if (role == MemoryRole::kLearner) terms.pop_back();
  const auto largest = std::max_element(terms.begin(), terms.end());
  throw std::invalid_argument("this config needs about " + learner::format_bytes(needed) + " of memory for " + what +
                              ", more than the " + learner::format_bytes(limit->bytes) + " available (" +
                              limit->source + "); the largest part is " + learner::format_bytes(largest->first) +
                              " for " + largest->second);
}

}  // namespace swarmrl::cli
