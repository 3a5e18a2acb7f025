// The transport interface: topics, QoS and the factory, with no vendor type.
// A backend (runtime/fastdds/, runtime/cyclonedds/, ...) is one folder that
// implements Transport and registers itself with swarmrl_add_transport_backend()
// in its CMakeLists.txt; make_transport() dispatches on options.vendor to the
// backends compiled in (see backends.h).
//
// Topics and QoS (docs/design.md), identical for every backend (the contract
// in code: topic_qos(), topics.h):
//   swarmrl/weights       PolicyWeights      RELIABLE TRANSIENT_LOCAL KEEP_LAST 1
//   swarmrl/trajectories  TrajectoryFragment RELIABLE VOLATILE, writer KEEP_ALL bounded
//                         by trajectory_history_depth (write blocks, then fails:
//                         back-pressure), reader KEEP_ALL of at most
//                         max(32, 8 * trajectory_history_depth) samples
//   swarmrl/actor_status  ActorStatus        RELIABLE VOLATILE KEEP_LAST 1 keyed by actor_id,
//                         liveliness AUTOMATIC, lease liveliness_lease_s
//   swarmrl/progress      TrainingProgress   RELIABLE TRANSIENT_LOCAL KEEP_LAST 100
//   swarmrl/control       Control            RELIABLE TRANSIENT_LOCAL KEEP_LAST 1
// A fielded mission (its name is the partition):
//   swarmrl/mission_state MissionState       RELIABLE VOLATILE KEEP_LAST 1
//   swarmrl/uav_command   UavCommand         RELIABLE VOLATILE KEEP_LAST 1 keyed by uav_id,
//                         DEADLINE command_deadline
//   swarmrl/uav_health    UavHealth          RELIABLE VOLATILE KEEP_LAST 1 keyed by uav_id,
//                         liveliness AUTOMATIC, lease liveliness_lease_s
// Every endpoint carries options.partition (the run name) unless its make_*()
// names another: a UAV's commands and health travel in its own partition,
// uav_partition(mission, I), so that DDS-Security can let uav-I write there
// and nowhere else (docs/security.md).
#pragma once

#include <chrono>
#include <cstdint>
#include <memory>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include "runtime/transport/messages.h"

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
inline constexpr const char* kMissionStateTopic = "swarmrl/mission_state";
inline constexpr const char* kUavCommandTopic = "swarmrl/uav_command";
inline constexpr const char* kUavHealthTopic = "swarmrl/uav_health";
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
  // DEADLINE of swarmrl/uav_command: the longest a UAV may take per command.
  std::chrono::milliseconds command_deadline = std::chrono::milliseconds(1000);
  // UDP only on 127.0.0.1 / lo and discovery by unicast to local peers: no
  // packet leaves the host (single-host runs, tests).
  bool loopback_only = false;
  // Fragments an actor's writer may hold unacknowledged before write() blocks.
  int trajectory_history_depth = 4;
  // How long a blocked reliable write() waits before it reports failure.
  std::chrono::milliseconds max_blocking = std::chrono::milliseconds(200);
  // DDS-Security: the swarm's directory (`swarmrl security init`) and this
  // participant's identity in it (learner, monitor, actor-K). Empty dir:
  // security off. Set, the backend checks every file first and creates a
  // secure participant or throws; it never falls back to an unsecured one.
  std::string security_dir;
  std::string security_identity;
};

namespace detail {
// Polls endpoint.matched() until it reaches `count`; matched counts change on
// the vendor's discovery threads.
template <class Endpoint>
bool poll_matched(const Endpoint& endpoint, int count, std::chrono::milliseconds timeout) {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  while (endpoint.matched() < count) {
    if (std::chrono::steady_clock::now() >= deadline) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  return true;
}
}  // namespace detail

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
  virtual bool wait_for_matched(int count, std::chrono::milliseconds timeout) const {
    return detail::poll_matched(*this, count, timeout);
  }
};

template <class T>
class Reader {
 public:
  virtual ~Reader() = default;
  // Takes the oldest available sample into `out`, waiting up to `timeout`.
  // False on timeout (out untouched). Samples that fail to deserialize are
  // dropped by the backend and counted in undecodable().
  virtual bool take(T& out, std::chrono::milliseconds timeout) = 0;
  // Writers currently matched. On a weights reader over Cyclone DDS, which
  // admits no malformed weights (admission.h), only those whose weights it
  // took: a writer of only malformed ones is no learner (LearnerFollower
  // counts such writers out where it sees their weights).
  virtual int matched() const = 0;
  virtual bool wait_for_matched(int count, std::chrono::milliseconds timeout) const {
    return detail::poll_matched(*this, count, timeout);
  }
  virtual std::uint64_t undecodable() const { return 0; }
};

// A reader of a topic keyed by an integer id with liveliness (actor_status,
// uav_health) also reports the ids whose writer lost liveliness (process
// killed, lease expired) or was disposed/unregistered.
template <class T>
class LivelinessReader : public Reader<T> {
 public:
  // Ids that lost liveliness since the previous call, each once per loss.
  virtual std::vector<std::int32_t> take_lost() = 0;
};

class ActorStatusReader : public LivelinessReader<ActorStatus> {
 public:
  std::vector<std::int32_t> take_lost_actors() { return this->take_lost(); }
};
using UavHealthReader = LivelinessReader<UavHealth>;

// The instance key of a keyed message (the @key of idl/swarm.idl).
inline std::int32_t instance_key(const ActorStatus& status) { return status.actor_id; }
inline std::int32_t instance_key(const UavHealth& health) { return health.uav_id; }

// Every topic once, in TopicKind's order (topics.h): its message, its kind,
// the stem of Transport's make_<stem>_writer()/make_<stem>_reader(), and the
// reader type those return (liveliness readers for the keyed status topics).
#define SWARMRL_TOPICS(X)                                                     \
  X(PolicyWeights, weights, weights, Reader<PolicyWeights>)                   \
  X(TrajectoryFragment, trajectories, trajectory, Reader<TrajectoryFragment>) \
  X(ActorStatus, actor_status, actor_status, ActorStatusReader)               \
  X(TrainingProgress, progress, progress, Reader<TrainingProgress>)           \
  X(Control, control, control, Reader<Control>)                               \
  X(MissionState, mission_state, mission_state, Reader<MissionState>)         \
  X(UavCommand, uav_command, uav_command, Reader<UavCommand>)                 \
  X(UavHealth, uav_health, uav_health, UavHealthReader)

// One DomainParticipant in options.domain with the transports of options.
// Entities made by a Transport must be destroyed before it (RAII order).
class Transport {
 public:
  virtual ~Transport() = default;
  virtual std::string vendor() const = 0;
  virtual const TransportOptions& options() const = 0;

  // make_<stem>_writer() and make_<stem>_reader() of every topic of
  // SWARMRL_TOPICS: make_weights_writer(), make_trajectory_reader(), ...
  // `partition` empty: options.partition.
#define SWARMRL_DECLARE_ENDPOINT_MAKERS(Message, kind, stem, ReaderType) \
  virtual std::unique_ptr<Writer<Message>> make_##stem##_writer(         \
      const std::string& partition = {}) = 0;                            \
  virtual std::unique_ptr<ReaderType> make_##stem##_reader(const std::string& partition = {}) = 0;
  SWARMRL_TOPICS(SWARMRL_DECLARE_ENDPOINT_MAKERS)
#undef SWARMRL_DECLARE_ENDPOINT_MAKERS
};

// The partition of UAV `uav_id`'s commands and health in mission `mission`.
inline std::string uav_partition(const std::string& mission, int uav_id) {
  return mission + "/uav-" + std::to_string(uav_id);
}

// Vendors compiled into this binary, in registration order ("fastdds", ...).
std::vector<std::string> available_vendors();

// A Transport of options.vendor. Throws TransportError for a vendor not built
// in (naming the ones that are), an empty partition, or a setup failure.
std::unique_ptr<Transport> make_transport(const TransportOptions& options);

}  // namespace swarmrl::transport
