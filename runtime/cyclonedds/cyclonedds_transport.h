// transport::Transport on Cyclone DDS 0.10's C API: one participant in a
// domain configured in code (domain_config.h), the run's publisher and
// subscriber (partition = run name), the five topics with the QoS of qos.h.
#pragma once

#include <map>
#include <memory>
#include <mutex>

#include "domain.h"
#include "qos.h"

namespace swarmrl::cyclonedds {

class CycloneTransport final : public transport::Transport {
 public:
  explicit CycloneTransport(const transport::TransportOptions& options);

  std::string vendor() const override { return "cyclonedds"; }
  const transport::TransportOptions& options() const override { return options_; }

  std::unique_ptr<transport::Writer<transport::PolicyWeights>> make_weights_writer() override;
  std::unique_ptr<transport::Reader<transport::PolicyWeights>> make_weights_reader() override;
  std::unique_ptr<transport::Writer<transport::TrajectoryFragment>> make_trajectory_writer() override;
  std::unique_ptr<transport::Reader<transport::TrajectoryFragment>> make_trajectory_reader() override;
  std::unique_ptr<transport::Writer<transport::ActorStatus>> make_actor_status_writer() override;
  std::unique_ptr<transport::ActorStatusReader> make_actor_status_reader() override;
  std::unique_ptr<transport::Writer<transport::TrainingProgress>> make_progress_writer() override;
  std::unique_ptr<transport::Reader<transport::TrainingProgress>> make_progress_reader() override;
  std::unique_ptr<transport::Writer<transport::Control>> make_control_writer() override;
  std::unique_ptr<transport::Reader<transport::Control>> make_control_reader() override;

 private:
  dds_entity_t topic(Topic which);
  Entity make_writer(Topic which);
  Entity make_reader(Topic which);

  transport::TransportOptions options_;
  std::shared_ptr<Domain> domain_;  // outlives the participant (declared first)
  Entity participant_;
  Entity publisher_;
  Entity subscriber_;
  std::mutex mutex_;
  std::map<Topic, Entity> topics_;
};

}  // namespace swarmrl::cyclonedds
