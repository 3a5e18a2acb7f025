// Generic Fast DDS writer and reader behind the vendor-free Writer<T> /
// Reader<T>: a scratch wire sample (Wire<Msg>, convert.h) converted with
// convert.h. Each endpoint is used from one thread at a time (the runtime's
// processes do); wait_for_matched() is the interface's polling default.
#pragma once

#include <chrono>
#include <memory>

#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>

#include "runtime/fastdds/internal/convert.h"
#include "runtime/fastdds/internal/participant.h"
#include "runtime/fastdds/internal/qos.h"

namespace swarmrl::fastdds {

// The topic Msg travels on, its type registered on first use.
template <class Msg>
dds::Topic* topic_of(Participant& participant) {
  return participant.topic(transport::topic_name(transport::kTopicOf<Msg>),
                           dds::TypeSupport(new typename WireOf<Msg>::pubsub()));
}

template <class Msg>
class FastddsWriter final : public transport::Writer<Msg> {
 public:
  FastddsWriter(std::shared_ptr<Participant> participant, const std::string& partition,
                dds::Topic* topic, const dds::DataWriterQos& qos)
      : participant_(std::move(participant)), publisher_(participant_->publisher(partition)) {
    writer_ = publisher_->create_datawriter(topic, qos);
    if (writer_ == nullptr) {
      throw transport::TransportError("fastdds: cannot create a writer on " + topic->get_name() +
                                      participant_->refusal_hint("write"));
    }
  }
  ~FastddsWriter() override { publisher_->delete_datawriter(writer_); }

  bool write(const Msg& sample) override {
    to_wire(sample, scratch_);
    return writer_->write(&scratch_);
  }
  int matched() const override {
    dds::PublicationMatchedStatus status;
    writer_->get_publication_matched_status(status);
    return status.current_count;
  }

 private:
  std::shared_ptr<Participant> participant_;
  dds::Publisher* publisher_;  // owned by the participant
  dds::DataWriter* writer_ = nullptr;
  Wire<Msg> scratch_;
};

template <class Msg, class Base = transport::Reader<Msg>>
class FastddsReader : public Base {
 public:
  FastddsReader(std::shared_ptr<Participant> participant, const std::string& partition,
                dds::Topic* topic, const dds::DataReaderQos& qos,
                dds::DataReaderListener* listener = nullptr,
                dds::StatusMask mask = dds::StatusMask::none())
      : participant_(std::move(participant)), subscriber_(participant_->subscriber(partition)) {
    reader_ = subscriber_->create_datareader(topic, qos, listener, mask);
    if (reader_ == nullptr) {
      throw transport::TransportError("fastdds: cannot create a reader on " + topic->get_name() +
                                      participant_->refusal_hint("read"));
    }
  }
  ~FastddsReader() override { subscriber_->delete_datareader(reader_); }

  bool take(Msg& out, std::chrono::milliseconds timeout) override {
    const auto deadline = std::chrono::steady_clock::now() + timeout;
    while (true) {
      dds::SampleInfo info;
      while (reader_->take_next_sample(&scratch_, &info) == ReturnCode_t::RETCODE_OK) {
        if (info.valid_data) {
          from_wire(scratch_, out);
          on_sample(info, out);
          return true;
        }
        on_invalid(info);
      }
      const auto left = deadline - std::chrono::steady_clock::now();
      if (left <= std::chrono::steady_clock::duration::zero()) return false;
      // Wake at least every 50 ms: a wait that misses a notification costs little.
      const double wait_s = std::min(0.05, std::chrono::duration<double>(left).count());
      reader_->wait_for_unread_message(eprosima::fastrtps::Duration_t(wait_s));
    }
  }
  int matched() const override {
    dds::SubscriptionMatchedStatus status;
    reader_->get_subscription_matched_status(status);
    return status.current_count;
  }

 protected:
  virtual void on_sample(const dds::SampleInfo&, const Msg&) {}
  virtual void on_invalid(const dds::SampleInfo&) {}

 private:
  std::shared_ptr<Participant> participant_;
  dds::Subscriber* subscriber_;  // owned by the participant
  dds::DataReader* reader_ = nullptr;
  Wire<Msg> scratch_;
};

}  // namespace swarmrl::fastdds
