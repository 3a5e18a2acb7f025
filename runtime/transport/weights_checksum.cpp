#include "runtime/transport/weights_checksum.h"

#include <cstddef>

namespace swarmrl::transport {

std::uint64_t weights_checksum(std::span<const float> params) {
  std::uint64_t h = 1469598103934665603ULL;
  for (const std::byte byte : std::as_bytes(params)) {
    h ^= std::to_integer<std::uint64_t>(byte);
    h *= 1099511628211ULL;
  }
  return h;
}

}  // namespace swarmrl::transport
