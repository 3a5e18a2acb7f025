// For backends: implements Transport's per-topic make_*() from the backend's
// two templates, so that a backend writes how to make an endpoint once, not
// once per topic. Backend (CRTP) provides
//   template <class Message> std::unique_ptr<Writer<Message>> writer();
//   template <class Message> std::unique_ptr<Reader<Message>> reader();
//   template <class Message> std::unique_ptr<LivelinessReader<Message>> liveliness_reader();
// (the topic of Message: kTopicOf<Message>, topics.h); the last one's
// lost-instance tracking is vendor-specific.
#pragma once

#include <memory>

#include "runtime/transport/topics.h"
#include "runtime/transport/transport.h"

namespace swarmrl::transport {

template <class Backend>
class TypedTransport : public Transport {
 public:
  std::unique_ptr<Writer<PolicyWeights>> make_weights_writer() final {
    return self().template writer<PolicyWeights>();
  }
  std::unique_ptr<Reader<PolicyWeights>> make_weights_reader() final {
    return self().template reader<PolicyWeights>();
  }
  std::unique_ptr<Writer<TrajectoryFragment>> make_trajectory_writer() final {
    return self().template writer<TrajectoryFragment>();
  }
  std::unique_ptr<Reader<TrajectoryFragment>> make_trajectory_reader() final {
    return self().template reader<TrajectoryFragment>();
  }
  std::unique_ptr<Writer<ActorStatus>> make_actor_status_writer() final {
    return self().template writer<ActorStatus>();
  }
  std::unique_ptr<ActorStatusReader> make_actor_status_reader() final {
    return self().template liveliness_reader<ActorStatus, ActorStatusReader>();
  }
  std::unique_ptr<Writer<TrainingProgress>> make_progress_writer() final {
    return self().template writer<TrainingProgress>();
  }
  std::unique_ptr<Reader<TrainingProgress>> make_progress_reader() final {
    return self().template reader<TrainingProgress>();
  }
  std::unique_ptr<Writer<Control>> make_control_writer() final {
    return self().template writer<Control>();
  }
  std::unique_ptr<Reader<Control>> make_control_reader() final {
    return self().template reader<Control>();
  }
  std::unique_ptr<Writer<MissionState>> make_mission_state_writer() final {
    return self().template writer<MissionState>();
  }
  std::unique_ptr<Reader<MissionState>> make_mission_state_reader() final {
    return self().template reader<MissionState>();
  }
  std::unique_ptr<Writer<UavCommand>> make_uav_command_writer() final {
    return self().template writer<UavCommand>();
  }
  std::unique_ptr<Reader<UavCommand>> make_uav_command_reader() final {
    return self().template reader<UavCommand>();
  }
  std::unique_ptr<Writer<UavHealth>> make_uav_health_writer() final {
    return self().template writer<UavHealth>();
  }
  std::unique_ptr<UavHealthReader> make_uav_health_reader() final {
    return self().template liveliness_reader<UavHealth, UavHealthReader>();
  }

 private:
  Backend& self() { return static_cast<Backend&>(*this); }
};

}  // namespace swarmrl::transport
