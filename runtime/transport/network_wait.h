// A DDS participant chooses its network interfaces when it is created and
// does not look again: one created while its host's link is down stays on
// loopback and never meets the others when the link comes back (found by
// the soak, bench/soak.sh; docs/design.md, "Error policy"). So a process
// waits for an interface before it creates its participant, and creates it
// again if the interface was gone by the time it was created.
#pragma once

#include <atomic>
#include <functional>
#include <memory>

#include "runtime/transport/transport.h"

namespace swarmrl::transport {

// Whether an interface other than loopback is up, has carrier and an IPv4
// address.
bool network_interface_up();

// Waits until network_interface_up() or `stop`, saying once (prefixed with
// `who`) what it waits for. Returns at once when the options keep DDS on
// loopback (also SWARMRL_LOOPBACK_ONLY=1) or a vendor profile chooses the
// interfaces (profile_file, FASTDDS_DEFAULT_PROFILES_FILE,
// FASTRTPS_DEFAULT_PROFILES_FILE, CYCLONEDDS_URI). Returns `options`.
const TransportOptions& wait_for_network(const TransportOptions& options,
                                         const std::atomic<bool>& stop, const char* who);

// make(options) once wait_for_network() returned, and again (after waiting
// again) while the interface is no longer up when make() has returned: a
// link cut between the wait and the participant choosing its interfaces
// left it on loopback for good (bench/mission_soak.sh: a UAV started as its
// host's link went down never joined a mission and never stopped).
// `network_up` and `make` are the real ones but in tests.
using TransportMaker = std::function<std::unique_ptr<Transport>(const TransportOptions&)>;
std::unique_ptr<Transport> make_transport_on_network(
    const TransportOptions& options, const std::atomic<bool>& stop, const char* who,
    const std::function<bool()>& network_up = network_interface_up,
    const TransportMaker& make = make_transport);

}  // namespace swarmrl::transport
