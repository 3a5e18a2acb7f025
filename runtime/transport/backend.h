// How make_transport() finds the backends compiled in. Each backend folder
// registers `VENDOR` and a factory function with swarmrl_add_transport_backend()
// (runtime/transport/CMakeLists.txt); CMake generates the constant table
// compiled_backends() from those registrations, so adding a vendor touches no
// existing source file. The factory must be declared in swarmrl::transport as
//   std::unique_ptr<Transport> FACTORY(const TransportOptions&);
#pragma once

#include <memory>
#include <span>

#include "runtime/transport/transport.h"

namespace swarmrl::transport {

struct BackendEntry {
  const char* vendor;
  std::unique_ptr<Transport> (*make)(const TransportOptions&);
};

// Generated at configure time (backends_generated.cpp in the build tree).
std::span<const BackendEntry> compiled_backends();

}  // namespace swarmrl::transport
