// How the process's allocator treats large blocks (training fragments and
// weights: hundreds of KB to MBs each, allocated and freed every iteration).
#pragma once

namespace swarmrl::process {

// glibc maps a block of at least 256 KiB on its own and unmaps it when freed.
// By default it raises that threshold to the largest block freed so far, so
// after the first burst of fragments they come from the heap, whose free
// pages stay resident: a learner that once held a burst (resumed, meeting
// its actors' queued fragments) stayed 12 MB above a fresh one for good
// (docs/results.md, "Faults survived"). Fixing the threshold keeps resident
// memory at what the process holds. Called once, first thing in main().
void return_large_blocks_when_freed();

}  // namespace swarmrl::process
