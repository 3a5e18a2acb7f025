// from_wire moves the big sequences out of the (scratch) wire sample: the
// reader's scratch sample is refilled by the next take anyway.
#include "convert.h"

#include <utility>

namespace swarmrl::fastdds {

void to_wire(const transport::PolicyWeights& in, wire::PolicyWeights& out) {
  out.run_id(in.run_id);
  out.config_hash(in.config_hash);
  out.policy_version(in.policy_version);
  out.checksum(in.checksum);
  out.iteration(in.iteration);
  out.params(in.params);
}

void from_wire(wire::PolicyWeights& in, transport::PolicyWeights& out) {
  out.run_id = in.run_id();
  out.config_hash = in.config_hash();
  out.policy_version = in.policy_version();
  out.checksum = in.checksum();
  out.iteration = in.iteration();
  out.params = std::move(in.params());
}

void to_wire(const transport::TrajectoryFragment& in, wire::TrajectoryFragment& out) {
  out.run_id(in.run_id);
  out.config_hash(in.config_hash);
  out.policy_version(in.policy_version);
  out.actor_id(in.actor_id);
  out.fragment_seq(in.fragment_seq);
  out.obs_size(in.obs_size);
  out.num_actions(in.num_actions);
  out.env_steps(in.env_steps);
  out.obs(in.obs);
  out.actions(in.actions);
  out.rewards(in.rewards);
  out.logp(in.logp);
  out.logits(in.logits);
  out.values(in.values);
  out.terminated(in.terminated);
  out.truncated(in.truncated);
  out.bootstrap_values(in.bootstrap_values);
  out.episode_returns(in.episode_returns);
  out.episode_lengths(in.episode_lengths);
  out.episode_complete(in.episode_complete);
  out.episode_coverage(in.episode_coverage);
}

void from_wire(wire::TrajectoryFragment& in, transport::TrajectoryFragment& out) {
  out.run_id = in.run_id();
  out.config_hash = in.config_hash();
  out.policy_version = in.policy_version();
  out.actor_id = in.actor_id();
  out.fragment_seq = in.fragment_seq();
  out.obs_size = in.obs_size();
  out.num_actions = in.num_actions();
  out.env_steps = in.env_steps();
  out.obs = std::move(in.obs());
  out.actions = std::move(in.actions());
  out.rewards = std::move(in.rewards());
  out.logp = std::move(in.logp());
  out.logits = std::move(in.logits());
  out.values = std::move(in.values());
  out.terminated = std::move(in.terminated());
  out.truncated = std::move(in.truncated());
  out.bootstrap_values = std::move(in.bootstrap_values());
  out.episode_returns = std::move(in.episode_returns());
  out.episode_lengths = std::move(in.episode_lengths());
  out.episode_complete = std::move(in.episode_complete());
  out.episode_coverage = std::move(in.episode_coverage());
}

void to_wire(const transport::ActorStatus& in, wire::ActorStatus& out) {
  out.actor_id(in.actor_id);
  out.run_id(in.run_id);
  out.config_hash(in.config_hash);
  out.policy_version(in.policy_version);
  out.steps_total(in.steps_total);
  out.steps_per_s(in.steps_per_s);
  out.policy_lag(in.policy_lag);
  out.num_envs(in.num_envs);
  out.pid(in.pid);
  out.hostname(in.hostname);
  out.state(static_cast<std::uint8_t>(in.state));
}

void from_wire(wire::ActorStatus& in, transport::ActorStatus& out) {
  out.actor_id = in.actor_id();
  out.run_id = in.run_id();
  out.config_hash = in.config_hash();
  out.policy_version = in.policy_version();
  out.steps_total = in.steps_total();
  out.steps_per_s = in.steps_per_s();
  out.policy_lag = in.policy_lag();
  out.num_envs = in.num_envs();
  out.pid = in.pid();
  out.hostname = in.hostname();
  out.state = static_cast<transport::ActorState>(in.state());
}

void to_wire(const transport::TrainingProgress& in, wire::TrainingProgress& out) {
  out.run_id(in.run_id);
  out.config_hash(in.config_hash);
  out.policy_version(in.policy_version);
  out.iteration(in.iteration);
  out.timesteps_total(in.timesteps_total);
  out.episode_reward_mean(in.episode_reward_mean);
  out.episode_len_mean(in.episode_len_mean);
  out.coverage_mean(in.coverage_mean);
  out.steps_per_s(in.steps_per_s);
  out.transport_wait_share(in.transport_wait_share);
  out.alive_actors(in.alive_actors);
  out.dropped_total(in.dropped_total);
  out.version_diff_min(in.version_diff_min);
  out.version_diff_avg(in.version_diff_avg);
  out.version_diff_max(in.version_diff_max);
  out.state(static_cast<std::uint8_t>(in.state));
}

void from_wire(wire::TrainingProgress& in, transport::TrainingProgress& out) {
  out.run_id = in.run_id();
  out.config_hash = in.config_hash();
  out.policy_version = in.policy_version();
  out.iteration = in.iteration();
  out.timesteps_total = in.timesteps_total();
  out.episode_reward_mean = in.episode_reward_mean();
  out.episode_len_mean = in.episode_len_mean();
  out.coverage_mean = in.coverage_mean();
  out.steps_per_s = in.steps_per_s();
  out.transport_wait_share = in.transport_wait_share();
  out.alive_actors = in.alive_actors();
  out.dropped_total = in.dropped_total();
  out.version_diff_min = in.version_diff_min();
  out.version_diff_avg = in.version_diff_avg();
  out.version_diff_max = in.version_diff_max();
  out.state = static_cast<transport::LearnerState>(in.state());
}

void to_wire(const transport::Control& in, wire::Control& out) {
  out.run_id(in.run_id);
  out.config_hash(in.config_hash);
  out.policy_version(in.policy_version);
  out.seq(in.seq);
  out.command(static_cast<std::uint8_t>(in.command));
}

void from_wire(wire::Control& in, transport::Control& out) {
  out.run_id = in.run_id();
  out.config_hash = in.config_hash();
  out.policy_version = in.policy_version();
  out.seq = in.seq();
  out.command = static_cast<transport::ControlCommand>(in.command());
}

}  // namespace swarmrl::fastdds
