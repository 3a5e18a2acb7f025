// transport::Transport on Cyclone DDS 0.10's C API: one participant in a
// domain configured in code (domain_config.h), a publisher and a subscriber
// per partition (the run name, and e.g. a UAV's own, transport.h), the topics
// with the QoS of qos.h.
#pragma once

#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <string>

#include "runtime/cyclonedds/internal/admission_filter.h"
#include "runtime/cyclonedds/internal/domain.h"
#include "runtime/cyclonedds/internal/endpoints.h"
#include "runtime/cyclonedds/internal/log_sink.h"
#include "runtime/cyclonedds/internal/qos.h"
#include "runtime/security/identity_files.h"
#include "runtime/transport/typed_transport.h"

namespace swarmrl::cyclonedds {

class CycloneTransport final : public transport::TypedTransport<CycloneTransport> {
 public:
  explicit CycloneTransport(const transport::TransportOptions& options);

  std::string vendor() const override { return "cyclonedds"; }
  const transport::TransportOptions& options() const override { return options_; }

  template <class Msg>
  std::unique_ptr<transport::Writer<Msg>> writer(const std::string& partition) {
    return std::make_unique<CycloneWriter<Msg>>(
        make_endpoint(transport::Endpoint::writer, topic_of<Msg>(), partition));
  }
  template <class Msg>
  std::unique_ptr<transport::Reader<Msg>> reader(const std::string& partition) {
    const Topic t = topic_of<Msg>();
    return std::make_unique<CycloneReader<Msg>>(
        participant_.get(), make_endpoint(transport::Endpoint::reader, t, partition));
  }
  template <class Msg, class Base>
  std::unique_ptr<Base> liveliness_reader(const std::string& partition) {
    const Topic t = topic_of<Msg>();
    return std::make_unique<CycloneLivelinessReader<Msg, Base>>(
        participant_.get(), make_endpoint(transport::Endpoint::reader, t, partition));
  }

 private:
  struct Topic {
    TopicKind kind;
    dds_entity_t handle;
  };
  // Msg's topic of this participant, created on first use, with the
  // admission filter of the keyed topics (admission_filter.h) set before any
  // reader exists: Cyclone's filters are not safe to change under traffic.
  template <class Msg>
  Topic topic_of() {
    return topic(transport::kTopicOf<Msg>, descriptor(Wire<Msg>{}), admission_function<Msg>());
  }
  Topic topic(TopicKind kind, const dds_topic_descriptor_t* descriptor,
              dds_topic_filter_sample_fn admission);
  // A writer (in the publisher of `partition`, empty: the run's) or reader
  // (subscriber) of the topic.
  Entity make_endpoint(transport::Endpoint side, const Topic& topic, const std::string& partition);
  // The publisher or subscriber of `partition`, created on first use.
  dds_entity_t group(transport::Endpoint side, const std::string& partition);

  transport::TransportOptions options_;
  std::optional<security::IdentityFiles> security_files_;  // checked; empty: security off
  // With security: the vendor's log summarised by us, from before the domain
  // to after the participant.
  transport::LogRoute log_route_;
  std::shared_ptr<Domain> domain_;  // outlives the participant (declared first)
  Entity participant_;
  std::mutex mutex_;
  std::map<std::string, Entity> publishers_;
  std::map<std::string, Entity> subscribers_;
  std::map<TopicKind, Entity> topics_;
};

}  // namespace swarmrl::cyclonedds
