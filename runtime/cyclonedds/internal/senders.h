// The writers a reader took valid samples from, as far as they are still
// matched: a weights reader's learners (transport.h, Reader::matched()).
#pragma once

#include <dds/dds.h>

#include <cstddef>
#include <vector>

namespace swarmrl::cyclonedds {

class Senders {
 public:
  void heard(dds_instance_handle_t writer);
  // How many writers matched with `reader` were heard; forgets the others.
  int matched(dds_entity_t reader);

 private:
  // Past it a new sender is not remembered (and counts as not heard): a
  // bound under ever new writers.
  static constexpr std::size_t kMaxSenders = 4096;
  std::vector<dds_instance_handle_t> heard_;
  std::vector<dds_instance_handle_t> matched_ = std::vector<dds_instance_handle_t>(8);
};

}  // namespace swarmrl::cyclonedds
