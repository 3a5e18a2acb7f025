// Which lines of a kind were printed already, keyed by sender and reason: a
// participant flooding a topic with ever new ids must neither flood the log
// nor grow the set. At most `capacity` keys are remembered; the first key
// past them is told `last` (print that further ones are not printed), every
// later one `nothing`.
#pragma once

#include <cstddef>
#include <set>

namespace swarmrl::process {

enum class Say { first, last, nothing };

template <class Key>
class SaidOnce {
 public:
  explicit SaidOnce(std::size_t capacity = 8) : capacity_(capacity) {}

  Say say(const Key& key) {
    if (keys_.count(key)) return Say::nothing;
    if (keys_.size() < capacity_) {
      keys_.insert(key);
      return Say::first;
    }
    if (full_said_) return Say::nothing;
    full_said_ = true;
    return Say::last;
  }
  std::size_t size() const { return keys_.size(); }

 private:
  std::size_t capacity_;
  std::set<Key> keys_;
  bool full_said_ = false;
};

}  // namespace swarmrl::process
