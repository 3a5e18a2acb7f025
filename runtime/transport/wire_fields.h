// The fields of each wire type of idl/swarm.idl, in IDL order: the one list
// that messages.h declares the runtime's structs from and that both backends'
// converters (runtime/<vendor>/convert.cpp) walk. Adding a field to a message
// is one line here (and its line in swarm.idl); a type that differs from the
// IDL's fails to compile in the converters.
//
// SWARMRL_WIRE_FIELDS_<Message>(X) calls X(type, name) for every field.
// SWARMRL_WIRE_MESSAGES(X) calls X(Message) for every message, with the name
// the IDL gives it (wire::Message, swarmrl_wire_Message).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#define SWARMRL_WIRE_MESSAGES(X) \
  X(PolicyWeights)               \
  X(TrajectoryFragment)          \
  X(ActorStatus)                 \
  X(TrainingProgress)            \
  X(Control)                     \
  X(MissionState)                \
  X(UavCommand)                  \
  X(UavHealth)

// Every message's identity of the run: foreign or stale samples are dropped.
// learner_id: one learner process's random id (idl/swarm.idl says whose).
#define SWARMRL_WIRE_RUN_HEADER(X) \
  X(std::string, run_id)           \
  X(std::uint64_t, config_hash)    \
  X(std::uint64_t, policy_version) \
  X(std::uint64_t, learner_id)

// learner -> actors, swarmrl/weights.
#define SWARMRL_WIRE_FIELDS_PolicyWeights(X)                \
  SWARMRL_WIRE_RUN_HEADER(X)                                \
  X(std::uint64_t, checksum) /* weights_checksum(params) */ \
  X(std::uint64_t, iteration)                               \
  X(std::vector<float>, params)

// actors -> learner, swarmrl/trajectories. Mirrors learner/fragment.h
// (transitions agent by agent, each agent's in time order); episode_* list
// the episodes that ended inside the fragment.
#define SWARMRL_WIRE_FIELDS_TrajectoryFragment(X)                \
  SWARMRL_WIRE_RUN_HEADER(X)                                     \
  X(std::int32_t, actor_id)                                      \
  X(std::uint64_t, fragment_seq)                                 \
  X(std::uint64_t, incarnation) /* the actor process's id */     \
  X(std::uint64_t, published_before) /* its agent-steps so far */ \
  X(std::int32_t, obs_size)                                      \
  X(std::int32_t, num_actions)                                   \
  X(std::uint64_t, env_steps)                                    \
  X(std::vector<float>, obs) /* obs_size per transition */       \
  X(std::vector<std::int32_t>, actions)                          \
  X(std::vector<float>, rewards)                                 \
  X(std::vector<float>, logp)                                    \
  X(std::vector<float>, logits) /* num_actions per transition */ \
  X(std::vector<float>, values)                                  \
  X(std::vector<std::uint8_t>, terminated)                       \
  X(std::vector<std::uint8_t>, truncated)                        \
  X(std::vector<float>, bootstrap_values)                        \
  X(std::vector<double>, episode_returns)                        \
  X(std::vector<std::int32_t>, episode_lengths)                  \
  X(std::vector<std::uint8_t>, episode_complete)                 \
  X(std::vector<double>, episode_coverage)                       \
  X(std::vector<std::uint8_t>, episode_crashed_uavs)             \
  X(std::vector<std::int32_t>, episode_moves_bad)                \
  X(std::vector<std::int32_t>, episode_cross_bad)                \
  X(std::vector<std::int32_t>, episode_moves_good)               \
  X(std::vector<std::int32_t>, episode_cross_good)

// actors -> learner, monitors, swarmrl/actor_status (keyed by actor_id).
#define SWARMRL_WIRE_FIELDS_ActorStatus(X)                                        \
  X(std::int32_t, actor_id)                                                       \
  SWARMRL_WIRE_RUN_HEADER(X)    /* policy_version: of the weights it acts with */ \
  X(std::uint64_t, steps_total) /* env steps stepped so far */                    \
  X(double, steps_per_s)                                                          \
  X(std::int32_t, policy_lag) /* latest published version seen minus acted one */ \
  X(std::int32_t, num_envs)                                                       \
  X(std::int32_t, pid)                                                            \
  X(std::string, hostname)                                                        \
  X(std::uint64_t, dropped_weights)       /* invalid or going backwards */        \
  X(std::uint64_t, other_learner_weights) /* from a learner it does not follow */ \
  X(ActorState, state)

// learner -> monitors, swarmrl/progress: one sample per iteration.
#define SWARMRL_WIRE_FIELDS_TrainingProgress(X)                                       \
  SWARMRL_WIRE_RUN_HEADER(X)                                                          \
  X(std::uint64_t, iteration)                                                         \
  X(std::uint64_t, timesteps_total)                                                   \
  X(double, episode_reward_mean)                                                      \
  X(double, episode_len_mean)                                                         \
  X(double, full_coverage_rate)                                                       \
  X(double, crash_rate)                                                               \
  X(double, cross_bad) /* CROSS share of bad UAVs' moves this iteration, NaN: none */ \
  X(double, cross_good)                                                               \
  X(double, steps_per_s)                                                              \
  X(double, transport_wait_share) /* learner wall time spent waiting on fragments */  \
  X(std::int32_t, alive_actors)                                                       \
  X(std::uint64_t, dropped_total)                                                     \
  X(std::int32_t, version_diff_min)                                                   \
  X(double, version_diff_avg)                                                         \
  X(std::int32_t, version_diff_max)                                                   \
  X(LearnerState, state)

// CLI -> all, swarmrl/control.
#define SWARMRL_WIRE_FIELDS_Control(X) \
  SWARMRL_WIRE_RUN_HEADER(X)           \
  X(std::uint64_t, seq)                \
  X(ControlCommand, command)

// mission -> UAVs, monitors, swarmrl/mission_state: the shared picture
// before step `step` + 1 (env::FieldState on the wire).
#define SWARMRL_WIRE_FIELDS_MissionState(X)                                       \
  SWARMRL_WIRE_RUN_HEADER(X)                                                      \
  X(std::uint64_t, mission_id) /* random per mission process */                   \
  X(std::uint64_t, seq)                                                           \
  X(std::int32_t, episode)                                                        \
  X(std::int32_t, step) /* steps flown */                                         \
  X(std::int32_t, width)                                                          \
  X(std::int32_t, height)                                                         \
  X(std::vector<std::int32_t>, visits) /* per cell, -1: obstacle */               \
  X(std::vector<std::int32_t>, x)                                                 \
  X(std::vector<std::int32_t>, y)                                                 \
  X(std::vector<std::uint8_t>, active)                                            \
  X(std::vector<std::int32_t>, conditions) /* hundredths */                       \
  X(std::vector<std::int32_t>, history)    /* 5 per UAV, most recent first, -1 */ \
  X(double, wind_x)                                                               \
  X(double, wind_y)                                                               \
  X(MissionPhase, phase)                                                          \
  X(std::vector<std::uint8_t>, lost) /* per UAV: failed until the mission ends */

// UAV -> mission, swarmrl/uav_command (keyed by uav_id): one move.
#define SWARMRL_WIRE_FIELDS_UavCommand(X)                        \
  X(std::int32_t, uav_id)                                        \
  SWARMRL_WIRE_RUN_HEADER(X)                                     \
  X(std::uint64_t, mission_id)                                   \
  X(std::int32_t, episode)                                       \
  X(std::int32_t, step) /* the step it is for: state.step + 1 */ \
  X(std::int32_t, action)

// UAV -> mission, monitors, swarmrl/uav_health (keyed by uav_id).
#define SWARMRL_WIRE_FIELDS_UavHealth(X)      \
  X(std::int32_t, uav_id)                     \
  SWARMRL_WIRE_RUN_HEADER(X)                  \
  X(std::int32_t, condition) /* hundredths */ \
  X(std::int32_t, pid)                        \
  X(UavState, state)

#include <type_traits>

namespace swarmrl::transport {

// One scalar field between a runtime message and a backend's wire type, either
// way: the same type, or an enum and its underlying octet. A type other than
// the IDL's fails to compile instead of narrowing. Each backend adds the
// copy_field() overloads of its strings and sequences.
template <class T>
concept WireScalar = std::is_arithmetic_v<T> || std::is_enum_v<T>;

template <class T>
using wire_scalar_t = typename std::conditional_t<std::is_enum_v<T>, std::underlying_type<T>,
                                                  std::type_identity<T>>::type;

template <WireScalar From, WireScalar To>
void copy_field(const From& from, To& to) {
  static_assert(std::is_same_v<wire_scalar_t<From>, wire_scalar_t<To>>,
                "a field's type differs from the IDL's (runtime/transport/wire_fields.h)");
  to = static_cast<To>(from);
}

}  // namespace swarmrl::transport
