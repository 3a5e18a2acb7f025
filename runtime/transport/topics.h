// Which topic each message travels on and the QoS contract of each topic
// (the table in transport.h), vendor-free: both backends build their writer
// and reader QoS from topic_qos() and add only what is their own (Fast DDS
// heartbeats and preallocation, Cyclone's XCDR1 pin and durability service).
#pragma once

#include <algorithm>
#include <array>

#include "runtime/transport/enum_name.h"
#include "runtime/transport/transport.h"

namespace swarmrl::transport {

enum class TopicKind {
  weights,
  trajectories,
  actor_status,
  progress,
  control,
  mission_state,
  uav_command,
  uav_health
};

template <class Message>
inline constexpr TopicKind kTopicOf = TopicKind::control;  // specialised for every message:
#define SWARMRL_TOPIC_OF(Message, kind, stem, ReaderType) \
  template <>                                             \
  inline constexpr TopicKind kTopicOf<Message> = TopicKind::kind;
SWARMRL_TOPICS(SWARMRL_TOPIC_OF)
#undef SWARMRL_TOPIC_OF

constexpr const char* topic_name(TopicKind kind) {
  // In TopicKind's order.
  constexpr std::array<const char*, 8> kNames{
      kWeightsTopic, kTrajectoriesTopic, kActorStatusTopic, kProgressTopic,
      kControlTopic, kMissionStateTopic, kUavCommandTopic,  kUavHealthTopic};
  return name_in(kNames, kind, kControlTopic);
}

enum class Endpoint { writer, reader };

// Every topic is RELIABLE (a full history blocks write() for
// options.max_blocking); the rest differs by topic and side.
struct TopicQos {
  bool transient_local = false;  // else VOLATILE
  int keep_last = 0;             // KEEP_LAST depth; 0: KEEP_ALL bounded by max_samples
  int max_samples = 0;           // KEEP_ALL only: the history bound, one instance
  bool liveliness = false;       // AUTOMATIC, lease options.liveliness_lease_s
  bool deadline = false;         // DEADLINE period options.command_deadline
  // Keyed topics: one instance per id, KEEP_LAST per instance, at most this
  // many instances at a reader (0: a keyless topic, one instance).
  int max_instances = 0;
};

// Ids a reader keeps apart: every actor or UAV of a run; learners of a run
// (one, a second by mistake, a restarted one while the old is still matched).
inline constexpr int kMaxKeyedMembers = 4096;
inline constexpr int kMaxKeyedLearners = 64;
// Instances one writer may key: a process writes under its own id only, so a
// participant writing under ever new ids (a broken or hostile one, `swarmrl
// flood`) fills at most this share of a reader's instances and cannot crowd
// out a learner or actor that comes later (docs/design.md, "Topics and QoS").
inline constexpr int kMaxWriterInstances = 8;

// Fragments the learner's trajectory reader holds before it stops
// acknowledging (and the actors' writes block): bounded memory at the learner.
inline int trajectory_reader_depth(const TransportOptions& options) {
  return std::max(32, 8 * options.trajectory_history_depth);
}

inline TopicQos topic_qos(TopicKind kind, Endpoint side, const TransportOptions& options) {
  switch (kind) {
    case TopicKind::weights:
    case TopicKind::control:
      // Keyed by learner_id: with one keyless KEEP_LAST 1 instance a second
      // learner's sample could replace the followed learner's newest one
      // before an actor took it, and a sync actor would wait for it forever.
      return {.transient_local = true,
              .keep_last = 1,
              .max_instances = side == Endpoint::writer ? kMaxWriterInstances : kMaxKeyedLearners};
    case TopicKind::progress:
      return {.transient_local = true, .keep_last = kProgressHistoryDepth};
    case TopicKind::actor_status:
    case TopicKind::uav_health:
      return {.keep_last = 1,
              .liveliness = true,
              .max_instances = side == Endpoint::writer ? kMaxWriterInstances : kMaxKeyedMembers};
    case TopicKind::mission_state:
      // The UAVs need only the newest picture; the mission republishes it
      // while it waits, so a lost sample costs one deadline, not the mission.
      return {.keep_last = 1};
    case TopicKind::uav_command:
      return {.keep_last = 1,
              .deadline = true,
              .max_instances = side == Endpoint::writer ? kMaxWriterInstances : kMaxKeyedMembers};
    case TopicKind::trajectories:
      // Back-pressure: at most trajectory_history_depth fragments
      // unacknowledged at an actor; a full learner reader stops
      // acknowledging, so a learner that does not keep up slows the actors
      // down instead of losing fragments or growing without bound.
      return {.max_samples = side == Endpoint::writer
                                 ? std::max(1, options.trajectory_history_depth)
                                 : trajectory_reader_depth(options)};
  }
  return {};
}

}  // namespace swarmrl::transport
