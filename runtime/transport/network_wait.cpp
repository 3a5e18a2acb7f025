#include "runtime/transport/network_wait.h"

#include <ifaddrs.h>
#include <net/if.h>
#include <netinet/in.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <thread>

namespace swarmrl::transport {

bool network_interface_up() {
  ifaddrs* list = nullptr;
  if (::getifaddrs(&list) != 0) return true;  // cannot tell: do not wait
  bool up = false;
  for (const ifaddrs* i = list; i != nullptr && !up; i = i->ifa_next) {
    const unsigned flags = i->ifa_flags;
    up = i->ifa_addr != nullptr && i->ifa_addr->sa_family == AF_INET && (flags & IFF_UP) &&
         (flags & IFF_RUNNING) && !(flags & IFF_LOOPBACK);
  }
  ::freeifaddrs(list);
  return up;
}

namespace {

bool set(const char* name) {
  const char* v = std::getenv(name);
  return v != nullptr && *v != '\0';
}

// Loopback only, or a vendor profile that chooses the interfaces: no wait.
bool interfaces_chosen(const TransportOptions& options) {
  const char* loopback = std::getenv("SWARMRL_LOOPBACK_ONLY");
  return options.loopback_only || (loopback != nullptr && std::string(loopback) == "1") ||
         !options.profile_file.empty() || set("FASTDDS_DEFAULT_PROFILES_FILE") ||
         set("FASTRTPS_DEFAULT_PROFILES_FILE") || set("CYCLONEDDS_URI");
}

void wait_until_up(const TransportOptions& options, const std::atomic<bool>& stop, const char* who,
                   const std::function<bool()>& network_up) {
  bool said = false;
  while (!network_up() && !stop.load()) {
    if (!said) {
      std::fprintf(stderr,
                   "%s: no network interface but loopback is up; waiting for one before joining "
                   "DDS domain %d (transport.loopback_only=true keeps a run on this host)\n",
                   who, options.domain);
      said = true;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(200));
  }
  if (said && !stop.load()) std::fprintf(stderr, "%s: a network interface is up; joining\n", who);
}

}  // namespace

const TransportOptions& wait_for_network(const TransportOptions& options,
                                         const std::atomic<bool>& stop, const char* who) {
  if (!interfaces_chosen(options)) wait_until_up(options, stop, who, network_interface_up);
  return options;
}

std::unique_ptr<Transport> make_transport_on_network(const TransportOptions& options,
                                                     const std::atomic<bool>& stop, const char* who,
                                                     const std::function<bool()>& network_up,
                                                     const TransportMaker& make) {
  if (interfaces_chosen(options)) return make(options);
  for (;;) {
    wait_until_up(options, stop, who, network_up);
    std::unique_ptr<Transport> transport = make(options);
    if (stop.load() || network_up()) return transport;
    std::fprintf(stderr,
                 "%s: the network interface went down while joining DDS domain %d; joining again "
                 "once it is up\n",
                 who, options.domain);
    transport.reset();  // this participant's interfaces are loopback only
  }
}

}  // namespace swarmrl::transport
