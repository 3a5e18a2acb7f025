// DataWriter / DataReader QoS of each topic: the contract of
// runtime/transport/topics.h plus Fast DDS's own settings. Set in code so
// that every participant of a run agrees whatever XML profile configures its
// transports.
#pragma once

#include <fastdds/dds/publisher/qos/DataWriterQos.hpp>
#include <fastdds/dds/subscriber/qos/DataReaderQos.hpp>

#include "runtime/transport/topics.h"

namespace swarmrl::fastdds {

namespace dds = eprosima::fastdds::dds;

using transport::TopicKind;

dds::DataWriterQos writer_qos(TopicKind kind, const transport::TransportOptions& options);
dds::DataReaderQos reader_qos(TopicKind kind, const transport::TransportOptions& options);

}  // namespace swarmrl::fastdds
