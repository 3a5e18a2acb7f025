// UDP datagrams that are not RTPS, or are RTPS with broken submessages, sent
// to the ports a DDS domain listens on (the RTPS 2.x default port mapping,
// which Fast DDS and Cyclone DDS both use: PB 7400, DG 250, PG 2, d0 0,
// d1 10, d2 1, d3 11; participants 0..9 of each host). For the flood
// (flood.h): what a broken or hostile device on the network sends.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "env/rng.h"

namespace swarmrl::chaos {

class RtpsGarbage {
 public:
  // One UDP socket; throws std::invalid_argument for a host that is not an
  // IPv4 address, std::runtime_error if no socket can be made.
  RtpsGarbage(const std::vector<std::string>& hosts, int domain, std::uint64_t seed);
  ~RtpsGarbage();
  RtpsGarbage(const RtpsGarbage&) = delete;
  RtpsGarbage& operator=(const RtpsGarbage&) = delete;

  // One datagram to each port of each host; returns how many were sent.
  int send_round();

 private:
  int socket_ = -1;
  std::vector<std::uint32_t> hosts_;  // network byte order
  std::vector<std::uint16_t> ports_;
  env::Rng rng_;
  std::vector<std::uint8_t> buffer_;
};

}  // namespace swarmrl::chaos
