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

}  // namespace

const TransportOptions& wait_for_network(const TransportOptions& options,
                                         const std::atomic<bool>& stop, const char* who) {
  const char* loopback = std::getenv("SWARMRL_LOOPBACK_ONLY");
  if (options.loopback_only || (loopback != nullptr && std::string(loopback) == "1") ||
      !options.profile_file.empty() || set("FASTDDS_DEFAULT_PROFILES_FILE") ||
      set("FASTRTPS_DEFAULT_PROFILES_FILE") || set("CYCLONEDDS_URI")) {
    return options;
  }
  bool said = false;
  while (!network_interface_up() && !stop.load()) {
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
  return options;
}

}  // namespace swarmrl::transport
