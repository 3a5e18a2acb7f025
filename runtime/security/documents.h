// The DDS-Security XML documents of a swarm (OMG DDS-Security 1.1, section
// 9.4): one governance document for the domain and one permissions document
// per identity, before they are signed. Plain text, no OpenSSL here.
//
// Least privilege per role (docs/security.md):
//   learner  publishes weights, progress, control; reads trajectories, actor_status, control,
//            progress (a second learner of its run)
//   actor    publishes trajectories, actor_status; reads weights, control
//   monitor  reads actor_status, progress, mission_state
//   mission  publishes mission_state; reads uav_command, uav_health of every UAV's partition
//   uav-K    publishes uav_command, uav_health only in its own partition (RUN/uav-K);
//            reads mission_state, weights
// Everything else is denied (<default>DENY</default>).
#pragma once

#include <string>
#include <vector>

namespace swarmrl::security {

// What the governance document protects beyond the payload of weights and
// trajectories (always encrypted):
//   data: discovery and liveliness encrypted, RTPS messages otherwise clear;
//   full: additionally every RTPS message encrypted (rtps_protection_kind).
enum class Protection { data, full };

// The documents cover domain ids 0..230: Cyclone DDS 0.10 cannot parse a
// range beyond its own largest domain id (230).
inline constexpr int kMaxSecureDomain = 230;
Protection parse_protection(
    const std::string& text);  // "data" | "full", else std::invalid_argument
const char* protection_name(Protection p);

enum class Role { learner, actor, monitor, mission, uav, bench };
// The role of an identity name: "learner", "actor-K", "monitor", "mission",
// "uav-K", "bench-*";
// std::invalid_argument for any other.
Role role_of(const std::string& identity);

std::string governance_xml(Protection protection);

struct Grant {
  std::string name;        // grant name
  std::string subject;     // RFC 2253 subject of the identity's certificate
  std::string not_before;  // ISO 8601 UTC, the certificate's validity
  std::string not_after;
  std::string partition;  // the runs this swarm may use ("*": any)
};
// The permissions of `identity` (its role's topics), one grant per
// certificate of the identity.
std::string permissions_xml(const std::string& identity, const std::vector<Grant>& grants);

}  // namespace swarmrl::security
