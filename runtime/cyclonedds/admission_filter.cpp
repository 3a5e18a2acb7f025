#include "runtime/cyclonedds/internal/admission_filter.h"

#include <span>

#include "runtime/cyclonedds/internal/entity.h"
#include "runtime/transport/transport.h"

namespace swarmrl::cyclonedds {

template <>
bool admit_sample<transport::PolicyWeights>(const void* sample) noexcept {
  const auto& w = *static_cast<const swarmrl_wire_PolicyWeights*>(sample);
  const std::span<const float> params(w.params._buffer, w.params._buffer ? w.params._length : 0);
  return transport::admitted_weights(w.learner_id, w.checksum, params);
}

void set_admission_filter(dds_entity_t topic, dds_topic_filter_sample_fn fn) {
  dds_topic_filter filter{};
  filter.mode = DDS_TOPIC_FILTER_SAMPLE;
  filter.f.sample = fn;
  const dds_return_t rc = dds_set_topic_filter_extended(topic, &filter);
  if (rc != DDS_RETCODE_OK) {
    throw transport::TransportError(dds_error("setting a topic's admission filter", rc));
  }
}

}  // namespace swarmrl::cyclonedds
