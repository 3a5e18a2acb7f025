#include "runtime/cyclonedds/internal/domain.h"

#include <map>
#include <mutex>

namespace swarmrl::cyclonedds {

std::shared_ptr<Domain> Domain::acquire(int id, const std::string& config) {
  static std::mutex mutex;
  static std::map<int, std::weak_ptr<Domain>> live;
  std::lock_guard lock(mutex);
  if (auto existing = live[id].lock()) return existing;
  const dds_entity_t handle = dds_create_domain(static_cast<dds_domainid_t>(id), config.c_str());
  if (handle < 0 && handle != DDS_RETCODE_PRECONDITION_NOT_MET) {
    throw transport::TransportError(
        dds_error("creating domain " + std::to_string(id) + " with configuration '" + config + "'", handle) +
        "; expected a valid Cyclone DDS XML configuration and domain id");
  }
  // PRECONDITION_NOT_MET: the domain already exists implicitly (a participant
  // made outside swarmrl); ours will join it with its configuration.
  std::shared_ptr<Domain> domain(new Domain(id, Entity(handle > 0 ? handle : 0)));
  live[id] = domain;
  return domain;
}

}  // namespace swarmrl::cyclonedds
