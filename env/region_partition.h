// Splits the free cells of a grid into one contiguous region per UAV, each
// holding that UAV's start cell, of near-equal size (the pre-divided baseline's
// first step). Balanced breadth-first growth from the start cells, then
// boundary cells move from larger to smaller neighbouring regions while the
// donor stays connected.
#pragma once

#include <cstdint>
#include <vector>

namespace swarmrl::env {

// obstacle[width*height]; starts: one free cell per region. Returns the region
// of every cell (-1 for obstacles). Regions are 4-connected if the free space is.
std::vector<int> partition_regions(int width, int height, const std::vector<std::uint8_t>& obstacle,
                                   const std::vector<int>& starts);

}  // namespace swarmrl::env
