// Why a secured swarm cannot use a Fast DDS Discovery Server (Debian 12's
// Fast DDS 2.9.1; docs/security.md#no-discovery-server-with-security), in one
// place for every setting that would ask for one:
//   - Discovery Server clients and servers never run the DDS-Security
//     handshake: only simple discovery (PDPSimple) hands a discovered
//     participant to SecurityManager::discovered_participant, PDPClient and
//     PDPServer do not, so no remote is ever authenticated and the security
//     manager refuses every protected endpoint of it ("Security manager
//     returns an error for writer ..."); nothing of the run matches.
//   - A secured server's GUID prefix is derived from its certificate
//     (PKI-DH), not the well-known 44.53.<id>.5f.45.50.52.4f.53.49.4d.41 its
//     clients expect, so clients given HOST:PORT never even reach it.
// The secure Discovery Server arrived in Fast DDS 2.10 (eProsima/Fast-DDS
// #3283). Falling back to an unsecured participant is never an option.
#pragma once

#include <string>

namespace swarmrl::security {

// "<setting> with DDS-Security (<security>): ...cause... expected ...": the
// message refusing a discovery server (`setting`, e.g. "--discovery-server
// 'h:11811'") together with a security directory (`security`, e.g.
// "--security 'keys'").
std::string discovery_server_refusal(const std::string& setting, const std::string& security);

}  // namespace swarmrl::security
