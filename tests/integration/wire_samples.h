// Messages of every wire type with every field set to a value that is not
// its default, and expect_same(), which compares two messages field by field
// over the one field list (runtime/transport/wire_fields.h) and names the
// field that differs: what the DDS tests send and check.
#pragma once

#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include "runtime/transport/messages.h"
#include "runtime/transport/transport.h"
#include "runtime/transport/weights_checksum.h"

namespace swarmrl::testing {

inline constexpr const char* kSampleRun = "interop-run";

inline transport::PolicyWeights sample_weights(std::size_t count, std::uint64_t version,
                                               const std::string& run = kSampleRun) {
  transport::PolicyWeights w{.run_id = run,
                             .config_hash = 0xC0FFEE0123456789ULL,
                             .policy_version = version,
                             .learner_id = 0x5EC0DULL,
                             .iteration = version + 1};
  w.params.resize(count);
  for (std::size_t i = 0; i < count; ++i) {
    w.params[i] = static_cast<float>(std::sin(0.001 * double(i)) * double(version + 1));
  }
  w.checksum = transport::weights_checksum(w.params);  // else not admitted (admission.h)
  return w;
}

inline transport::TrajectoryFragment sample_fragment(std::uint64_t seq, int transitions,
                                                     const std::string& run = kSampleRun) {
  transport::TrajectoryFragment f{.run_id = run,
                                  .config_hash = 42,
                                  .policy_version = 7,
                                  .learner_id = 0x5EC0DULL,
                                  .actor_id = 3,
                                  .fragment_seq = seq,
                                  .obs_size = 5,
                                  .num_actions = 4,
                                  .env_steps = static_cast<std::uint64_t>(transitions) * 2};
  for (int t = 0; t < transitions; ++t) {
    for (int k = 0; k < f.obs_size; ++k) f.obs.push_back(float(t) + 0.1f * float(k));
    f.actions.push_back(t % 4);
    f.rewards.push_back(-1.5f * float(t));
    f.logp.push_back(-0.25f * float(t));
    for (int k = 0; k < f.num_actions; ++k) f.logits.push_back(float(k) - float(t));
    f.values.push_back(0.5f * float(t));
    f.terminated.push_back(static_cast<std::uint8_t>(t % 7 == 6));
    f.truncated.push_back(static_cast<std::uint8_t>(t % 11 == 10));
    f.bootstrap_values.push_back(t % 11 == 10 ? 2.0f : 0.0f);
  }
  f.episode_returns = {12.5, -99.0};
  f.episode_lengths = {17, 200};
  f.episode_complete = {1, 0};
  f.episode_coverage = {1.0, 0.375};
  f.episode_crashed_uavs = {0, 2};
  f.episode_moves_bad = {12, 0};
  f.episode_cross_bad = {9, 0};
  f.episode_moves_good = {12, 0};
  f.episode_cross_good = {3, 0};
  return f;
}

inline transport::ActorStatus sample_status(std::int32_t actor,
                                            const std::string& run = kSampleRun) {
  return {.actor_id = actor,
          .run_id = run,
          .config_hash = 42,
          .policy_version = 9,
          .learner_id = 0x5EC0DULL,
          .steps_total = 123456789012ULL,
          .steps_per_s = 4321.5,
          .policy_lag = 1,
          .num_envs = 8,
          .pid = 31337,
          .hostname = "uav-host-" + std::to_string(actor),
          .dropped_weights = 3,
          .other_learner_weights = 2,
          .state = transport::ActorState::running};
}

inline transport::TrainingProgress sample_progress(std::uint64_t iteration,
                                                   const std::string& run = kSampleRun) {
  return {.run_id = run,
          .config_hash = 42,
          .policy_version = iteration,
          .learner_id = 0x5EC0DULL,
          .iteration = iteration,
          .timesteps_total = iteration * 4000,
          .episode_reward_mean = -12.25,
          .episode_len_mean = 88.5,
          .full_coverage_rate = 0.875,
          .crash_rate = 0.0625,
          .cross_bad = 0.75,
          .cross_good = 0.25,
          .steps_per_s = 15000.0,
          .transport_wait_share = 0.125,
          .alive_actors = 2,
          .dropped_total = 5,
          .version_diff_min = -1,
          .version_diff_avg = 0.5,
          .version_diff_max = 1,
          .state = transport::LearnerState::training};
}

inline transport::Control sample_control(std::uint64_t seq, const std::string& run = kSampleRun) {
  return {.run_id = run,
          .config_hash = 42,
          .policy_version = 4,
          .learner_id = 0x5EC0DULL,
          .seq = seq,
          .command = transport::ControlCommand::stop};
}

// A fielded mission's picture: a 3x2 field, UAV 0 flying, UAV 1 failed.
inline transport::MissionState sample_mission_state(const std::string& run = kSampleRun) {
  transport::MissionState state{
      .run_id = run, .mission_id = 77, .step = 4, .width = 3, .height = 2};
  state.visits = {-1, 0, 1, 2, 0, 3};
  state.x = {0, 2};
  state.y = {1, 1};
  state.active = {1, 0};
  state.conditions = {35, 100};
  state.history = {0, 1, 2, 3, -1, -1, -1, -1, -1, -1};
  state.wind_x = 0.6;
  state.wind_y = -0.8;
  state.phase = transport::MissionPhase::flying;
  state.lost = {0, 1};
  return state;
}

inline transport::UavCommand sample_uav_command(std::int32_t uav,
                                                const std::string& run = kSampleRun) {
  return {.uav_id = uav, .run_id = run, .mission_id = 77, .step = 5, .action = 2};
}

inline transport::UavHealth sample_uav_health(std::int32_t uav,
                                              const std::string& run = kSampleRun) {
  return {.uav_id = uav, .run_id = run, .condition = 35, .state = transport::UavState::flying};
}

// Arrays are compared whole (a difference in an 8 MB vector is not printed).
template <class T>
void expect_same_field(const char* name, const T& expected, const T& actual) {
  EXPECT_EQ(expected, actual) << "field " << name;
}
template <class T>
void expect_same_field(const char* name, const std::vector<T>& expected,
                       const std::vector<T>& actual) {
  EXPECT_EQ(expected.size(), actual.size()) << "field " << name << ": length";
  EXPECT_TRUE(expected == actual) << "field " << name << " differs";
}

#define SWARMRL_EXPECT_SAME_FIELD(type, name) expect_same_field(#name, expected.name, actual.name);
#define SWARMRL_DEFINE_EXPECT_SAME(Message)                                                       \
  inline void expect_same(const transport::Message& expected, const transport::Message& actual) { \
    SWARMRL_WIRE_FIELDS_##Message(SWARMRL_EXPECT_SAME_FIELD)                                      \
  }
SWARMRL_WIRE_MESSAGES(SWARMRL_DEFINE_EXPECT_SAME)
#undef SWARMRL_DEFINE_EXPECT_SAME
#undef SWARMRL_EXPECT_SAME_FIELD

// Writes `sample` and expects the reader to receive it, field for field, within 5 s.
template <class Message>
void expect_delivered(transport::Writer<Message>& writer, transport::Reader<Message>& reader,
                      const Message& sample) {
  ASSERT_TRUE(writer.write(sample));
  Message got;
  ASSERT_TRUE(reader.take(got, std::chrono::seconds(5)));
  expect_same(sample, got);
}

}  // namespace swarmrl::testing
