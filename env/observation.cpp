// The observation writers of docs/environment.md "Observation of UAV i"
// (PAPER) and "Local observation" (LOCAL): CoverageEnv::write_observation
// walks the parts of the scenario's kind as env/obs_layout.h declares them
// and writes each straight into the caller's buffer. Nothing here allocates:
// the field map, the coverage map's blocks and the swarm summary are kept up
// to date by the step (place_uavs, visit, refresh_swarm), and the
// nearest-neighbour sort uses a scratch buffer sized in the constructor.
#include <algorithm>
#include <cstdlib>
#include <cstring>

#include "env/coverage_env.h"

namespace swarmrl::env {

// The field map: per cell the active UAVs on it, and the map value as every
// UAV sees a cell it does not stand on (1.0 where another UAV stands). O(num_uavs):
// only the cells the UAVs were counted on and now stand on change.
void CoverageEnv::place_uavs() {
  for (int i = 0; i < scenario_.num_uavs; ++i) {
    const int c = placed_cell_[i];
    if (c < 0) continue;
    --occupants_[c];
    field_map_[c] = occupants_[c] ? 1.0f : base_map_[c];
    placed_cell_[i] = -1;
  }
  for (int i = 0; i < scenario_.num_uavs; ++i) {
    if (!active_[i]) continue;
    const int c = y_[i] * scenario_.width + x_[i];
    ++occupants_[c];
    field_map_[c] = 1.0f;
    placed_cell_[i] = c;
  }
}

// The field map from scratch, after the grid was set (an episode start, a
// restored field).
void CoverageEnv::rebuild_field_map() {
  std::copy(base_map_.begin(), base_map_.end(), field_map_.begin());
  std::fill(occupants_.begin(), occupants_.end(), 0);
  std::fill(placed_cell_.begin(), placed_cell_.end(), -1);
  place_uavs();
}

// LOCAL part 2 from scratch (at an episode start or a restored field): each
// block's free cells and those with count 0. visit() keeps it up to date.
void CoverageEnv::count_blocks() {
  if (block_of_.empty()) return;
  std::fill(block_free_.begin(), block_free_.end(), 0);
  std::fill(block_unvisited_.begin(), block_unvisited_.end(), 0);
  for (int c = 0; c < cells_; ++c) {
    if (obstacle_[c]) continue;
    ++block_free_[block_of_[c]];
    if (count_[c] == 0) ++block_unvisited_[block_of_[c]];
  }
  for (std::size_t b = 0; b < block_free_.size(); ++b) {
    coverage_map_[b] =
        block_free_[b] == 0
            ? 0.0f
            : static_cast<float>(static_cast<double>(block_unvisited_[b]) / block_free_[b]);
  }
}

// LOCAL part 8's sums over the active UAVs, once per step (O(num_uavs)).
void CoverageEnv::refresh_swarm() {
  active_count_ = 0;
  active_condition_sum_h_ = 0;
  for (int i = 0; i < scenario_.num_uavs; ++i) {
    if (!active_[i]) continue;
    ++active_count_;
    active_condition_sum_h_ += condition_h_[i];
  }
}

// Observation section 4: by Manhattan distance, ties to the lowest cell index.
// Early in an episode most cells are unvisited: search rings of growing
// distance around (x, y). Once a ring search would examine more cells than are
// left unvisited, a branch-free minimum over the compact unvisited list
// (vectorises) is cheaper.
int CoverageEnv::closest_unvisited(int x, int y) const {
  const int m = unvisited_size_;
  if (m == 0) return -1;
  const int w = scenario_.width, h = scenario_.height;
  const std::int32_t* slot = unvisited_slot_.data();
  int examined = 0;
  for (int d = 1; examined + 4 * d <= m; ++d) {
    int best = INT32_MAX;
    // Cells at distance d: (x + dx, y +- (d - |dx|)).
    for (int dx = -d; dx <= d; ++dx) {
      const int cx = x + dx;
      if (cx < 0 || cx >= w) continue;
      const int dy = d - std::abs(dx);
      const int low = y - dy, high = y + dy;
      if (low >= 0) {
        const int c = low * w + cx;
        if (slot[c] >= 0) best = std::min(best, c);
      }
      if (dy != 0 && high < h) {
        const int c = high * w + cx;
        if (slot[c] >= 0) best = std::min(best, c);
      }
    }
    if (best != INT32_MAX) return best;
    examined += 4 * d;
  }
  const std::int32_t* ux = unvisited_x_.data();
  const std::int32_t* uy = unvisited_y_.data();
  const std::int32_t* uc = unvisited_cell_.data();
  const std::int32_t cells = cells_;
  std::int32_t best = INT32_MAX;
  for (int k = 0; k < m; ++k) {
    const std::int32_t key = (std::abs(ux[k] - x) + std::abs(uy[k] - y)) * cells + uc[k];
    best = std::min(best, key);
  }
  return best % cells;
}

// The map value of UAV i's own cell: 1.0 only if another active UAV stands
// there too (field_map_ counts i itself while it is active).
float CoverageEnv::own_cell_value(int i) const {
  const int c = y_[i] * scenario_.width + x_[i];
  const int others = occupants_[c] - (active_[i] ? 1 : 0);
  return others > 0 ? 1.0f : base_map_[c];
}

void CoverageEnv::write_observations(float* obs) const {
  for (int i = 0; i < scenario_.num_uavs; ++i) write_observation(i, obs + i * obs_size_);
}

void CoverageEnv::write_observation(int i, float* o) const {
  for (const ObsPartSpec& spec : kind_parts(scenario_.observation)) o = write_part(spec.part, i, o);
}

// One part of UAV i's observation at o; returns the end of what it wrote.
float* CoverageEnv::write_part(ObsPart part, int i, float* o) const {
  const Scenario& s = scenario_;
  const int n = s.num_uavs, w = s.width, h = s.height;
  const int xi = x_[i], yi = y_[i];
  switch (part) {
    case ObsPart::Map:  // cells holding another active UAV are 1
      std::memcpy(o, field_map_.data(), sizeof(float) * cells_);
      o[yi * w + xi] = own_cell_value(i);
      return o + cells_;
    case ObsPart::OwnPosition:
      *o++ = pos_x_[xi];
      *o++ = pos_y_[yi];
      return o;
    case ObsPart::OtherOffsets:  // (0, 0) if inactive
      for (int j = 0; j < n; ++j) {
        if (j == i) continue;
        *o++ = active_[j] ? off_x_[x_[j] - xi + w - 1] : 0.0f;
        *o++ = active_[j] ? off_y_[y_[j] - yi + h - 1] : 0.0f;
      }
      return o;
    case ObsPart::ClosestUnvisited: {  // (0, 0) if none
      const int target = closest_unvisited(xi, yi);
      *o++ = target < 0 ? 0.0f : off_x_[target % w - xi + w - 1];
      *o++ = target < 0 ? 0.0f : off_y_[target / w - yi + h - 1];
      return o;
    }
    case ObsPart::Surroundings:  // N, E, S, W; 1.0 outside the grid
      for (int a = 0; a < kNumActions; ++a) {
        const int x = xi + kActionDx[a], y = yi + kActionDy[a];
        *o++ = (x < 0 || x >= w || y < 0 || y >= h) ? 1.0f : field_map_[y * w + x];
      }
      return o;
    case ObsPart::History:  // most recent first, one-hot N, E, S, W
      std::memset(o, 0, sizeof(float) * kNumActions * kHistoryLength);
      for (int k = 0; k < kHistoryLength; ++k) {
        if (history_[i][k] >= 0) o[kNumActions * k + history_[i][k]] = 1.0f;
      }
      return o + kNumActions * kHistoryLength;
    case ObsPart::OwnCondition:
      *o++ = condition_f_[i];
      return o;
    case ObsPart::OtherConditions:
      for (int j = 0; j < n; ++j) {
        if (j != i) *o++ = condition_f_[j];
      }
      return o;
    case ObsPart::OtherActive:
      for (int j = 0; j < n; ++j) {
        if (j != i) *o++ = active_[j] ? 1.0f : 0.0f;
      }
      return o;
    case ObsPart::Wind:
      *o++ = wind_f_[0];
      *o++ = wind_f_[1];
      return o;
    case ObsPart::LocalView:
      return write_local_view(i, o);
    case ObsPart::CoverageMap:
      std::memcpy(o, coverage_map_.data(), sizeof(float) * coverage_map_.size());
      return o + coverage_map_.size();
    case ObsPart::Neighbours:
      return write_neighbours(i, o);
    case ObsPart::Swarm: {
      const int others = active_count_ - (active_[i] ? 1 : 0);
      const int others_h = active_condition_sum_h_ - (active_[i] ? condition_h_[i] : 0);
      *o++ = n > 1 ? static_cast<float>(static_cast<double>(others) / (n - 1)) : 0.0f;
      *o++ = others > 0 ? static_cast<float>(others_h / (100.0 * others)) : 0.0f;
      *o++ = static_cast<float>(static_cast<double>(unvisited_size_) / free_cells_);
      return o;
    }
  }
  return o;
}

// LOCAL part 1: rows dy = -r..r (south first), in each dx = -r..r (west
// first); 1.0 outside the grid; the centre is the UAV's own cell.
float* CoverageEnv::write_local_view(int i, float* o) const {
  const int w = scenario_.width, h = scenario_.height, r = scenario_.view_radius;
  const int side = 2 * r + 1;
  const int xi = x_[i], yi = y_[i];
  const int x_lo = std::max(0, xi - r), x_hi = std::min(w - 1, xi + r);
  const int west = x_lo - (xi - r), east = (xi + r) - x_hi, inside = x_hi - x_lo + 1;
  float* const view = o;
  for (int dy = -r; dy <= r; ++dy) {
    const int y = yi + dy;
    if (y < 0 || y >= h) {
      std::fill_n(o, side, 1.0f);
    } else {
      std::fill_n(o, west, 1.0f);
      std::memcpy(o + west, field_map_.data() + y * w + x_lo, sizeof(float) * inside);
      std::fill_n(o + west + inside, east, 1.0f);
    }
    o += side;
  }
  view[r * side + r] = own_cell_value(i);
  return o;
}

// LOCAL part 5: the other active UAVs by (Manhattan distance, index), the
// first k as (dx, dy, condition, 1); empty slots all zeros. A partial sort of
// keys distance * kMaxUavs + index in the scratch buffer.
float* CoverageEnv::write_neighbours(int i, float* o) const {
  const int n = scenario_.num_uavs, w = scenario_.width, h = scenario_.height;
  const int k = scenario_.neighbours;
  const int xi = x_[i], yi = y_[i];
  std::int32_t* keys = neighbour_keys_.data();
  int m = 0;
  for (int j = 0; j < n; ++j) {
    if (j == i || !active_[j]) continue;
    keys[m++] = (std::abs(x_[j] - xi) + std::abs(y_[j] - yi)) * kMaxUavs + j;
  }
  const int filled = std::min(k, m);
  std::partial_sort(keys, keys + filled, keys + m);
  for (int slot = 0; slot < filled; ++slot) {
    const int j = keys[slot] % kMaxUavs;
    *o++ = off_x_[x_[j] - xi + w - 1];
    *o++ = off_y_[y_[j] - yi + h - 1];
    *o++ = condition_f_[j];
    *o++ = 1.0f;
  }
  std::fill_n(o, 4 * (k - filled), 0.0f);
  return o + 4 * (k - filled);
}

}  // namespace swarmrl::env
