#include "runtime/fastdds/internal/log_sink.h"

#include <memory>

#include <fastdds/dds/log/Log.hpp>

namespace swarmrl::fastdds {

namespace {

namespace dds = eprosima::fastdds::dds;

class Consumer : public dds::LogConsumer {
 public:
  explicit Consumer(transport::VendorLog* log) : log_(log) {}
  void Consume(const dds::Log::Entry& entry) override {
    const std::string category = entry.context.category ? entry.context.category : "";
    log_->report(entry.message, category.find("SECURITY") != std::string::npos);
  }

 private:
  transport::VendorLog* log_;  // outlives us: the sink resets Log before deleting it
};

void install(transport::VendorLog* log) {
  if (log != nullptr) {
    dds::Log::ClearConsumers();
    dds::Log::RegisterConsumer(std::make_unique<Consumer>(log));
  } else {
    dds::Log::Flush();  // what the participant logged while it went down, through us
    dds::Log::Reset();  // Fast DDS's default consumer (and our Consumer deleted)
  }
}

}  // namespace

transport::SharedLogSink& log_sink() {
  static transport::SharedLogSink sink("fastdds", &install);  // Log is per process
  return sink;
}

}  // namespace swarmrl::fastdds
