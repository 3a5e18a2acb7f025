#include "runtime/cyclonedds/internal/convert.h"

#include <cstdint>
#include <string>
#include <vector>

namespace swarmrl::cyclonedds {

namespace {

// How one string or sequence field goes between a runtime message and
// idlc's C struct (scalars: transport::copy_field); wire_fields.h says which
// fields there are.
using transport::copy_field;

// Cyclone's C mapping has no const: the wire struct only aliases `in` for the
// duration of one dds_write(), which reads it.
void copy_field(const std::string& in, char*& out) { out = const_cast<char*>(in.c_str()); }

void copy_field(const char* in, std::string& out) {
  if (in == nullptr) {
    out.clear();
  } else {
    out.assign(in);
  }
}

template <class T, class Seq>
requires requires(Seq seq) { seq._buffer; }
void copy_field(const std::vector<T>& in, Seq& out) {
  out._maximum = static_cast<std::uint32_t>(in.size());
  out._length = static_cast<std::uint32_t>(in.size());
  out._buffer = const_cast<T*>(in.data());
  out._release = false;
}

template <class Seq, class T>
requires requires(Seq seq) { seq._buffer; }
void copy_field(const Seq& in, std::vector<T>& out) {
  if (in._length == 0 || in._buffer == nullptr) {
    out.clear();
    return;
  }
  out.assign(in._buffer, in._buffer + in._length);
}

}  // namespace

#define SWARMRL_COPY_FIELD(type, name) copy_field(in.name, out.name);
#define SWARMRL_CONVERT(Message)                                              \
  void to_wire(const transport::Message& in, swarmrl_wire_##Message& out) {   \
    SWARMRL_WIRE_FIELDS_##Message(SWARMRL_COPY_FIELD)                         \
  }                                                                           \
  void from_wire(const swarmrl_wire_##Message& in, transport::Message& out) { \
    SWARMRL_WIRE_FIELDS_##Message(SWARMRL_COPY_FIELD)                         \
  }
SWARMRL_WIRE_MESSAGES(SWARMRL_CONVERT)
#undef SWARMRL_CONVERT
#undef SWARMRL_COPY_FIELD

}  // namespace swarmrl::cyclonedds
