#include "runtime/cyclonedds/internal/cyclonedds_transport.h"

#include <cstdlib>

#include "runtime/cyclonedds/internal/domain_config.h"
#include "runtime/cyclonedds/internal/endpoints.h"
#include "runtime/security/identity_check.h"
#include "runtime/transport/vendor_log.h"

namespace swarmrl::transport {

// Registered with swarmrl_add_transport_backend() (CMakeLists.txt).
std::unique_ptr<Transport> make_cyclonedds_transport(const TransportOptions& options) {
  return std::make_unique<cyclonedds::CycloneTransport>(options);
}

}  // namespace swarmrl::transport

namespace swarmrl::cyclonedds {

namespace {

// The OMG builtin plugins as participant QoS properties (Cyclone DDS 0.10:
// dds.sec.*; Debian's libddsc finds the libraries in its libddsc0debian/
// folder by their short names), on the files of one identity, each checked
// by check_identity() first.
void enable_security(dds_qos_t* qos, const security::IdentityFiles& files) {
  const auto set = [qos](const char* name, const std::string& value) {
    dds_qset_prop(qos, name, value.c_str());
  };
  set("dds.sec.auth.library.path", "dds_security_auth");
  set("dds.sec.auth.library.init", "init_authentication");
  set("dds.sec.auth.library.finalize", "finalize_authentication");
  set("dds.sec.crypto.library.path", "dds_security_crypto");
  set("dds.sec.crypto.library.init", "init_crypto");
  set("dds.sec.crypto.library.finalize", "finalize_crypto");
  set("dds.sec.access.library.path", "dds_security_ac");
  set("dds.sec.access.library.init", "init_access_control");
  set("dds.sec.access.library.finalize", "finalize_access_control");
  set("dds.sec.auth.identity_ca", "file:" + files.identity_ca);
  set("dds.sec.auth.identity_certificate", "file:" + files.identity_certificate);
  set("dds.sec.auth.private_key", "file:" + files.private_key);
  set("dds.sec.access.permissions_ca", "file:" + files.permissions_ca);
  set("dds.sec.access.governance", "file:" + files.governance);
  set("dds.sec.access.permissions", "file:" + files.permissions);
}

std::optional<security::IdentityFiles> checked_identity(
    const transport::TransportOptions& options) {
  if (options.security_dir.empty()) return std::nullopt;
  return security::check_identity(options.security_dir, options.security_identity, "cyclonedds");
}

}  // namespace

CycloneTransport::CycloneTransport(const transport::TransportOptions& options)
    : options_(options),
      security_files_(
          checked_identity(options)),  // before the domain: nothing starts on a bad file
      // Before the domain: what Cyclone logs while it starts is ours too.
      log_route_(log_sink(), transport::process_of(options.participant_name, options.partition)),
      domain_(
          Domain::acquire(options.domain, domain_config(options, std::getenv("CYCLONEDDS_URI")))) {
  Qos pp_qos;
  dds_qset_entity_name(pp_qos.get(), options_.participant_name.c_str());
  const bool secure = security_files_.has_value();
  if (secure) enable_security(pp_qos.get(), *security_files_);
  participant_ = Entity(check_entity(
      dds_create_participant(static_cast<dds_domainid_t>(options_.domain), pp_qos.get(), nullptr),
      "creating a participant on domain " + std::to_string(options_.domain) +
          (secure ? " with DDS-Security identity '" + options_.security_identity + "' of " +
                        options_.security_dir
                  : std::string())));
  group(transport::Endpoint::writer, options_.partition);  // a bad partition fails here
  group(transport::Endpoint::reader, options_.partition);
}

dds_entity_t CycloneTransport::group(transport::Endpoint side, const std::string& partition) {
  const bool writer = side == transport::Endpoint::writer;
  const std::string& name = partition.empty() ? options_.partition : partition;
  std::lock_guard lock(mutex_);
  auto& groups = writer ? publishers_ : subscribers_;
  auto it = groups.find(name);
  if (it != groups.end()) return it->second.get();
  Qos qos;
  partition_qos(name, qos);
  Entity created(
      check_entity(writer ? dds_create_publisher(participant_.get(), qos.get(), nullptr)
                          : dds_create_subscriber(participant_.get(), qos.get(), nullptr),
                   std::string(writer ? "creating the publisher" : "creating the subscriber") +
                       " of partition '" + name + "'"));
  const dds_entity_t handle = created.get();
  groups.emplace(name, std::move(created));
  return handle;
}

CycloneTransport::Topic CycloneTransport::topic(TopicKind kind,
                                                const dds_topic_descriptor_t* descriptor,
                                                dds_topic_filter_sample_fn admission) {
  std::lock_guard lock(mutex_);
  auto it = topics_.find(kind);
  if (it == topics_.end()) {
    const char* name = transport::topic_name(kind);
    Entity created(
        check_entity(dds_create_topic(participant_.get(), descriptor, name, nullptr, nullptr),
                     std::string("creating topic ") + name));
    if (admission) set_admission_filter(created.get(), admission);
    it = topics_.emplace(kind, std::move(created)).first;
  }
  return {kind, it->second.get()};
}

Entity CycloneTransport::make_endpoint(transport::Endpoint side, const Topic& topic,
                                       const std::string& partition) {
  const bool writer = side == transport::Endpoint::writer;
  const TopicKind kind = topic.kind;
  const dds_entity_t t = topic.handle;
  Qos qos;
  (writer ? writer_qos : reader_qos)(kind, options_, qos);
  const dds_entity_t in = group(side, partition);
  const dds_entity_t created = writer ? dds_create_writer(in, t, qos.get(), nullptr)
                                      : dds_create_reader(in, t, qos.get(), nullptr);
  return Entity(check_entity(
      created, std::string(writer ? "creating a writer of " : "creating a reader of ") +
                   transport::topic_name(kind)));
}

}  // namespace swarmrl::cyclonedds
