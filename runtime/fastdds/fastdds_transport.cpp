// The Fast DDS Transport: one participant, one writer/reader per make_*().
#include <algorithm>
#include <map>
#include <mutex>
#include <set>

#include <fastdds/dds/subscriber/DataReaderListener.hpp>

#include "endpoints.h"
#include "swarmPubSubTypes.h"

namespace swarmrl::transport {
std::unique_ptr<Transport> make_fastdds_transport(const TransportOptions& options);
}

namespace swarmrl::fastdds {

namespace {

using transport::ActorStatus;
using transport::Control;
using transport::PolicyWeights;
using transport::TrainingProgress;
using transport::TrajectoryFragment;

// Lost-liveliness bookkeeping of the actor_status reader: which writer
// (publication handle) speaks for which actor, and the actors lost since the
// last take_lost_actors(). Fed from the listener (a DDS thread) and take().
class LivelinessTracker final : public dds::DataReaderListener {
 public:
  void seen(const dds::InstanceHandle_t& writer, std::int32_t actor_id) {
    std::lock_guard lock(mutex_);
    writers_[writer] = actor_id;
    reported_.erase(actor_id);
  }
  std::vector<std::int32_t> take_lost() {
    std::lock_guard lock(mutex_);
    std::vector<std::int32_t> out;
    out.swap(lost_);
    return out;
  }

  void on_liveliness_changed(dds::DataReader*, const dds::LivelinessChangedStatus& status) override {
    if (status.not_alive_count_change > 0) lose(status.last_publication_handle);
  }
  void on_subscription_matched(dds::DataReader*, const dds::SubscriptionMatchedStatus& status) override {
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

class StatusReader final
    : private TrackerHolder,
      public FastddsReader<ActorStatus, wire::ActorStatus, transport::ActorStatusReader> {
 public:
  StatusReader(std::shared_ptr<Participant> participant, dds::Topic* topic, const dds::DataReaderQos& qos)
      : TrackerHolder(),
        FastddsReader(std::move(participant), topic, qos, tracker.get(),
                      dds::StatusMask::liveliness_changed() << dds::StatusMask::subscription_matched()) {}
  std::vector<std::int32_t> take_lost_actors() override { return tracker->take_lost(); }

 protected:
  void on_sample(const dds::SampleInfo& info, const ActorStatus& status) override {
    tracker->seen(info.publication_handle, status.actor_id);
  }
};

class FastddsTransport final : public transport::Transport {
 public:
  explicit FastddsTransport(const transport::TransportOptions& options)
      : options_(options), participant_(std::make_shared<Participant>(options)) {}

  std::string vendor() const override { return "fastdds"; }
  const transport::TransportOptions& options() const override { return options_; }

  std::unique_ptr<transport::Writer<PolicyWeights>> make_weights_writer() override {
    return writer<PolicyWeights, wire::PolicyWeights, wire::PolicyWeightsPubSubType>(
        transport::kWeightsTopic, TopicKind::weights);
  }
  std::unique_ptr<transport::Reader<PolicyWeights>> make_weights_reader() override {
    return reader<PolicyWeights, wire::PolicyWeights, wire::PolicyWeightsPubSubType>(
        transport::kWeightsTopic, TopicKind::weights);
  }
  std::unique_ptr<transport::Writer<TrajectoryFragment>> make_trajectory_writer() override {
    return writer<TrajectoryFragment, wire::TrajectoryFragment, wire::TrajectoryFragmentPubSubType>(
        transport::kTrajectoriesTopic, TopicKind::trajectories);
  }
  std::unique_ptr<transport::Reader<TrajectoryFragment>> make_trajectory_reader() override {
    return reader<TrajectoryFragment, wire::TrajectoryFragment, wire::TrajectoryFragmentPubSubType>(
        transport::kTrajectoriesTopic, TopicKind::trajectories);
  }
  std::unique_ptr<transport::Writer<ActorStatus>> make_actor_status_writer() override {
    return writer<ActorStatus, wire::ActorStatus, wire::ActorStatusPubSubType>(
        transport::kActorStatusTopic, TopicKind::actor_status);
  }
  std::unique_ptr<transport::ActorStatusReader> make_actor_status_reader() override {
    auto* topic = participant_->topic(transport::kActorStatusTopic,
                                      dds::TypeSupport(new wire::ActorStatusPubSubType()));
    return std::make_unique<StatusReader>(participant_, topic,
                                          reader_qos(TopicKind::actor_status, options_));
  }
  std::unique_ptr<transport::Writer<TrainingProgress>> make_progress_writer() override {
    return writer<TrainingProgress, wire::TrainingProgress, wire::TrainingProgressPubSubType>(
        transport::kProgressTopic, TopicKind::progress);
  }
  std::unique_ptr<transport::Reader<TrainingProgress>> make_progress_reader() override {
    return reader<TrainingProgress, wire::TrainingProgress, wire::TrainingProgressPubSubType>(
        transport::kProgressTopic, TopicKind::progress);
  }
  std::unique_ptr<transport::Writer<Control>> make_control_writer() override {
    return writer<Control, wire::Control, wire::ControlPubSubType>(transport::kControlTopic,
                                                                   TopicKind::control);
  }
  std::unique_ptr<transport::Reader<Control>> make_control_reader() override {
    return reader<Control, wire::Control, wire::ControlPubSubType>(transport::kControlTopic,
                                                                   TopicKind::control);
  }

 private:
  template <class Msg, class Wire, class PubSub>
  std::unique_ptr<transport::Writer<Msg>> writer(const char* name, TopicKind kind) {
    auto* topic = participant_->topic(name, dds::TypeSupport(new PubSub()));
    return std::make_unique<FastddsWriter<Msg, Wire>>(participant_, topic, writer_qos(kind, options_));
  }
  template <class Msg, class Wire, class PubSub>
  std::unique_ptr<transport::Reader<Msg>> reader(const char* name, TopicKind kind) {
    auto* topic = participant_->topic(name, dds::TypeSupport(new PubSub()));
    return std::make_unique<FastddsReader<Msg, Wire>>(participant_, topic, reader_qos(kind, options_));
  }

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
