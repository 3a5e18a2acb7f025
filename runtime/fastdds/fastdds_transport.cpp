// The Fast DDS Transport: one participant, one writer/reader per make_*().
#include <algorithm>
#include <map>
#include <mutex>
#include <set>

#include <fastdds/dds/subscriber/DataReaderListener.hpp>

#include "runtime/fastdds/internal/endpoints.h"
#include "runtime/transport/typed_transport.h"

namespace swarmrl::transport {
std::unique_ptr<Transport> make_fastdds_transport(const TransportOptions& options);
}

namespace swarmrl::fastdds {

namespace {

// Lost-liveliness bookkeeping of a keyed liveliness reader (actor_status,
// uav_health): which writer (publication handle) speaks for which id, and
// the ids lost since the last take_lost(). Fed from the listener (a DDS
// thread) and take().
class LivelinessTracker final : public dds::DataReaderListener {
 public:
  void seen(const dds::InstanceHandle_t& writer, std::int32_t id) {
    std::lock_guard lock(mutex_);
    writers_[writer] = id;
    reported_.erase(id);
  }
  std::vector<std::int32_t> take_lost() {
    std::lock_guard lock(mutex_);
    std::vector<std::int32_t> out;
    out.swap(lost_);
    return out;
  }

  void on_liveliness_changed(dds::DataReader*,
                             const dds::LivelinessChangedStatus& status) override {
    if (status.not_alive_count_change > 0) lose(status.last_publication_handle);
  }
  void on_subscription_matched(dds::DataReader*,
                               const dds::SubscriptionMatchedStatus& status) override {
    if (status.current_count_change < 0) lose(status.last_publication_handle);
  }

 private:
  void lose(const dds::InstanceHandle_t& writer) {
    std::lock_guard lock(mutex_);
    auto it = writers_.find(writer);
    if (it == writers_.end()) return;
    if (reported_.insert(it->second).second) lost_.push_back(it->second);
  }

  std::mutex mutex_;
  std::map<dds::InstanceHandle_t, std::int32_t> writers_;
  std::set<std::int32_t> reported_;
  std::vector<std::int32_t> lost_;
};

// Holds the listener; a base listed before the reader base, so the DataReader
// is deleted (by ~FastddsReader) before its listener.
struct TrackerHolder {
  std::unique_ptr<LivelinessTracker> tracker = std::make_unique<LivelinessTracker>();
};

// `Base`: the interface (transport::ActorStatusReader, UavHealthReader).
template <class Msg, class Base>
class LivelinessReader final : private TrackerHolder, public FastddsReader<Msg, Base> {
 public:
  LivelinessReader(std::shared_ptr<Participant> participant, const std::string& partition,
                   dds::Topic* topic, const dds::DataReaderQos& qos)
      : TrackerHolder(),
        FastddsReader<Msg, Base>(std::move(participant), partition, topic, qos, tracker.get(),
                                 dds::StatusMask::liveliness_changed()
                                     << dds::StatusMask::subscription_matched()) {}
  std::vector<std::int32_t> take_lost() override { return tracker->take_lost(); }

 protected:
  void on_sample(const dds::SampleInfo& info, const Msg& sample) override {
    tracker->seen(info.publication_handle, transport::instance_key(sample));
  }
};

class FastddsTransport final : public transport::TypedTransport<FastddsTransport> {
 public:
  explicit FastddsTransport(const transport::TransportOptions& options)
      : options_(options), participant_(std::make_shared<Participant>(options)) {}

  std::string vendor() const override { return "fastdds"; }
  const transport::TransportOptions& options() const override { return options_; }

  template <class Msg>
  std::unique_ptr<transport::Writer<Msg>> writer(const std::string& partition) {
    return std::make_unique<FastddsWriter<Msg>>(participant_, partition,
                                                topic_of<Msg>(*participant_),
                                                writer_qos(transport::kTopicOf<Msg>, options_));
  }
  template <class Msg>
  std::unique_ptr<transport::Reader<Msg>> reader(const std::string& partition) {
    return std::make_unique<FastddsReader<Msg>>(participant_, partition,
                                                topic_of<Msg>(*participant_),
                                                reader_qos(transport::kTopicOf<Msg>, options_));
  }
  template <class Msg, class Base>
  std::unique_ptr<Base> liveliness_reader(const std::string& partition) {
    return std::make_unique<LivelinessReader<Msg, Base>>(
        participant_, partition, topic_of<Msg>(*participant_),
        reader_qos(transport::kTopicOf<Msg>, options_));
  }

 private:
  transport::TransportOptions options_;
  std::shared_ptr<Participant> participant_;
};

}  // namespace

}  // namespace swarmrl::fastdds

namespace swarmrl::transport {

std::unique_ptr<Transport> make_fastdds_transport(const TransportOptions& options) {
  return std::make_unique<fastdds::FastddsTransport>(options);
}

}  // namespace swarmrl::transport
