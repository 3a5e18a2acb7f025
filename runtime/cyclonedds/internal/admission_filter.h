// transport::admitted() (runtime/transport/admission.h) as a Cyclone DDS
// topic filter. Cyclone runs a topic's filter on every sample with data for
// a reader of that topic before the sample can make an instance
// (dds_rhc_default.c, rhc_store_new_instance), and drops what it refuses
// without holding up the delivery of anything else. Keyed topics only.
#pragma once

#include <dds/dds.h>

#include "runtime/cyclonedds/internal/convert.h"
#include "runtime/transport/admission.h"

namespace swarmrl::cyclonedds {

// The filter. It runs with Cyclone's reader locks held: no DDS call, and
// nothing thrown out of it.
template <class Msg>
bool admit_sample(const void* sample) noexcept {
  try {
    Msg m;
    from_wire(*static_cast<const Wire<Msg>*>(sample), m);
    return transport::admitted(m);
  } catch (...) {
    return false;  // out of memory converting it: not admitted
  }
}

// Weights are checked where they lie, without a copy of the parameters.
template <>
bool admit_sample<transport::PolicyWeights>(const void* sample) noexcept;

// Msg's filter function; null for a keyless topic, which needs none.
template <class Msg>
constexpr dds_topic_filter_sample_fn admission_function() {
  if constexpr (transport::Admitted<Msg>) {
    return &admit_sample<Msg>;
  } else {
    return nullptr;
  }
}

// Sets `fn` as the filter of `topic`; throws TransportError.
void set_admission_filter(dds_entity_t topic, dds_topic_filter_sample_fn fn);

}  // namespace swarmrl::cyclonedds
