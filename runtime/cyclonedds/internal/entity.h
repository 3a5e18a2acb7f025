// RAII ownership of one Cyclone DDS entity handle (participant, topic,
// publisher, subscriber, reader, writer, waitset, condition). dds_delete()
// also deletes an entity's children, so owners declare children after their
// parents (members are destroyed in reverse order) and nothing is deleted
// twice: a child deleted by its parent's dds_delete is simply never touched.
#pragma once

#include <dds/dds.h>

#include <string>
#include <utility>

#include "runtime/transport/transport.h"

namespace swarmrl::cyclonedds {

// "cyclonedds: <what> failed: <Cyclone's reason>" for a negative return code.
[[nodiscard]] std::string dds_error(const std::string& what, dds_return_t rc);

// Throws TransportError unless `handle` is a valid entity (>0).
dds_entity_t check_entity(dds_entity_t handle, const std::string& what);

class Entity {
 public:
  Entity() = default;
  explicit Entity(dds_entity_t handle) : handle_(handle) {}
  Entity(const Entity&) = delete;
  Entity& operator=(const Entity&) = delete;
  Entity(Entity&& other) noexcept : handle_(std::exchange(other.handle_, 0)) {}
  Entity& operator=(Entity&& other) noexcept {
    if (this != &other) {
      reset();
      handle_ = std::exchange(other.handle_, 0);
    }
    return *this;
  }
  ~Entity() { reset(); }

  [[nodiscard]] dds_entity_t get() const { return handle_; }
  explicit operator bool() const { return handle_ > 0; }

  void reset() {
    if (handle_ > 0) (void)dds_delete(handle_);
    handle_ = 0;
  }

 private:
  dds_entity_t handle_ = 0;
};

}  // namespace swarmrl::cyclonedds
