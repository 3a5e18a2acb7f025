#include "convert.h"

#include <cstdint>
#include <string>
#include <vector>

namespace swarmrl::cyclonedds {

namespace {

// Cyclone's C mapping has no const: the wire struct only aliases `s` for the
// duration of one dds_write(), which reads it.
char* borrow(const std::string& s) { return const_cast<char*>(s.c_str()); }

template <class Seq, class T>
void borrow(const std::vector<T>& v, Seq& seq) {
  seq._maximum = static_cast<std::uint32_t>(v.size());
  seq._length = static_cast<std::uint32_t>(v.size());
  seq._buffer = const_cast<T*>(v.data());
  seq._release = false;
}

template <class Seq, class T>
void copy(const Seq& seq, std::vector<T>& v) {
  if (seq._length == 0 || seq._buffer == nullptr) {
    v.clear();
    return;
  }
  v.assign(seq._buffer, seq._buffer + seq._length);
}

std::string copy(const char* s) { return s ? std::string(s) : std::string(); }

}  // namespace

void to_wire(const transport::PolicyWeights& in, swarmrl_wire_PolicyWeights& out) {
  out.run_id = borrow(in.run_id);
  out.config_hash = in.config_hash;
  out.policy_version = in.policy_version;
  out.checksum = in.checksum;
  out.iteration = in.iteration;
  borrow(in.params, out.params);
}

void from_wire(const swarmrl_wire_PolicyWeights& in, transport::PolicyWeights& out) {
  out.run_id = copy(in.run_id);
  out.config_hash = in.config_hash;
  out.policy_version = in.policy_version;
  out.checksum = in.checksum;
  out.iteration = in.iteration;
  copy(in.params, out.params);
}

void to_wire(const transport::TrajectoryFragment& in, swarmrl_wire_TrajectoryFragment& out) {
  out.run_id = borrow(in.run_id);
  out.config_hash = in.config_hash;
  out.policy_version = in.policy_version;
  out.actor_id = in.actor_id;
  out.fragment_seq = in.fragment_seq;
  out.obs_size = in.obs_size;
  out.num_actions = in.num_actions;
  out.env_steps = in.env_steps;
  borrow(in.obs, out.obs);
  borrow(in.actions, out.actions);
  borrow(in.rewards, out.rewards);
  borrow(in.logp, out.logp);
  borrow(in.logits, out.logits);
  borrow(in.values, out.values);
  borrow(in.terminated, out.terminated);
  borrow(in.truncated, out.truncated);
  borrow(in.bootstrap_values, out.bootstrap_values);
  borrow(in.episode_returns, out.episode_returns);
  borrow(in.episode_lengths, out.episode_lengths);
  borrow(in.episode_complete, out.episode_complete);
  borrow(in.episode_coverage, out.episode_coverage);
}

void from_wire(const swarmrl_wire_TrajectoryFragment& in, transport::TrajectoryFragment& out) {
  out.run_id = copy(in.run_id);
  out.config_hash = in.config_hash;
  out.policy_version = in.policy_version;
  out.actor_id = in.actor_id;
  out.fragment_seq = in.fragment_seq;
  out.obs_size = in.obs_size;
  out.num_actions = in.num_actions;
  out.env_steps = in.env_steps;
  copy(in.obs, out.obs);
  copy(in.actions, out.actions);
  copy(in.rewards, out.rewards);
  copy(in.logp, out.logp);
  copy(in.logits, out.logits);
  copy(in.values, out.values);
  copy(in.terminated, out.terminated);
  copy(in.truncated, out.truncated);
  copy(in.bootstrap_values, out.bootstrap_values);
  copy(in.episode_returns, out.episode_returns);
  copy(in.episode_lengths, out.episode_lengths);
  copy(in.episode_complete, out.episode_complete);
  copy(in.episode_coverage, out.episode_coverage);
}

void to_wire(const transport::ActorStatus& in, swarmrl_wire_ActorStatus& out) {
  out.actor_id = in.actor_id;
  out.run_id = borrow(in.run_id);
  out.config_hash = in.config_hash;
  out.policy_version = in.policy_version;
  out.steps_total = in.steps_total;
  out.steps_per_s = in.steps_per_s;
  out.policy_lag = in.policy_lag;
  out.num_envs = in.num_envs;
  out.pid = in.pid;
  out.hostname = borrow(in.hostname);
  out.state = static_cast<std::uint8_t>(in.state);
}

void from_wire(const swarmrl_wire_ActorStatus& in, transport::ActorStatus& out) {
  out.actor_id = in.actor_id;
  out.run_id = copy(in.run_id);
  out.config_hash = in.config_hash;
  out.policy_version = in.policy_version;
  out.steps_total = in.steps_total;
  out.steps_per_s = in.steps_per_s;
  out.policy_lag = in.policy_lag;
  out.num_envs = in.num_envs;
  out.pid = in.pid;
  out.hostname = copy(in.hostname);
  out.state = static_cast<transport::ActorState>(in.state);
}

void to_wire(const transport::TrainingProgress& in, swarmrl_wire_TrainingProgress& out) {
  out.run_id = borrow(in.run_id);
  out.config_hash = in.config_hash;
  out.policy_version = in.policy_version;
  out.iteration = in.iteration;
  out.timesteps_total = in.timesteps_total;
  out.episode_reward_mean = in.episode_reward_mean;
  out.episode_len_mean = in.episode_len_mean;
  out.coverage_mean = in.coverage_mean;
  out.steps_per_s = in.steps_per_s;
  out.transport_wait_share = in.transport_wait_share;
  out.alive_actors = in.alive_actors;
  out.dropped_total = in.dropped_total;
  out.version_diff_min = in.version_diff_min;
  out.version_diff_avg = in.version_diff_avg;
  out.version_diff_max = in.version_diff_max;
  out.state = static_cast<std::uint8_t>(in.state);
}

void from_wire(const swarmrl_wire_TrainingProgress& in, transport::TrainingProgress& out) {
  out.run_id = copy(in.run_id);
  out.config_hash = in.config_hash;
  out.policy_version = in.policy_version;
  out.iteration = in.iteration;
  out.timesteps_total = in.timesteps_total;
  out.episode_reward_mean = in.episode_reward_mean;
  out.episode_len_mean = in.episode_len_mean;
  out.coverage_mean = in.coverage_mean;
  out.steps_per_s = in.steps_per_s;
  out.transport_wait_share = in.transport_wait_share;
  out.alive_actors = in.alive_actors;
  out.dropped_total = in.dropped_total;
  out.version_diff_min = in.version_diff_min;
  out.version_diff_avg = in.version_diff_avg;
  out.version_diff_max = in.version_diff_max;
  out.state = static_cast<transport::LearnerState>(in.state);
}

void to_wire(const transport::Control& in, swarmrl_wire_Control& out) {
  out.run_id = borrow(in.run_id);
  out.config_hash = in.config_hash;
  out.policy_version = in.policy_version;
  out.seq = in.seq;
  out.command = static_cast<std::uint8_t>(in.command);
}

void from_wire(const swarmrl_wire_Control& in, transport::Control& out) {
  out.run_id = copy(in.run_id);
  out.config_hash = in.config_hash;
  out.policy_version = in.policy_version;
  out.seq = in.seq;
  out.command = static_cast<transport::ControlCommand>(in.command);
}

}  // namespace swarmrl::cyclonedds
