// Names of enum values from a table in the enum's order, one line per enum
// instead of a switch each.
#pragma once

#include <array>
#include <cstddef>

namespace swarmrl::transport {

// names[value], or `fallback` for a value outside the table (a byte of a
// corrupt sample, say).
template <class Enum, std::size_t N>
constexpr const char* name_in(const std::array<const char*, N>& names, Enum value,
                              const char* fallback = "?") {
  const auto i = static_cast<std::size_t>(value);
  return i < N ? names[i] : fallback;
}

}  // namespace swarmrl::transport
