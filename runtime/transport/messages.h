// The runtime's vendor-free messages: plain C++ mirrors of idl/swarm.idl.
// Backends convert between these and their generated DDS types; nothing above
// the backends (learner/actor processes, monitor, tests) sees a DDS type.
// Field order and meaning follow swarm.idl exactly.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace swarmrl::transport {

// learner -> actors, swarmrl/weights.
struct PolicyWeights {
  std::string run_id;
  std::uint64_t config_hash = 0;
  std::uint64_t policy_version = 0;
  std::uint64_t checksum = 0;  // weights_checksum(params)
  std::uint64_t iteration = 0;
  std::vector<float> params;
};

// actors -> learner, swarmrl/trajectories. Mirrors learner/fragment.h
// (transitions agent by agent, each agent's in time order), plus the run's
// identity; episode_* list the episodes that ended inside the fragment.
struct TrajectoryFragment {
  std::string run_id;
  std::uint64_t config_hash = 0;
  std::uint64_t policy_version = 0;
  std::int32_t actor_id = 0;
  std::uint64_t fragment_seq = 0;
  std::int32_t obs_size = 0;
  std::int32_t num_actions = 0;
  std::uint64_t env_steps = 0;
  std::vector<float> obs;  // obs_size per transition
  std::vector<std::int32_t> actions;
  std::vector<float> rewards;
  std::vector<float> logp;
  std::vector<float> logits;  // num_actions per transition
  std::vector<float> values;
  std::vector<std::uint8_t> terminated;
  std::vector<std::uint8_t> truncated;
  std::vector<float> bootstrap_values;
  std::vector<double> episode_returns;
  std::vector<std::int32_t> episode_lengths;
  std::vector<std::uint8_t> episode_complete;
  std::vector<double> episode_coverage;
};

enum class ActorState : std::uint8_t {
  starting = 0,
  waiting_for_weights = 1,
  running = 2,
  stopping = 3,
};

// actors -> learner, monitors, swarmrl/actor_status (keyed by actor_id).
struct ActorStatus {
  std::int32_t actor_id = 0;
  std::string run_id;
  std::uint64_t config_hash = 0;
  std::uint64_t policy_version = 0;  // version of the weights it acts with
  std::uint64_t steps_total = 0;     // env steps stepped so far
  double steps_per_s = 0;
  std::int32_t policy_lag = 0;  // latest published version seen minus acted version
  std::int32_t num_envs = 0;
  std::int32_t pid = 0;
  std::string hostname;
  ActorState state = ActorState::starting;
};

enum class LearnerState : std::uint8_t {
  starting = 0,
  training = 1,
  finished = 2,
  failed = 3,
};

// learner -> monitors, swarmrl/progress: one sample per iteration.
struct TrainingProgress {
  std::string run_id;
  std::uint64_t config_hash = 0;
  std::uint64_t policy_version = 0;
  std::uint64_t iteration = 0;
  std::uint64_t timesteps_total = 0;
  double episode_reward_mean = 0;
  double episode_len_mean = 0;
  double coverage_mean = 0;
  double steps_per_s = 0;
  double transport_wait_share = 0;  // learner wall time spent waiting on fragments
  std::int32_t alive_actors = 0;
  std::uint64_t dropped_total = 0;
  std::int32_t version_diff_min = 0;
  double version_diff_avg = 0;
  std::int32_t version_diff_max = 0;
  LearnerState state = LearnerState::starting;
};

enum class ControlCommand : std::uint8_t {
  none = 0,
  stop = 1,  // every process of the run ends cleanly
};

// CLI -> all, swarmrl/control.
struct Control {
  std::string run_id;
  std::uint64_t config_hash = 0;
  std::uint64_t policy_version = 0;
  std::uint64_t seq = 0;
  ControlCommand command = ControlCommand::none;
};

}  // namespace swarmrl::transport
