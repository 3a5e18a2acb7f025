#include "qos.h"

#include <algorithm>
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

void common(Topic topic, const transport::TransportOptions& options, dds_qos_t* qos) {
  const auto blocking = std::chrono::duration_cast<std::chrono::nanoseconds>(options.max_blocking);
  dds_qset_reliability(qos, DDS_RELIABILITY_RELIABLE, static_cast<dds_duration_t>(blocking.count()));
  xcdr1(qos);
  switch (topic) {
    case Topic::weights:
    case Topic::control:
      dds_qset_durability(qos, DDS_DURABILITY_TRANSIENT_LOCAL);
      dds_qset_history(qos, DDS_HISTORY_KEEP_LAST, 1);
      // Cyclone keeps the transient-local history per durability_service.
      dds_qset_durability_service(qos, 0, DDS_HISTORY_KEEP_LAST, 1, DDS_LENGTH_UNLIMITED,
                                  DDS_LENGTH_UNLIMITED, DDS_LENGTH_UNLIMITED);
      break;
    case Topic::progress:
      dds_qset_durability(qos, DDS_DURABILITY_TRANSIENT_LOCAL);
      dds_qset_history(qos, DDS_HISTORY_KEEP_LAST, transport::kProgressHistoryDepth);
      dds_qset_durability_service(qos, 0, DDS_HISTORY_KEEP_LAST, transport::kProgressHistoryDepth,
                                  DDS_LENGTH_UNLIMITED, DDS_LENGTH_UNLIMITED, DDS_LENGTH_UNLIMITED);
      break;
    case Topic::actor_status: {
      dds_qset_durability(qos, DDS_DURABILITY_VOLATILE);
      dds_qset_history(qos, DDS_HISTORY_KEEP_LAST, 1);
      const auto lease = std::chrono::duration<double>(options.liveliness_lease_s);
      dds_qset_liveliness(
          qos, DDS_LIVELINESS_AUTOMATIC,
          static_cast<dds_duration_t>(std::chrono::duration_cast<std::chrono::nanoseconds>(lease).count()));
      break;
    }
    case Topic::trajectories:
      dds_qset_durability(qos, DDS_DURABILITY_VOLATILE);
      break;
  }
}

}  // namespace

int trajectory_reader_depth(const transport::TransportOptions& options) {
  return std::max(32, 8 * options.trajectory_history_depth);
}

void writer_qos(Topic topic, const transport::TransportOptions& options, Qos& qos) {
  common(topic, options, qos.get());
  if (topic == Topic::trajectories) {
    // Back-pressure: at most trajectory_history_depth fragments unacknowledged;
    // a further write blocks for max_blocking, then fails.
    const int depth = std::max(1, options.trajectory_history_depth);
    dds_qset_history(qos.get(), DDS_HISTORY_KEEP_ALL, 0);
    dds_qset_resource_limits(qos.get(), depth, 1, depth);
  }
}

void reader_qos(Topic topic, const transport::TransportOptions& options, Qos& qos) {
  common(topic, options, qos.get());
  if (topic == Topic::trajectories) {
    // KEEP_ALL bounded like the Fast DDS reader: a full reader stops
    // acknowledging, so a learner that does not keep up slows the actors
    // down instead of losing fragments or growing without bound.
    const int depth = trajectory_reader_depth(options);
    dds_qset_history(qos.get(), DDS_HISTORY_KEEP_ALL, 0);
    dds_qset_resource_limits(qos.get(), depth, 1, depth);
  }
}

void partition_qos(const std::string& partition, Qos& qos) { dds_qset_partition1(qos.get(), partition.c_str()); }

}  // namespace swarmrl::cyclonedds
