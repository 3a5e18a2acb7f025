// Samples of every swarmrl message with every field drawn at random, for the
// flood (flood.h): integers at and beyond their bounds, floats including NaN
// and infinities, enums of any byte value, strings and vectors of random
// length. Well formed for DDS (they serialise), wrong for swarmrl.
#pragma once

#include <cmath>
#include <concepts>
#include <cstdint>
#include <iterator>
#include <limits>
#include <string>
#include <type_traits>
#include <vector>

#include "env/rng.h"
#include "runtime/transport/messages.h"

namespace swarmrl::chaos {

class RandomFill {
 public:
  RandomFill(std::uint64_t seed, std::size_t max_elements)
      : rng_(seed), max_elements_(max_elements) {}

  // fill(m): every field of m, for each message of runtime/transport/messages.h.
#define SWARMRL_FILL_FIELD(type, name) draw(m.name);
#define SWARMRL_FILL_MESSAGE(Message) \
  void fill(transport::Message& m) { SWARMRL_WIRE_FIELDS_##Message(SWARMRL_FILL_FIELD) }
  SWARMRL_WIRE_MESSAGES(SWARMRL_FILL_MESSAGE)
#undef SWARMRL_FILL_MESSAGE
#undef SWARMRL_FILL_FIELD

  env::Rng& rng() { return rng_; }
  bool chance(double p) { return rng_.uniform01() < p; }

 private:
  // One of a few kinds of value, drawn alike: the type's bounds (and NaN and
  // the infinities) as often as plausible values.
  template <std::integral T>
  void draw(T& v) {
    using L = std::numeric_limits<T>;
    const T picks[] = {0, L::max(), L::min(), static_cast<T>(rng_.uniform_int(64)),
                       static_cast<T>(rng_.next())};  // uniform_int(64): plausible ids and sizes
    v = picks[rng_.uniform_int(std::size(picks))];
  }
  template <class T>
  requires std::is_enum_v<T>
  void draw(T& v) {
    v = static_cast<T>(static_cast<std::underlying_type_t<T>>(rng_.uniform_int(256)));
  }
  template <std::floating_point T>
  void draw(T& v) {
    using L = std::numeric_limits<T>;
    const T plausible = static_cast<T>(rng_.normal() * 1e3);
    const T picks[] = {L::quiet_NaN(), L::infinity(), -L::infinity(), L::max(),
                       plausible,      plausible,     plausible,      plausible};
    v = picks[rng_.uniform_int(std::size(picks))];
  }
  void draw(std::string& s) {
    s.resize(length(256));
    for (char& c : s) c = static_cast<char>(' ' + rng_.uniform_int(95));  // printable
  }
  template <class T>
  void draw(std::vector<T>& v) {
    v.resize(length(max_elements_));
    for (T& x : v) draw(x);
  }
  // 0, 1, a few, or up to `most`.
  std::size_t length(std::size_t most) {
    switch (rng_.uniform_int(4)) {
      case 0:
        return 0;
      case 1:
        return 1;
      case 2:
        return rng_.uniform_int(8);
      default:
        return rng_.uniform_int(most + 1);
    }
  }

  env::Rng rng_;
  std::size_t max_elements_;
};

}  // namespace swarmrl::chaos
