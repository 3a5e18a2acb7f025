// The QoS of every swarmrl topic on Cyclone DDS: the contract of
// runtime/transport/topics.h (which the Fast DDS backend implements too), so
// that mixed Fast DDS / Cyclone swarms match: RxO-compatible reliability,
// durability, liveliness and XCDR1 data representation on both sides.
#pragma once

#include <dds/dds.h>

#include <string>

#include "runtime/transport/topics.h"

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

using transport::TopicKind;

// Writer and reader QoS of topic `kind` for `options` (history depths, lease,
// blocking time). The partition is set on the publisher / subscriber.
void writer_qos(TopicKind kind, const transport::TransportOptions& options, Qos& qos);
void reader_qos(TopicKind kind, const transport::TransportOptions& options, Qos& qos);

// Publisher / subscriber QoS: the run name as the only partition.
void partition_qos(const std::string& partition, Qos& qos);

}  // namespace swarmrl::cyclonedds
