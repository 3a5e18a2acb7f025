#include "runtime/cyclonedds/internal/qos.h"

#include <chrono>

namespace swarmrl::cyclonedds {

namespace {

// Fast DDS 2.9 knows XCDR1 only: a Cyclone writer offering XCDR2 (its default
// for some types) would not match a Fast DDS reader, and XCDR2 aligns 8-byte
// members differently. Pinning XCDR1 on every endpoint keeps both sides equal.
void xcdr1(dds_qos_t* qos) {
  const dds_data_representation_id_t repr[] = {DDS_DATA_REPRESENTATION_XCDR1};
  dds_qset_data_representation(qos, 1, repr);
}

void common(const transport::TopicQos& topic, const transport::TransportOptions& options,
            dds_qos_t* qos) {
  const auto blocking = std::chrono::duration_cast<std::chrono::nanoseconds>(options.max_blocking);
  dds_qset_reliability(qos, DDS_RELIABILITY_RELIABLE,
                       static_cast<dds_duration_t>(blocking.count()));
  xcdr1(qos);
  dds_qset_durability(
      qos, topic.transient_local ? DDS_DURABILITY_TRANSIENT_LOCAL : DDS_DURABILITY_VOLATILE);
  if (topic.keep_last > 0) {
    dds_qset_history(qos, DDS_HISTORY_KEEP_LAST, topic.keep_last);
    if (topic.max_instances > 0) {
      dds_qset_resource_limits(qos, topic.max_instances * topic.keep_last, topic.max_instances,
                               topic.keep_last);
    }
  } else {
    dds_qset_history(qos, DDS_HISTORY_KEEP_ALL, 0);
    dds_qset_resource_limits(qos, topic.max_samples, 1, topic.max_samples);
  }
  if (topic.transient_local) {
    // Cyclone keeps the transient-local history per durability_service.
    dds_qset_durability_service(qos, 0, DDS_HISTORY_KEEP_LAST, topic.keep_last,
                                DDS_LENGTH_UNLIMITED, DDS_LENGTH_UNLIMITED, DDS_LENGTH_UNLIMITED);
  }
  if (topic.liveliness) {
    const auto lease = std::chrono::duration<double>(options.liveliness_lease_s);
    dds_qset_liveliness(qos, DDS_LIVELINESS_AUTOMATIC,
                        static_cast<dds_duration_t>(
                            std::chrono::duration_cast<std::chrono::nanoseconds>(lease).count()));
  }
  if (topic.deadline) {
    const auto period =
        std::chrono::duration_cast<std::chrono::nanoseconds>(options.command_deadline);
    dds_qset_deadline(qos, static_cast<dds_duration_t>(period.count()));
  }
}

}  // namespace

void writer_qos(TopicKind kind, const transport::TransportOptions& options, Qos& qos) {
  common(transport::topic_qos(kind, transport::Endpoint::writer, options), options, qos.get());
}

void reader_qos(TopicKind kind, const transport::TransportOptions& options, Qos& qos) {
  const auto topic = transport::topic_qos(kind, transport::Endpoint::reader, options);
  common(topic, options, qos.get());
  if (topic.max_instances > 0) {
    // No instance limit at a reader of a keyed topic: Cyclone DDS 0.10 turns
    // a sample refused by it into a stall of the whole participant (its
    // receive thread retries the sample every millisecond, issue #1912). The
    // admission filter (admission_filter.h) bounds what may make an instance
    // instead: member ids to the limit's count, learners to valid weights and
    // known commands.
    dds_qset_resource_limits(qos.get(), DDS_LENGTH_UNLIMITED, DDS_LENGTH_UNLIMITED,
                             topic.keep_last);
  }
}

void partition_qos(const std::string& partition, Qos& qos) {
  dds_qset_partition1(qos.get(), partition.c_str());
}

}  // namespace swarmrl::cyclonedds
