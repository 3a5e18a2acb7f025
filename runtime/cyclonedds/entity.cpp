#include "runtime/cyclonedds/internal/entity.h"

namespace swarmrl::cyclonedds {

std::string dds_error(const std::string& what, dds_return_t rc) {
  return "cyclonedds: " + what + " failed: " + dds_strretcode(rc);
}

dds_entity_t check_entity(dds_entity_t handle, const std::string& what) {
  if (handle < 0) throw transport::TransportError(dds_error(what, handle));
  return handle;
}

}  // namespace swarmrl::cyclonedds
