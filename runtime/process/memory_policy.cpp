#include "runtime/process/memory_policy.h"

#include <malloc.h>

namespace swarmrl::process {

void return_large_blocks_when_freed() {
  // Setting it turns glibc's dynamic adjustment off (mallopt(3)).
  mallopt(M_MMAP_THRESHOLD, 256 * 1024);
}

}  // namespace swarmrl::process
