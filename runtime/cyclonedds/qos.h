// The QoS of every swarmrl topic on Cyclone DDS, the same contract as
// transport.h states (and the Fast DDS backend implements), so that mixed
// Fast DDS / Cyclone swarms match: RxO-compatible reliability, durability,
// liveliness and XCDR1 data representation on both sides.
#pragma once

#include <dds/dds.h>

#include <string>

#include "transport.h"

namespace swarmrl::cyclonedds {

// RAII owner of a dds_qos_t.
class Qos {
 public:
  Qos() : qos_(dds_create_qos()) {}
  Qos(const Qos&) = delete;
  Qos& operator=(const Qos&) = delete;
  ~Qos() { dds_delete_qos(qos_); }
  [[nodiscard]] dds_qos_t* get() const { return qos_; }

 private:
  dds_qos_t* qos_;
};

enum class Topic { weights, trajectories, actor_status, progress, control };

// Writer and reader QoS of `topic` for `options` (history depths, lease,
// blocking time). The partition is set on the publisher / subscriber.
void writer_qos(Topic topic, const transport::TransportOptions& options, Qos& qos);
void reader_qos(Topic topic, const transport::TransportOptions& options, Qos& qos);

// Fragments the learner's trajectory reader holds before it stops
// acknowledging (the Fast DDS backend uses the same number).
int trajectory_reader_depth(const transport::TransportOptions& options);

// Publisher / subscriber QoS: the run name as the only partition.
void partition_qos(const std::string& partition, Qos& qos);

}  // namespace swarmrl::cyclonedds
