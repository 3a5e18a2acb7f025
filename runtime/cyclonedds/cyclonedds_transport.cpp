#include "cyclonedds_transport.h"

#include <cstdlib>

#include "domain_config.h"
#include "endpoints.h"

namespace swarmrl::transport {

// Registered with swarmrl_add_transport_backend() (CMakeLists.txt).
std::unique_ptr<Transport> make_cyclonedds_transport(const TransportOptions& options) {
  return std::make_unique<cyclonedds::CycloneTransport>(options);
}

}  // namespace swarmrl::transport

namespace swarmrl::cyclonedds {

namespace {

struct TopicInfo {
  const char* name;
  const dds_topic_descriptor_t* descriptor;
};

TopicInfo topic_info(Topic which) {
  switch (which) {
    case Topic::weights:
      return {transport::kWeightsTopic, &swarmrl_wire_PolicyWeights_desc};
    case Topic::trajectories:
      return {transport::kTrajectoriesTopic, &swarmrl_wire_TrajectoryFragment_desc};
    case Topic::actor_status:
      return {transport::kActorStatusTopic, &swarmrl_wire_ActorStatus_desc};
    case Topic::progress:
      return {transport::kProgressTopic, &swarmrl_wire_TrainingProgress_desc};
    case Topic::control:
      break;
  }
  return {transport::kControlTopic, &swarmrl_wire_Control_desc};
}

}  // namespace

CycloneTransport::CycloneTransport(const transport::TransportOptions& options)
    : options_(options),
      domain_(Domain::acquire(options.domain, domain_config(options, std::getenv("CYCLONEDDS_URI")))) {
  Qos pp_qos;
  dds_qset_entity_name(pp_qos.get(), options_.participant_name.c_str());
  participant_ = Entity(check_entity(dds_create_participant(static_cast<dds_domainid_t>(options_.domain), pp_qos.get(), nullptr),
                                     "creating a participant on domain " + std::to_string(options_.domain)));
  Qos partition;
  partition_qos(options_.partition, partition);
  publisher_ = Entity(check_entity(dds_create_publisher(participant_.get(), partition.get(), nullptr),
                                   "creating the publisher of partition '" + options_.partition + "'"));
  subscriber_ = Entity(check_entity(dds_create_subscriber(participant_.get(), partition.get(), nullptr),
                                    "creating the subscriber of partition '" + options_.partition + "'"));
}

dds_entity_t CycloneTransport::topic(Topic which) {
  std::lock_guard lock(mutex_);
  auto it = topics_.find(which);
  if (it != topics_.end()) return it->second.get();
  const TopicInfo info = topic_info(which);
  Entity created(check_entity(dds_create_topic(participant_.get(), info.descriptor, info.name, nullptr, nullptr),
                              std::string("creating topic ") + info.name));
  const dds_entity_t handle = created.get();
  topics_.emplace(which, std::move(created));
  return handle;
}

Entity CycloneTransport::make_writer(Topic which) {
  Qos qos;
  writer_qos(which, options_, qos);
  const dds_entity_t t = topic(which);
  return Entity(check_entity(dds_create_writer(publisher_.get(), t, qos.get(), nullptr),
                             std::string("creating a writer of ") + topic_info(which).name));
}

Entity CycloneTransport::make_reader(Topic which) {
  Qos qos;
  reader_qos(which, options_, qos);
  const dds_entity_t t = topic(which);
  return Entity(check_entity(dds_create_reader(subscriber_.get(), t, qos.get(), nullptr),
                             std::string("creating a reader of ") + topic_info(which).name));
}

std::unique_ptr<transport::Writer<transport::PolicyWeights>> CycloneTransport::make_weights_writer() {
  return std::make_unique<CycloneWriter<transport::PolicyWeights, swarmrl_wire_PolicyWeights>>(
      make_writer(Topic::weights));
}

std::unique_ptr<transport::Reader<transport::PolicyWeights>> CycloneTransport::make_weights_reader() {
  return std::make_unique<CycloneReader<transport::PolicyWeights, swarmrl_wire_PolicyWeights>>(
      participant_.get(), make_reader(Topic::weights));
}

std::unique_ptr<transport::Writer<transport::TrajectoryFragment>> CycloneTransport::make_trajectory_writer() {
  return std::make_unique<CycloneWriter<transport::TrajectoryFragment, swarmrl_wire_TrajectoryFragment>>(
      make_writer(Topic::trajectories));
}

std::unique_ptr<transport::Reader<transport::TrajectoryFragment>> CycloneTransport::make_trajectory_reader() {
  return std::make_unique<CycloneReader<transport::TrajectoryFragment, swarmrl_wire_TrajectoryFragment>>(
      participant_.get(), make_reader(Topic::trajectories));
}

std::unique_ptr<transport::Writer<transport::ActorStatus>> CycloneTransport::make_actor_status_writer() {
  return std::make_unique<CycloneWriter<transport::ActorStatus, swarmrl_wire_ActorStatus>>(
      make_writer(Topic::actor_status));
}

std::unique_ptr<transport::ActorStatusReader> CycloneTransport::make_actor_status_reader() {
  return std::make_unique<CycloneActorStatusReader>(participant_.get(), make_reader(Topic::actor_status));
}

std::unique_ptr<transport::Writer<transport::TrainingProgress>> CycloneTransport::make_progress_writer() {
  return std::make_unique<CycloneWriter<transport::TrainingProgress, swarmrl_wire_TrainingProgress>>(
      make_writer(Topic::progress));
}

std::unique_ptr<transport::Reader<transport::TrainingProgress>> CycloneTransport::make_progress_reader() {
  return std::make_unique<CycloneReader<transport::TrainingProgress, swarmrl_wire_TrainingProgress>>(
      participant_.get(), make_reader(Topic::progress));
}

std::unique_ptr<transport::Writer<transport::Control>> CycloneTransport::make_control_writer() {
  return std::make_unique<CycloneWriter<transport::Control, swarmrl_wire_Control>>(make_writer(Topic::control));
}

std::unique_ptr<transport::Reader<transport::Control>> CycloneTransport::make_control_reader() {
  return std::make_unique<CycloneReader<transport::Control, swarmrl_wire_Control>>(participant_.get(),
                                                                                   make_reader(Topic::control));
}

}  // namespace swarmrl::cyclonedds
