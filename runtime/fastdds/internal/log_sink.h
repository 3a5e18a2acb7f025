// Fast DDS's log (eprosima::fastdds::dds::Log, one per process) as a
// transport::SharedLogSink: while a participant holds a transport::LogRoute
// on it, Fast DDS's messages are lines of ours (`swarmrl <role>: fastdds:
// ...`), and an outsider's failed handshakes one `swarmrl <role>:
// DDS-Security: ...` line per remote participant and minute.
#pragma once

#include "runtime/transport/vendor_log.h"

namespace swarmrl::fastdds {

transport::SharedLogSink& log_sink();

}  // namespace swarmrl::fastdds
