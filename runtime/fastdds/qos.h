// DataWriter / DataReader QoS of each topic (the table in transport.h and
// DESIGN.md). Set in code so that every participant of a run agrees whatever
// XML profile configures its transports.
#pragma once

#include <fastdds/dds/publisher/qos/DataWriterQos.hpp>
#include <fastdds/dds/subscriber/qos/DataReaderQos.hpp>

#include "transport.h"

namespace swarmrl::fastdds {

namespace dds = eprosima::fastdds::dds;

enum class TopicKind { weights, trajectories, actor_status, progress, control };

dds::DataWriterQos writer_qos(TopicKind kind, const transport::TransportOptions& options);
dds::DataReaderQos reader_qos(TopicKind kind, const transport::TransportOptions& options);

// Samples a trajectory reader holds before it stops acknowledging (and the
// actors' writes block): bounded memory at the learner.
int trajectory_reader_depth(const transport::TransportOptions& options);

}  // namespace swarmrl::fastdds
