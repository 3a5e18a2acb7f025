#include "runtime/fastdds/internal/qos.h"

#include <algorithm>

namespace swarmrl::fastdds {

namespace {

using eprosima::fastrtps::Duration_t;

Duration_t seconds(double s) { return Duration_t(s); }

template <class Qos>
void common(Qos& qos, const transport::TopicQos& topic,
            const transport::TransportOptions& options) {
  qos.reliability().kind = dds::RELIABLE_RELIABILITY_QOS;
  qos.endpoint().history_memory_policy =
      eprosima::fastrtps::rtps::PREALLOCATED_WITH_REALLOC_MEMORY_MODE;
  qos.durability().kind =
      topic.transient_local ? dds::TRANSIENT_LOCAL_DURABILITY_QOS : dds::VOLATILE_DURABILITY_QOS;
  if (topic.keep_last > 0) {
    qos.history().kind = dds::KEEP_LAST_HISTORY_QOS;
    qos.history().depth = topic.keep_last;
  } else {
    // KEEP_ALL bounded by resource limits: a full history blocks write() for
    // max_blocking_time and then fails (back-pressure, bounded memory).
    qos.history().kind = dds::KEEP_ALL_HISTORY_QOS;
    qos.resource_limits().max_samples = topic.max_samples;
    qos.resource_limits().max_instances = 1;
    qos.resource_limits().max_samples_per_instance = topic.max_samples;
  }
  if (topic.liveliness) {
    qos.liveliness().kind = dds::AUTOMATIC_LIVELINESS_QOS;
    qos.liveliness().lease_duration = seconds(options.liveliness_lease_s);
    qos.liveliness().announcement_period = seconds(options.liveliness_lease_s / 3.0);
  }
  if (topic.deadline) {
    qos.deadline().period =
        seconds(std::chrono::duration<double>(options.command_deadline).count());
  }
}

}  // namespace

dds::DataWriterQos writer_qos(TopicKind kind, const transport::TransportOptions& options) {
  dds::DataWriterQos qos = dds::DATAWRITER_QOS_DEFAULT;
  const auto topic = transport::topic_qos(kind, transport::Endpoint::writer, options);
  common(qos, topic, options);
  qos.reliability().max_blocking_time =
      seconds(std::chrono::duration<double>(options.max_blocking).count());
  if (topic.keep_last == 0) qos.resource_limits().allocated_samples = topic.max_samples;
  if (topic.max_instances > 0) {
    // The few keys a process writes under (topics.h, kMaxWriterInstances).
    qos.resource_limits().max_instances = topic.max_instances;
    qos.resource_limits().max_samples_per_instance = topic.keep_last;
    qos.resource_limits().max_samples = topic.max_instances * topic.keep_last;
    qos.resource_limits().allocated_samples = topic.max_instances * topic.keep_last;
  }
  // Repair lost fragments of large samples quickly.
  qos.reliable_writer_qos().times.heartbeatPeriod = seconds(0.1);
  if (kind == TopicKind::trajectories) {
    // Cyclone DDS starts a volatile reader at the first HEARTBEAT it gets
    // from a writer and drops the samples still incomplete then; a
    // piggybacked heartbeat sits between the fragments of the sample being
    // sent, so were it the first one it would always cost that fragment
    // (docs/design.md, "Two vendors, one wire"). Periodic heartbeats only, frequent
    // enough that acknowledgements keep the bounded history moving.
    qos.reliable_writer_qos().disable_heartbeat_piggyback = true;
    qos.reliable_writer_qos().times.heartbeatPeriod = seconds(0.01);
  }
  return qos;
}

dds::DataReaderQos reader_qos(TopicKind kind, const transport::TransportOptions& options) {
  dds::DataReaderQos qos = dds::DATAREADER_QOS_DEFAULT;
  const auto topic = transport::topic_qos(kind, transport::Endpoint::reader, options);
  common(qos, topic, options);
  if (topic.keep_last == 0)
    qos.resource_limits().allocated_samples = std::min(topic.max_samples, 8);
  if (kind == TopicKind::trajectories || kind == TopicKind::weights) {
    // Fragments and weights are large (about 1 MB and 0.4 MB for the
    // quickstart) and come in bursts (a resumed learner meets its actors'
    // queued fragments; an actor's reader holds a sample per learner id, up
    // to 64): a payload per sample, freed when taken, so memory follows what
    // a reader holds rather than every size it ever met (docs/results.md,
    // "Faults survived": a soak's actors grew 28% in 2 hours).
    qos.endpoint().history_memory_policy = eprosima::fastrtps::rtps::DYNAMIC_RESERVE_MEMORY_MODE;
  }
  if (topic.max_instances > 0) {
    // One sample per key (actor, UAV, learner), bounded, little preallocated.
    qos.resource_limits().max_instances = topic.max_instances;
    qos.resource_limits().max_samples_per_instance = 1;
    qos.resource_limits().max_samples = topic.max_instances;
    qos.resource_limits().allocated_samples = std::min(topic.max_instances, 16);
  }
  return qos;
}

}  // namespace swarmrl::fastdds
