// from_wire moves the big sequences out of the (scratch) wire sample: the
// reader's scratch sample is refilled by the next take anyway.
#include "runtime/fastdds/internal/convert.h"

#include <string>
#include <utility>
#include <vector>

namespace swarmrl::fastdds {

namespace {

// How one string or sequence field goes between a runtime message and the
// class fastddsgen generates, through its mutable accessor (scalars:
// transport::copy_field); wire_fields.h says which fields there are. Into the
// wire sample: copied into its own buffers, which Fast DDS serializes from.
// Out of it: sequences are moved (from_wire passes them as rvalues).
using transport::copy_field;

void copy_field(const std::string& in, std::string& out) { out = in; }

template <class T>
void copy_field(const std::vector<T>& in, std::vector<T>& out) {
  out = in;
}

template <class T>
void copy_field(std::vector<T>&& in, std::vector<T>& out) {
  out = std::move(in);
}

}  // namespace

#define SWARMRL_PUT_FIELD(type, name) copy_field(in.name, out.name());
#define SWARMRL_GET_FIELD(type, name) copy_field(std::move(in.name()), out.name);
#define SWARMRL_CONVERT(Message)                                   \
  void to_wire(const transport::Message& in, wire::Message& out) { \
    SWARMRL_WIRE_FIELDS_##Message(SWARMRL_PUT_FIELD)               \
  }                                                                \
  void from_wire(wire::Message& in, transport::Message& out) {     \
    SWARMRL_WIRE_FIELDS_##Message(SWARMRL_GET_FIELD)               \
  }
SWARMRL_WIRE_MESSAGES(SWARMRL_CONVERT)
#undef SWARMRL_CONVERT
#undef SWARMRL_GET_FIELD
#undef SWARMRL_PUT_FIELD

}  // namespace swarmrl::fastdds
