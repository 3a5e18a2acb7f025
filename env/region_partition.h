// Splits the free cells of a grid into one contiguous region per UAV, each
// holding that UAV's start cell, of near-equal load (the pre-divided baseline's
// first step, and the re-planner's from the UAVs' current cells). Balanced
// breadth-first growth from the start cells, then boundary cells move from
// heavier to lighter neighbouring regions while the donor stays connected,
// then (three or more regions) chains of such moves through intermediate
// regions where no direct move is left (thin regions grown from start cells
// close together).
#pragma once

#include <cstdint>
#include <vector>

namespace swarmrl::env {

// obstacle[width*height]; starts: one free cell per region. Returns the region
// of every cell (-1 for obstacles). Regions are 4-connected if the free space
// is. Every free cell weighs 1: regions of near-equal size.
std::vector<int> partition_regions(int width, int height, const std::vector<std::uint8_t>& obstacle,
                                   const std::vector<int>& starts);

// The same with a load per cell (weight[width*height] >= 0; obstacles'
// entries unused): regions of near-equal total weight. Growth gives the next
// cell to the lightest region; balancing moves a cell of weight w from region
// d to a neighbouring region r only while load(d) - w >= load(r) + w, so it
// never overshoots (cells of weight 0 never move).
std::vector<int> partition_regions(int width, int height, const std::vector<std::uint8_t>& obstacle,
                                   const std::vector<int>& starts, const std::vector<int>& weight);

// Is region `r` (cells with region[c] == r) without cell `removed` still
// 4-connected? `start` is a cell of the region other than `removed`.
bool connected_without(int width, int height, const std::vector<int>& region, int r, int removed,
                       int start);

}  // namespace swarmrl::env
