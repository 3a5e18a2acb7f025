#include "runtime/fastdds/internal/participant.h"

#include <cstdlib>
#include <memory>

#include <fastdds/rtps/attributes/ServerAttributes.h>
#include <fastdds/rtps/common/Locator.h>
#include <fastdds/rtps/transport/UDPv4TransportDescriptor.h>
#include <fastdds/rtps/transport/shared_mem/SharedMemTransportDescriptor.h>
#include <fastrtps/utils/IPLocator.h>
#include <fastdds/dds/domain/DomainParticipantFactory.hpp>

#include "runtime/security/discovery_server.h"
#include "runtime/security/identity_check.h"
#include "runtime/transport/vendor_log.h"

namespace swarmrl::fastdds {

using transport::TransportError;

namespace {

constexpr std::uint32_t kSocketBufferBytes = 4 * 1024 * 1024;

std::string profiles_file(const transport::TransportOptions& options) {
  if (!options.profile_file.empty()) return options.profile_file;
  // FASTDDS_... (Fast DDS 3.x's name, the one swarmrl documents), then
  // FASTRTPS_... (the name Fast DDS 2.9 itself reads).
  for (const char* name : {"FASTDDS_DEFAULT_PROFILES_FILE", "FASTRTPS_DEFAULT_PROFILES_FILE"}) {
    const char* env = std::getenv(name);
    if (env != nullptr && *env != '\0') return std::string(env);
  }
  return std::string();
}

// Whatever the transports (built-in setup or a profile file): UDPv4 only on
// 127.0.0.1, explicit unicast locators (which replace the default multicast
// ones) and the local host as initial peer, so no packet leaves the host.
void restrict_to_loopback(dds::DomainParticipantQos& qos) {
  auto& transports = qos.transport();
  if (transports.use_builtin_transports) {
    transports.use_builtin_transports = false;
    transports.user_transports.push_back(
        std::make_shared<eprosima::fastdds::rtps::SharedMemTransportDescriptor>());
    transports.user_transports.push_back(
        std::make_shared<eprosima::fastdds::rtps::UDPv4TransportDescriptor>());
  }
  bool has_udp = false;
  for (auto& descriptor : transports.user_transports) {
    if (auto udp = std::dynamic_pointer_cast<eprosima::fastdds::rtps::UDPv4TransportDescriptor>(
            descriptor)) {
      udp->interfaceWhiteList.assign({"127.0.0.1"});
      // Unicast discovery reaches participant ids 0..31 on this host.
      udp->maxInitialPeersRange = 32;
      has_udp = true;
    }
  }
  if (!has_udp) return;  // shared memory never leaves the host
  eprosima::fastrtps::rtps::Locator_t local;
  eprosima::fastrtps::rtps::IPLocator::setIPv4(local, 127, 0, 0, 1);
  auto& builtin = qos.wire_protocol().builtin;
  builtin.metatrafficUnicastLocatorList.clear();
  builtin.metatrafficMulticastLocatorList.clear();
  builtin.metatrafficUnicastLocatorList.push_back(local);
  builtin.initialPeersList.push_back(local);
  qos.wire_protocol().default_unicast_locator_list.clear();
  qos.wire_protocol().default_multicast_locator_list.clear();
  qos.wire_protocol().default_unicast_locator_list.push_back(local);
}

// The OMG builtin plugins (Fast DDS 2.9 property names) on the files of one
// identity, each checked by check_identity() first. Fast DDS takes only
// "file://" URIs (Cyclone takes "file:").
void enable_security(dds::DomainParticipantQos& qos, const transport::TransportOptions& options) {
  const auto files =
      security::check_identity(options.security_dir, options.security_identity, "fastdds");
  auto& props = qos.properties().properties();
  const auto set = [&props](const char* name, const std::string& value) {
    props.emplace_back(name, value);
  };
  set("dds.sec.auth.plugin", "builtin.PKI-DH");
  set("dds.sec.auth.builtin.PKI-DH.identity_ca", "file://" + files.identity_ca);
  set("dds.sec.auth.builtin.PKI-DH.identity_certificate", "file://" + files.identity_certificate);
  set("dds.sec.auth.builtin.PKI-DH.private_key", "file://" + files.private_key);
  set("dds.sec.access.plugin", "builtin.Access-Permissions");
  set("dds.sec.access.builtin.Access-Permissions.permissions_ca", "file://" + files.permissions_ca);
  set("dds.sec.access.builtin.Access-Permissions.governance", "file://" + files.governance);
  set("dds.sec.access.builtin.Access-Permissions.permissions", "file://" + files.permissions);
  set("dds.sec.crypto.plugin", "builtin.AES-GCM-GMAC");
}

// With security, any Discovery Server role (from options.discovery_server or
// from a profile: CLIENT, SUPER_CLIENT, SERVER, BACKUP) is refused: Fast DDS
// 2.9.1 never authenticates through one (security/discovery_server.h).
void refuse_discovery_server(const dds::DomainParticipantQos& qos,
                             const transport::TransportOptions& options,
                             const std::string& profile) {
  using eprosima::fastrtps::rtps::DiscoveryProtocol_t;
  const auto protocol = qos.wire_protocol().builtin.discovery_config.discoveryProtocol;
  if (protocol != DiscoveryProtocol_t::CLIENT && protocol != DiscoveryProtocol_t::SUPER_CLIENT &&
      protocol != DiscoveryProtocol_t::SERVER && protocol != DiscoveryProtocol_t::BACKUP) {
    return;
  }
  const std::string setting =
      options.discovery_server.empty()
          ? "the Fast DDS profile '" + profile + "' (a Discovery Server discoveryProtocol)"
          : "discovery server '" + options.discovery_server + "'";
  throw TransportError("fastdds: " + security::discovery_server_refusal(
                                         setting, "security dir '" + options.security_dir + "'"));
}

}  // namespace

dds::DomainParticipantQos participant_qos(const transport::TransportOptions& options) {
  auto* factory = dds::DomainParticipantFactory::get_instance();
  dds::DomainParticipantQos qos = dds::PARTICIPANT_QOS_DEFAULT;
  const std::string profile = profiles_file(options);
  if (!profile.empty()) {
    // The file's default participant (is_default_profile) wins. Fast DDS 2.9
    // reads only FASTRTPS_DEFAULT_PROFILES_FILE by itself (FASTDDS_... is
    // the 3.x name), and load_XML_profiles_file does not update the
    // factory's default QoS: load_profiles() first, then reset the default
    // to the XML one, else the file is parsed and silently ignored.
    factory->load_profiles();
    if (factory->load_XML_profiles_file(profile) != ReturnCode_t::RETCODE_OK) {
      throw TransportError("fastdds: cannot load XML profiles file '" + profile +
                           "'; expected a Fast DDS <profiles> document");
    }
    factory->set_default_participant_qos(dds::PARTICIPANT_QOS_DEFAULT);
    qos = factory->get_default_participant_qos();
  } else {
    if (!options.shared_memory && !options.udp) {
      throw TransportError(
          "fastdds: shared_memory and udp both off; expected at least one transport");
    }
    qos.transport().use_builtin_transports = false;
    if (options.shared_memory) {
      if (options.shm_segment_bytes < 1024 * 1024 || options.shm_segment_bytes > (1LL << 31)) {
        throw TransportError(
            "fastdds: shm_segment_bytes " + std::to_string(options.shm_segment_bytes) +
            " out of range; expected 1 MiB .. 2 GiB, larger than the largest sample");
      }
      auto shm = std::make_shared<eprosima::fastdds::rtps::SharedMemTransportDescriptor>();
      // Bigger than the largest sample (8 MB weights); the 512 KiB default drops them.
      shm->segment_size(static_cast<std::uint32_t>(options.shm_segment_bytes));
      qos.transport().user_transports.push_back(shm);
    }
    if (options.udp) {
      auto udp = std::make_shared<eprosima::fastdds::rtps::UDPv4TransportDescriptor>();
      // Large samples arrive as bursts of 64 KB fragments: big socket buffers
      // avoid losses (and NACK round trips) on the receiving side.
      udp->sendBufferSize = kSocketBufferBytes;
      udp->receiveBufferSize = kSocketBufferBytes;
      qos.transport().user_transports.push_back(udp);
    }
    auto& discovery = qos.wire_protocol().builtin.discovery_config;
    // A killed participant is forgotten after about two leases.
    const double lease = std::max(1.0, 2.0 * options.liveliness_lease_s);
    discovery.leaseDuration = eprosima::fastrtps::Duration_t(lease);
    discovery.leaseDuration_announcementperiod = eprosima::fastrtps::Duration_t(lease / 4.0);
  }
  if (options.loopback_only) restrict_to_loopback(qos);
  if (!options.discovery_server.empty()) {
    if (profile.empty() && !options.udp) {
      throw TransportError("fastdds: discovery server '" + options.discovery_server +
                           "' needs the UDPv4 transport; expected udp on");
    }
    auto& discovery = qos.wire_protocol().builtin.discovery_config;
    eprosima::fastdds::rtps::RemoteServerList_t servers;
    if (!eprosima::fastdds::rtps::load_environment_server_info(options.discovery_server, servers)) {
      throw TransportError("fastdds: bad discovery server '" + options.discovery_server +
                           "'; expected HOST:PORT[;HOST:PORT...]");
    }
    discovery.discoveryProtocol = eprosima::fastrtps::rtps::DiscoveryProtocol_t::CLIENT;
    discovery.m_DiscoveryServers = servers;
  }
  if (!options.security_dir.empty()) {
    refuse_discovery_server(qos, options, profile);
    enable_security(qos, options);
  }
  qos.name(options.participant_name);
  return qos;
}

Participant::Participant(const transport::TransportOptions& options)
    : security_identity_(options.security_dir.empty() ? std::string() : options.security_identity),
      run_partition_(options.partition) {
  auto* factory = dds::DomainParticipantFactory::get_instance();
  const dds::DomainParticipantQos qos = participant_qos(options);  // checks the identity first
  log_route_.emplace(log_sink(),
                     transport::process_of(options.participant_name, options.partition));
  participant_ = factory->create_participant(options.domain, qos);
  if (participant_ == nullptr) {
    throw TransportError("fastdds: cannot create a participant on domain " +
                         std::to_string(options.domain) +
                         (options.security_dir.empty()
                              ? std::string()
                              : " with DDS-Security identity '" + options.security_identity +
                                    "' of " + options.security_dir));
  }
  try {
    publisher(run_partition_);  // a bad partition fails here, not at the first endpoint
    subscriber(run_partition_);
  } catch (const TransportError&) {
    participant_->delete_contained_entities();
    factory->delete_participant(participant_);
    throw;
  }
}

// The publisher or subscriber of partition `name` in `groups`, created with
// `qos` (the default of its kind) on first use.
template <class Group, class Qos, class Create>
Group* Participant::group(std::map<std::string, Group*>& groups, const std::string& partition,
                          Qos qos, Create create, const char* kind) {
  const std::string& name = partition.empty() ? run_partition_ : partition;
  std::lock_guard lock(mutex_);
  auto it = groups.find(name);
  if (it != groups.end()) return it->second;
  qos.partition().push_back(name.c_str());
  Group* created = create(qos);
  if (created == nullptr)
    throw TransportError(std::string("fastdds: cannot create a ") + kind + " for partition '" +
                         name + "'");
  groups.emplace(name, created);
  return created;
}

dds::Publisher* Participant::publisher(const std::string& partition) {
  return group(
      publishers_, partition, dds::PUBLISHER_QOS_DEFAULT,
      [this](const dds::PublisherQos& q) { return participant_->create_publisher(q); },
      "publisher");
}

dds::Subscriber* Participant::subscriber(const std::string& partition) {
  return group(
      subscribers_, partition, dds::SUBSCRIBER_QOS_DEFAULT,
      [this](const dds::SubscriberQos& q) { return participant_->create_subscriber(q); },
      "subscriber");
}

Participant::~Participant() {
  participant_->delete_contained_entities();
  dds::DomainParticipantFactory::get_instance()->delete_participant(participant_);
}

std::string Participant::refusal_hint(const char* action) const {
  if (security_identity_.empty()) return {};
  return " (refused by access control: the DDS-Security permissions of '" + security_identity_ +
         "' do not allow it to " + action + " this topic)";
}

dds::Topic* Participant::topic(const std::string& name, dds::TypeSupport type) {
  std::lock_guard lock(mutex_);
  auto it = topics_.find(name);
  if (it != topics_.end()) return it->second;
  if (type.register_type(participant_) != ReturnCode_t::RETCODE_OK &&
      participant_->find_type(type.get_type_name()).empty()) {
    throw TransportError("fastdds: cannot register type " + type.get_type_name());
  }
  dds::Topic* topic =
      participant_->create_topic(name, type.get_type_name(), dds::TOPIC_QOS_DEFAULT);
  if (topic == nullptr) throw TransportError("fastdds: cannot create topic " + name);
  topics_.emplace(name, topic);
  return topic;
}

}  // namespace swarmrl::fastdds
