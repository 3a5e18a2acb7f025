// Cyclone DDS's log (dds_set_log_sink, one per process: errors, warnings,
// info, what its default sink writes to stderr) as a
// transport::SharedLogSink: while a transport holds a transport::LogRoute on
// it, Cyclone's messages are lines of ours (`swarmrl <role>: cyclonedds:
// ...`), and an outsider's failed handshakes one `swarmrl <role>:
// DDS-Security: ...` line per remote participant and minute. A configured
// trace file is left as configured.
#pragma once

#include "runtime/transport/vendor_log.h"

namespace swarmrl::cyclonedds {

transport::SharedLogSink& log_sink();

}  // namespace swarmrl::cyclonedds
