// The Cyclone DDS configuration string of a swarmrl participant, built from
// TransportOptions (no Cyclone type here, so it is unit-testable).
//
// Cyclone reads a comma-separated list of XML fragments and files, later
// entries overriding earlier ones. swarmrl passes its built-in setup for
// large samples first, then the user's file (options.profile_file, else the
// CYCLONEDDS_URI environment value), so a deploy/cyclonedds.xml can change
// any of it.
#pragma once

#include <string>

#include "runtime/transport/transport.h"

namespace swarmrl::cyclonedds {

// Built-in settings: 64 KB datagrams with ~62 KB fragments (an 8 MB sample
// is ~130 datagrams, not 6000 of the 1344 B default), socket buffers of
// kSocketBufferBytes, a writer-history high-water mark above the largest
// sample, and a participant lease of 2 x options.liveliness_lease_s (as the
// Fast DDS backend sets), so a killed process is forgotten after two leases.
//
// shared_memory without udp means "this host only": Cyclone's shared-memory
// path (iceoryx) carries only fixed-size types of volatile KEEP_LAST topics
// and needs a RouDi daemon, so swarmrl's variable-size samples go over UDP on
// the loopback interface, which never leaves the host. With udp on, Cyclone
// picks its usual interface (and host-local peers still reach each other).
std::string builtin_config_xml(const transport::TransportOptions& options);

// builtin_config_xml(), then "file://<profile>" when options.profile_file or
// `env_uri` (the value of CYCLONEDDS_URI, may be null) is set. Throws
// TransportError for a profile file that cannot be read or for both
// transports off.
std::string domain_config(const transport::TransportOptions& options, const char* env_uri);

inline constexpr long long kSocketBufferBytes = 4LL * 1024 * 1024;
inline constexpr long long kMaxMessageBytes = 65500;
inline constexpr long long kFragmentBytes = 62000;
// Participants one host may hold on one domain over loopback: a fielded
// swarm of env::kMaxUavs UAV processes with its mission, monitors and a
// training beside it. Loopback has no multicast, so Cyclone numbers the
// participants (ParticipantIndex auto) and stops at MaxAutoParticipantIndex,
// by default 9: the tenth UAV process of a mission failed to start.
inline constexpr int kMaxLoopbackParticipants = 100;

}  // namespace swarmrl::cyclonedds
