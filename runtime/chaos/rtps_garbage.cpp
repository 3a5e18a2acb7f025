#include "runtime/chaos/rtps_garbage.h"

#include <arpa/inet.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cstring>
#include <stdexcept>

namespace swarmrl::chaos {

namespace {

constexpr int kParticipantsPerHost = 10;
constexpr std::size_t kLargestDatagram = 1400;

}  // namespace

RtpsGarbage::RtpsGarbage(const std::vector<std::string>& hosts, int domain, std::uint64_t seed)
    : rng_(seed), buffer_(kLargestDatagram) {
  for (const auto& host : hosts) {
    in_addr a{};
    if (inet_pton(AF_INET, host.c_str(), &a) != 1) {
      throw std::invalid_argument("garbage host '" + host + "': expected an IPv4 address");
    }
    hosts_.push_back(a.s_addr);
  }
  // RTPS 2.x default ports of the domain (metatraffic and user, multicast and
  // unicast per participant id).
  const int base = 7400 + 250 * domain;
  ports_ = {static_cast<std::uint16_t>(base), static_cast<std::uint16_t>(base + 1)};
  for (int p = 0; p < kParticipantsPerHost; ++p) {
    ports_.push_back(static_cast<std::uint16_t>(base + 10 + 2 * p));
    ports_.push_back(static_cast<std::uint16_t>(base + 11 + 2 * p));
  }
  socket_ = ::socket(AF_INET, SOCK_DGRAM | SOCK_CLOEXEC, 0);
  if (socket_ < 0) throw std::runtime_error("cannot make a UDP socket for the RTPS garbage");
}

RtpsGarbage::~RtpsGarbage() {
  if (socket_ >= 0) ::close(socket_);
}

int RtpsGarbage::send_round() {
  int sent = 0;
  for (const std::uint32_t host : hosts_) {
    for (const std::uint16_t port : ports_) {
      const std::size_t size = rng_.uniform_int(kLargestDatagram + 1);
      for (std::size_t i = 0; i < size; ++i) buffer_[i] = static_cast<std::uint8_t>(rng_.next());
      // Half of them start as RTPS 2.3 from an unknown vendor: past the
      // header check, into the submessage parser.
      if (size >= 20 && rng_.uniform_int(2) == 0) {
        const std::uint8_t header[8] = {'R', 'T', 'P', 'S', 2, 3, 0xEE, 0xEE};
        std::memcpy(buffer_.data(), header, sizeof header);
      }
      sockaddr_in to{};
      to.sin_family = AF_INET;
      to.sin_addr.s_addr = host;
      to.sin_port = htons(port);
      if (::sendto(socket_, buffer_.data(), size, MSG_DONTWAIT, reinterpret_cast<sockaddr*>(&to),
                   sizeof to) >= 0) {
        ++sent;
      }
    }
  }
  return sent;
}

}  // namespace swarmrl::chaos
