// The transport interface: topics, QoS and the factory, with no vendor type.
// A backend (runtime/fastdds/, runtime/cyclonedds/, ...) is one folder that
// implements Transport and registers itself with swarmrl_add_transport_backend()
// in its CMakeLists.txt; make_transport() dispatches on options.vendor to the
// backends compiled in (see backends.h).
//
// Topics and QoS (DESIGN.md), identical for every backend:
//   swarmrl/weights       PolicyWeights      RELIABLE TRANSIENT_LOCAL KEEP_LAST 1
//   swarmrl/trajectories  TrajectoryFragment RELIABLE VOLATILE, writer KEEP_ALL bounded
//                         by trajectory_history_depth (write blocks, then fails:
//                         back-pressure), reader KEEP_LAST trajectory_history_depth*8
//   swarmrl/actor_status  ActorStatus        RELIABLE VOLATILE KEEP_LAST 1 keyed by actor_id,
//                         liveliness AUTOMATIC, lease liveliness_lease_s
//   swarmrl/progress      TrainingProgress   RELIABLE TRANSIENT_LOCAL KEEP_LAST 100
//   swarmrl/control       Control            RELIABLE TRANSIENT_LOCAL KEEP_LAST 1
// Every topic's publisher and subscriber carry options.partition (the run name).
#pragma once

#include <chrono>
#include <cstdint>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "messages.h"

namespace swarmrl::transport {

// Setting up a participant or an entity failed (bad profile file, domain id out
// of range, unknown vendor, ...). Ends a command with a clear message.
class TransportError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

inline constexpr const char* kWeightsTopic = "swarmrl/weights";
inline constexpr const char* kTrajectoriesTopic = "swarmrl/trajectories";
inline constexpr const char* kActorStatusTopic = "swarmrl/actor_status";
inline constexpr const char* kProgressTopic = "swarmrl/progress";
inline constexpr const char* kControlTopic = "swarmrl/control";
inline constexpr int kProgressHistoryDepth = 100;

struct TransportOptions {
  std::string vendor = "fastdds";  // one of available_vendors()
  int domain = 0;                  // DDS domain id
  std::string partition;           // the run name; required (non-empty)
  std::string participant_name = "swarmrl";
  // Built-in transports, used when no profile file is given. At least one.
  bool shared_memory = true;
  bool udp = true;
  // Shared-memory segment size; must exceed the largest sample (8 MB weights).
  std::int64_t shm_segment_bytes = 32LL * 1024 * 1024;
  // Vendor XML profile file (Fast DDS profiles / Cyclone URI); empty: the
  // vendor's environment variable if set, else the built-in setup above.
  std::string profile_file;
  // Fast DDS Discovery Server "HOST:PORT" to connect to as a client; empty:
  // ROS_DISCOVERY_SERVER if set, else multicast discovery.
  std::string discovery_server;
  double liveliness_lease_s = 5.0;
  // UDP only on 127.0.0.1 / lo and discovery by unicast to local peers: no
  // packet leaves the host (single-host runs, tests).
  bool loopback_only = false;
  // Fragments an actor's writer may hold unacknowledged before write() blocks.
  int trajectory_history_depth = 4;
  // How long a blocked reliable write() waits before it reports failure.
  std::chrono::milliseconds max_blocking = std::chrono::milliseconds(200);
};

template <class T>
class Writer {
 public:
  virtual ~Writer() = default;
  // Publishes one sample. False when the bounded history stayed full for
  // options.max_blocking (back-pressure) or the vendor refused it.
  virtual bool write(const T& sample) = 0;
  // Readers currently matched (same topic, type and partition).
  virtual int matched() const = 0;
  // Waits until at least `count` readers are matched; false on timeout.
  virtual bool wait_for_matched(int count, std::chrono::milliseconds timeout) const = 0;
};

template <class T>
class Reader {
 public:
  virtual ~Reader() = default;
  // Takes the oldest available sample into `out`, waiting up to `timeout`.
  // False on timeout (out untouched). Samples that fail to deserialize are
  // dropped by the backend and counted in undecodable().
  virtual bool take(T& out, std::chrono::milliseconds timeout) = 0;
  virtual int matched() const = 0;
  virtual bool wait_for_matched(int count, std::chrono::milliseconds timeout) const = 0;
  virtual std::uint64_t undecodable() const { return 0; }
};

// The actor_status reader also reports actors whose writer lost liveliness
// (process killed, lease expired) or was disposed/unregistered.
class ActorStatusReader : public Reader<ActorStatus> {
 public:
  // Actor ids that lost liveliness since the previous call, each once per loss.
  virtual std::vector<std::int32_t> take_lost_actors() = 0;
};

// One DomainParticipant in options.domain with the transports of options.
// Entities made by a Transport must be destroyed before it (RAII order).
class Transport {
 public:
  virtual ~Transport() = default;
  virtual std::string vendor() const = 0;
  virtual const TransportOptions& options() const = 0;

  virtual std::unique_ptr<Writer<PolicyWeights>> make_weights_writer() = 0;
  virtual std::unique_ptr<Reader<PolicyWeights>> make_weights_reader() = 0;
  virtual std::unique_ptr<Writer<TrajectoryFragment>> make_trajectory_writer() = 0;
  virtual std::unique_ptr<Reader<TrajectoryFragment>> make_trajectory_reader() = 0;
  virtual std::unique_ptr<Writer<ActorStatus>> make_actor_status_writer() = 0;
  virtual std::unique_ptr<ActorStatusReader> make_actor_status_reader() = 0;
  virtual std::unique_ptr<Writer<TrainingProgress>> make_progress_writer() = 0;
  virtual std::unique_ptr<Reader<TrainingProgress>> make_progress_reader() = 0;
  virtual std::unique_ptr<Writer<Control>> make_control_writer() = 0;
  virtual std::unique_ptr<Reader<Control>> make_control_reader() = 0;
};

// Vendors compiled into this binary, in registration order ("fastdds", ...).
std::vector<std::string> available_vendors();

// A Transport of options.vendor. Throws TransportError for a vendor not built
// in (naming the ones that are), an empty partition, or a setup failure.
std::unique_ptr<Transport> make_transport(const TransportOptions& options);

}  // namespace swarmrl::transport
