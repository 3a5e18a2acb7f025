#include <cstdlib>
#include <sstream>

#include "runtime/transport/backend.h"
#include "runtime/transport/transport.h"

namespace swarmrl::transport {

std::vector<std::string> available_vendors() {
  std::vector<std::string> names;
  for (const auto& entry : compiled_backends()) names.emplace_back(entry.vendor);
  return names;
}

std::unique_ptr<Transport> make_transport(const TransportOptions& options) {
  if (options.partition.empty()) {
    throw TransportError("transport: empty partition; expected the run name");
  }
  if (options.domain < 0 || options.domain > 232) {
    throw TransportError("transport: domain id " + std::to_string(options.domain) +
                         " out of range; expected 0..232");
  }
  // SWARMRL_LOOPBACK_ONLY=1 keeps every participant of this process on
  // loopback whatever its options say (the tests set it for all they start).
  TransportOptions resolved = options;
  if (const char* env = std::getenv("SWARMRL_LOOPBACK_ONLY"); env != nullptr && env == std::string("1")) {
    resolved.loopback_only = true;
  }
  for (const auto& entry : compiled_backends()) {
    if (resolved.vendor == entry.vendor) return entry.make(resolved);
  }
  std::ostringstream msg;
  msg << "transport: vendor '" << options.vendor << "' is not built in; expected one of:";
  for (const auto& name : available_vendors()) msg << " " << name;
  if (compiled_backends().empty()) msg << " (none: configure with SWARMRL_WITH_FASTDDS=ON)";
  throw TransportError(msg.str());
}

}  // namespace swarmrl::transport
