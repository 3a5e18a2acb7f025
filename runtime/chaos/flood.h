// A rogue participant for chaos tests (`swarmrl flood`, docs/commands.md):
// on every swarmrl topic of a run (and of a fielded mission's partitions), at
// a fixed rate, samples whose fields are random (random_message.h) and whose
// run header is, half the time, copied from the run's own weights, so that
// they pass the cheap checks and meet the deep ones; and, optionally, UDP
// datagrams of random bytes and of broken RTPS to the domain's ports
// (rtps_garbage.h). Every sample is wrong: fragments and weights by
// construction (a shape or checksum that cannot match), the rest by their
// random fields; none is a forged command of the run's learner (a Control
// never carries the learner's id). Nothing of it may be trained on, stop a
// process, or grow one's memory without bound.
#pragma once

#include <atomic>
#include <cstdint>
#include <string>
#include <vector>

#include "runtime/transport/transport.h"

namespace swarmrl::chaos {

struct FloodSettings {
  transport::TransportOptions transport;  // partition: the run flooded
  std::string mission;                    // non-empty: also its mission topics
  int mission_uavs = 4;                   // UAV partitions flooded of `mission`
  double rate_hz = 200;                   // samples per second on each topic
  double seconds = 0;                     // 0: until stopped
  std::size_t max_elements = 4096;        // longest vector of a sample
  std::uint64_t seed = 1;
  std::vector<std::string> garbage_hosts;  // IPv4 hosts sent RTPS garbage
};

struct FloodCounts {
  std::uint64_t written = 0;         // samples written, every topic
  std::uint64_t write_failures = 0;  // write() false (back-pressure)
  std::uint64_t mimicked = 0;        // of them with the run's own header
  std::uint64_t datagrams = 0;       // garbage datagrams sent
  bool heard_run = false;            // the run's weights were seen
};

// Floods until `seconds` pass or `stop` is set; throws TransportError if the
// participant cannot be made.
FloodCounts run_flood(const FloodSettings& settings, const std::atomic<bool>& stop);

}  // namespace swarmrl::chaos
