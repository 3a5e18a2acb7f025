// The Cyclone DDS domain a participant lives in, configured in code.
//
// Cyclone configures a domain once per process: dds_create_domain() with a
// configuration string makes an explicit domain, and a second call for the
// same id fails; deleting the domain deletes every participant in it. So two
// transports of one process on one domain id (tests do that) must share one
// domain handle and the last one to go deletes it. The table of live domains
// mirrors the library's own process-wide domain table; it is the backend's
// only process-wide state and holds nothing but weak references.
#pragma once

#include <memory>
#include <string>

#include "runtime/cyclonedds/internal/entity.h"

namespace swarmrl::cyclonedds {

class Domain {
 public:
  // The live domain `id` of this process, else a new one with `config`
  // (the first transport's configuration wins for later ones on the same id).
  static std::shared_ptr<Domain> acquire(int id, const std::string& config);

  Domain(const Domain&) = delete;
  Domain& operator=(const Domain&) = delete;
  [[nodiscard]] int id() const { return id_; }

 private:
  Domain(int id, Entity handle) : id_(id), handle_(std::move(handle)) {}
  int id_;
  Entity handle_;  // empty when the domain existed without us (implicit)
};

}  // namespace swarmrl::cyclonedds
