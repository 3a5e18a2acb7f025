#include "runtime/cyclonedds/internal/senders.h"

#include <algorithm>

namespace swarmrl::cyclonedds {

void Senders::heard(dds_instance_handle_t writer) {
  if (std::find(heard_.begin(), heard_.end(), writer) != heard_.end()) return;
  if (heard_.size() < kMaxSenders) heard_.push_back(writer);
}

int Senders::matched(dds_entity_t reader) {
  dds_return_t n = 0;
  for (;;) {
    n = dds_get_matched_publications(reader, matched_.data(), matched_.size());
    if (n < 0) return 0;
    if (static_cast<std::size_t>(n) <= matched_.size()) break;
    matched_.resize(static_cast<std::size_t>(n));  // more writers than ever before
  }
  const auto first = matched_.begin(), last = matched_.begin() + n;
  std::erase_if(heard_, [&](dds_instance_handle_t w) { return std::find(first, last, w) == last; });
  return static_cast<int>(heard_.size());
}

}  // namespace swarmrl::cyclonedds
