// One Fast DDS DomainParticipant with one publisher and one subscriber per
// partition (the run name, and e.g. a UAV's own, transport.h) and the registered topics: the RAII
// owner every writer and reader of a FastddsTransport shares (they hold a shared_ptr, so nothing is
// deleted while an endpoint still lives).
#pragma once

#include <map>
#include <mutex>
#include <optional>
#include <string>

#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/domain/qos/DomainParticipantQos.hpp>
#include <fastdds/dds/publisher/Publisher.hpp>
#include <fastdds/dds/subscriber/Subscriber.hpp>
#include <fastdds/dds/topic/Topic.hpp>
#include <fastdds/dds/topic/TypeSupport.hpp>

#include "runtime/fastdds/internal/log_sink.h"
#include "runtime/transport/transport.h"

namespace swarmrl::fastdds {

namespace dds = eprosima::fastdds::dds;

// The participant QoS for `options`: an XML profile (options.profile_file or
// FASTDDS_DEFAULT_PROFILES_FILE) wins; otherwise SHM and/or UDPv4 transports
// sized for large samples, and Discovery Server client mode when
// options.discovery_server is set. Throws TransportError on bad settings.
dds::DomainParticipantQos participant_qos(const transport::TransportOptions& options);

class Participant {
 public:
  explicit Participant(const transport::TransportOptions& options);
  ~Participant();
  Participant(const Participant&) = delete;
  Participant& operator=(const Participant&) = delete;

  // The publisher / subscriber of `partition` (empty: the run's), created on first use.
  dds::Publisher* publisher(const std::string& partition);
  dds::Subscriber* subscriber(const std::string& partition);
  // The topic `name` of `type` (registering the type on first use).
  dds::Topic* topic(const std::string& name, dds::TypeSupport type);
  // Why an endpoint may have been refused: "" without DDS-Security, else
  // that the identity's permissions may not allow it to `action` the topic.
  std::string refusal_hint(const char* action) const;

 private:
  std::string security_identity_;  // empty: security off
  // With security: the vendor's log summarised by us; declared first, so it
  // outlives the participant (whose last handshake errors it still sees).
  std::optional<transport::LogRoute> log_route_;
  dds::DomainParticipant* participant_ = nullptr;
  template <class Group, class Qos, class Create>
  Group* group(std::map<std::string, Group*>& groups, const std::string& partition, Qos qos,
               Create create, const char* kind);

  std::string run_partition_;
  std::mutex mutex_;
  std::map<std::string, dds::Publisher*> publishers_;
  std::map<std::string, dds::Subscriber*> subscribers_;
  std::map<std::string, dds::Topic*> topics_;
};

}  // namespace swarmrl::fastdds
