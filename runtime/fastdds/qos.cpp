#include "qos.h"

#include <algorithm>

namespace swarmrl::fastdds {

namespace {

using eprosima::fastrtps::Duration_t;

Duration_t seconds(double s) { return Duration_t(s); }

template <class Qos>
void common(Qos& qos, TopicKind kind, const transport::TransportOptions& options) {
  qos.reliability().kind = dds::RELIABLE_RELIABILITY_QOS;
  qos.endpoint().history_memory_policy =
      eprosima::fastrtps::rtps::PREALLOCATED_WITH_REALLOC_MEMORY_MODE;
  switch (kind) {
    case TopicKind::weights:
      qos.durability().kind = dds::TRANSIENT_LOCAL_DURABILITY_QOS;
      qos.history().kind = dds::KEEP_LAST_HISTORY_QOS;
      qos.history().depth = 1;
      break;
    case TopicKind::trajectories:
      qos.durability().kind = dds::VOLATILE_DURABILITY_QOS;
      qos.history().kind = dds::KEEP_ALL_HISTORY_QOS;
      break;
    case TopicKind::actor_status:
      qos.durability().kind = dds::VOLATILE_DURABILITY_QOS;
      qos.history().kind = dds::KEEP_LAST_HISTORY_QOS;
      qos.history().depth = 1;
      qos.liveliness().kind = dds::AUTOMATIC_LIVELINESS_QOS;
      qos.liveliness().lease_duration = seconds(options.liveliness_lease_s);
      qos.liveliness().announcement_period = seconds(options.liveliness_lease_s / 3.0);
      break;
    case TopicKind::progress:
      qos.durability().kind = dds::TRANSIENT_LOCAL_DURABILITY_QOS;
      qos.history().kind = dds::KEEP_LAST_HISTORY_QOS;
      qos.history().depth = transport::kProgressHistoryDepth;
      break;
    case TopicKind::control:
      qos.durability().kind = dds::TRANSIENT_LOCAL_DURABILITY_QOS;
      qos.history().kind = dds::KEEP_LAST_HISTORY_QOS;
      qos.history().depth = 1;
      break;
  }
}

}  // namespace

int trajectory_reader_depth(const transport::TransportOptions& options) {
  return std::max(32, 8 * options.trajectory_history_depth);
}

dds::DataWriterQos writer_qos(TopicKind kind, const transport::TransportOptions& options) {
  dds::DataWriterQos qos = dds::DATAWRITER_QOS_DEFAULT;
  common(qos, kind, options);
  qos.reliability().max_blocking_time =
      seconds(std::chrono::duration<double>(options.max_blocking).count());
  if (kind == TopicKind::trajectories) {
    // KEEP_ALL bounded by resource limits: a full history blocks write() for
    // max_blocking_time and then fails (back-pressure, bounded memory).
    const int depth = std::max(1, options.trajectory_history_depth);
    qos.resource_limits().max_samples = depth;
    qos.resource_limits().max_instances = 1;
    qos.resource_limits().max_samples_per_instance = depth;
    qos.resource_limits().allocated_samples = depth;
  }
  // Repair lost fragments of large samples quickly.
  qos.reliable_writer_qos().times.heartbeatPeriod = seconds(0.1);
  if (kind == TopicKind::trajectories) {
    // Cyclone DDS starts a volatile reader at the first HEARTBEAT it gets
    // from a writer and drops the samples still incomplete then; a
    // piggybacked heartbeat sits between the fragments of the sample being
    // sent, so were it the first one it would always cost that fragment
    // (README, "Mixed-vendor swarms"). Periodic heartbeats only, frequent
    // enough that acknowledgements keep the bounded history moving.
    qos.reliable_writer_qos().disable_heartbeat_piggyback = true;
    qos.reliable_writer_qos().times.heartbeatPeriod = seconds(0.01);
  }
  return qos;
}

dds::DataReaderQos reader_qos(TopicKind kind, const transport::TransportOptions& options) {
  dds::DataReaderQos qos = dds::DATAREADER_QOS_DEFAULT;
  common(qos, kind, options);
  if (kind == TopicKind::trajectories) {
    const int depth = trajectory_reader_depth(options);
    qos.resource_limits().max_samples = depth;
    qos.resource_limits().max_instances = 1;
    qos.resource_limits().max_samples_per_instance = depth;
    qos.resource_limits().allocated_samples = std::min(depth, 8);
  }
  if (kind == TopicKind::actor_status) {
    qos.resource_limits().max_instances = 4096;
    qos.resource_limits().max_samples_per_instance = 1;
    qos.resource_limits().max_samples = 4096;
    qos.resource_limits().allocated_samples = 16;
  }
  return qos;
}

}  // namespace swarmrl::fastdds
