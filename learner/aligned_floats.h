// Float buffers the learner computes on, allocated on 64-byte boundaries.
// Eigen picks scalar or vector code for the first and last elements of an
// operation by the address of its operands, and the two round differently in
// the last bit: on buffers wherever the heap put them, the same training
// drifted apart between two trainers within one update (trainer_test). With
// every such buffer aligned, each element always takes the same path, so a
// SYNC training repeats bit for bit whatever else the process allocated.
#pragma once

#include <Eigen/Core>

#include <vector>

namespace swarmrl::learner {

using AlignedFloats = std::vector<float, Eigen::aligned_allocator<float>>;

}  // namespace swarmrl::learner
