#include "actor/rollout_worker.h"

#include <algorithm>
#include <cstring>

#include "learner/categorical.h"

namespace swarmrl::actor {

RolloutWorker::RolloutWorker(const env::Scenario& scenario, const learner::ModelSpec& spec,
                             const RolloutConfig& config)
    : scenario_(scenario),
      config_(config),
      batch_(std::make_unique<env::EnvBatch>(scenario, config.num_envs, config.seed,
                                             static_cast<std::uint64_t>(config.actor_id))),
      model_(spec, config.num_envs * scenario.num_uavs),
      rng_(env::derive_seed(config.seed, static_cast<std::uint64_t>(config.actor_id), 0xAC7)) {
  const std::size_t n = static_cast<std::size_t>(config.fragment_length) * batch_->num_agents();
  const std::size_t d = batch_->obs_size();
  const std::size_t k = spec.num_actions;
  obs_.resize(n * d);
  logits_.resize(n * k);
  logp_.resize(n);
  values_.resize(n);
  rewards_.resize(n);
  bootstrap_.resize(n);
  actions_.resize(n);
  acted_.resize(n);
  terminated_.resize(n);
  truncated_.resize(n);
  gather_obs_.resize(static_cast<std::size_t>(batch_->num_agents()) * d);
  gather_index_.reserve(batch_->num_agents());
}

void RolloutWorker::set_weights(std::span<const float> weights, std::int64_t version) {
  model_.set_weights(weights, version);
}

void RolloutWorker::set_weights(const float* weights, std::int64_t count, std::int64_t version) {
  model_.set_weights(weights, count, version);
}

void RolloutWorker::restart_envs(std::uint64_t epoch) {
  batch_ = std::make_unique<env::EnvBatch>(scenario_, config_.num_envs,
                                           env::derive_seed(config_.seed, 0xE90C, epoch),
                                           static_cast<std::uint64_t>(config_.actor_id));
}

void RolloutWorker::sample(learner::TrajectoryFragment& out) {
  env::EnvBatch& batch = *batch_;
  const int agents = batch.num_agents();
  const int d = batch.obs_size();
  const int k = model_.model().spec().num_actions;
  const int steps = config_.fragment_length;

  out.clear();
  out.policy_version = model_.version();
  out.actor_id = config_.actor_id;
  out.sequence = sequence_++;
  out.obs_size = d;
  out.num_actions = k;

  float log_probs[16];
  for (int t = 0; t < steps; ++t) {
    const std::size_t row = static_cast<std::size_t>(t) * agents;
    float* obs = obs_.data() + row * d;
    std::memcpy(obs, batch.observations(), sizeof(float) * agents * d);
    model_.evaluate(obs, agents);
    std::memcpy(logits_.data() + row * k, model_.logits(), sizeof(float) * agents * k);
    std::memcpy(values_.data() + row, model_.values(), sizeof(float) * agents);
    const std::uint8_t* active = batch.active();
    for (int a = 0; a < agents; ++a) {
      if (!active[a]) {
        actions_[row + a] = 0;
        logp_[row + a] = 0.0f;
        continue;
      }
      learner::log_softmax(logits_.data() + (row + a) * k, k, log_probs);
      const int action = learner::sample_action(log_probs, k, rng_);
      actions_[row + a] = action;
      logp_[row + a] = log_probs[action];
    }

    batch.step(actions_.data() + row);
    out.env_steps += batch.num_envs();
    std::memcpy(rewards_.data() + row, batch.rewards(), sizeof(float) * agents);
    std::memcpy(acted_.data() + row, batch.acted(), agents);
    std::memcpy(terminated_.data() + row, batch.terminated(), agents);
    std::memcpy(truncated_.data() + row, batch.truncated(), agents);
    std::fill_n(bootstrap_.data() + row, agents, 0.0f);
    if (config_.max_steps_terminal) {
      for (int a = 0; a < agents; ++a) {
        terminated_[row + a] |= truncated_[row + a];
        truncated_[row + a] = 0;
      }
    }

    // MAX_STEPS: bootstrap from V(final observation), one batched pass.
    gather_index_.clear();
    for (int a = 0; a < agents; ++a) {
      if (truncated_[row + a]) {
        std::memcpy(gather_obs_.data() + gather_index_.size() * d,
                    batch.final_observations() + static_cast<std::size_t>(a) * d,
                    sizeof(float) * d);
        gather_index_.push_back(a);
      }
    }
    if (!gather_index_.empty()) {
      model_.evaluate(gather_obs_.data(), static_cast<int>(gather_index_.size()));
      for (std::size_t i = 0; i < gather_index_.size(); ++i) {
        bootstrap_[row + gather_index_[i]] = model_.values()[i];
      }
    }
    for (const env::EpisodeSummary& e : batch.finished()) {
      const env::WindLoadCounts& w = e.wind_load;
      out.episodes.push_back({e.episode_return, e.length, e.reason == env::EndReason::Complete,
                              e.coverage, e.crashed_uavs, static_cast<int>(w.total(w.bad)),
                              static_cast<int>(w.cross(w.bad)), static_cast<int>(w.total(w.good)),
                              static_cast<int>(w.cross(w.good))});
    }
  }

  // Agents still flying when the fragment ends: cut, bootstrap from V(obs now).
  model_.evaluate(batch.observations(), agents);
  const std::size_t last = static_cast<std::size_t>(steps - 1) * agents;
  for (int a = 0; a < agents; ++a) {
    if (acted_[last + a] && !terminated_[last + a] && !truncated_[last + a]) {
      truncated_[last + a] = 1;
      bootstrap_[last + a] = model_.values()[a];
    }
  }

  // Agent-major order: each agent's transitions contiguous, in time order.
  out.reserve(static_cast<std::size_t>(steps) * agents);
  for (int a = 0; a < agents; ++a) {
    for (int t = 0; t < steps; ++t) {
      const std::size_t i = static_cast<std::size_t>(t) * agents + a;
      if (!acted_[i]) continue;
      out.push(obs_.data() + i * d, actions_[i], rewards_[i], logp_[i], logits_.data() + i * k,
               values_[i], terminated_[i] != 0, truncated_[i] != 0, bootstrap_[i]);
    }
  }
}

}  // namespace swarmrl::actor
