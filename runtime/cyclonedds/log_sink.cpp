#include "runtime/cyclonedds/internal/log_sink.h"

#include <string_view>

#include <dds/ddsrt/log.h>

namespace swarmrl::cyclonedds {

namespace {

// `message` is the text alone (Cyclone's default sink writes its header of
// time, domain and thread, the hdrsize bytes before it): ours replaces that.
void to_vendor_log(void* user, const dds_log_data_t* data) {
  static_cast<transport::VendorLog*>(user)->report(std::string_view(data->message, data->size),
                                                   false);
}

// dds_set_log_sink returns only once no thread still uses the previous
// sink, so the VendorLog may be deleted right after.
void install(transport::VendorLog* log) {
  if (log != nullptr) {
    dds_set_log_sink(&to_vendor_log, log);
  } else {
    dds_set_log_sink(nullptr, nullptr);  // Cyclone's default sink (stderr)
  }
}

}  // namespace

transport::SharedLogSink& log_sink() {
  static transport::SharedLogSink sink("cyclonedds", &install);  // the sink is per process
  return sink;
}

}  // namespace swarmrl::cyclonedds
