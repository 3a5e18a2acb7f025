// For backends: implements Transport's per-topic make_*() from the backend's
// two templates, so that a backend writes how to make an endpoint once, not
// once per topic. Backend (CRTP) provides
//   template <class Message> std::unique_ptr<Writer<Message>> writer(partition);
//   template <class Message> std::unique_ptr<Reader<Message>> reader(partition);
//   template <class Message, class Base> std::unique_ptr<Base> liveliness_reader(partition);
// (the topic of Message: kTopicOf<Message>, topics.h; `partition` empty: the
// run's); the last one's lost-instance tracking is vendor-specific.
#pragma once

#include <memory>
#include <string>
#include <type_traits>

#include "runtime/transport/topics.h"
#include "runtime/transport/transport.h"

namespace swarmrl::transport {

template <class Backend>
class TypedTransport : public Transport {
 public:
#define SWARMRL_DEFINE_ENDPOINT_MAKERS(Message, kind, stem, ReaderType)                       \
  std::unique_ptr<Writer<Message>> make_##stem##_writer(const std::string& partition) final { \
    return self().template writer<Message>(partition);                                        \
  }                                                                                           \
  std::unique_ptr<ReaderType> make_##stem##_reader(const std::string& partition) final {      \
    return reader_of<Message, ReaderType>(partition);                                         \
  }
  SWARMRL_TOPICS(SWARMRL_DEFINE_ENDPOINT_MAKERS)
#undef SWARMRL_DEFINE_ENDPOINT_MAKERS

 private:
  Backend& self() { return static_cast<Backend&>(*this); }

  // A plain reader, or for a keyed status topic the backend's liveliness one.
  template <class Message, class ReaderType>
  std::unique_ptr<ReaderType> reader_of(const std::string& partition) {
    if constexpr (std::is_same_v<ReaderType, Reader<Message>>) {
      return self().template reader<Message>(partition);
    } else {
      return self().template liveliness_reader<Message, ReaderType>(partition);
    }
  }
};

}  // namespace swarmrl::transport
