#include "runtime/process/random_id.h"

#include <random>

namespace swarmrl::process {

std::uint64_t random_process_id() {
  std::random_device device;
  std::uint64_t id = 0;
  while (id == 0) id = (std::uint64_t{device()} << 32) ^ device();
  return id;
}

}  // namespace swarmrl::process
