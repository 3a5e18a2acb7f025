// The observation writers of docs/environment.md "Observation of UAV i"
// (PAPER) and "Local observation" (LOCAL): CoverageEnv::write_observation
// walks the parts of the scenario's kind as env/obs_layout.h declares them
// and writes each straight into the caller's buffer. Nothing here allocates:
// the field map, the coverage map's blocks and the swarm summary are kept up
// to date by the step (place_uavs, visit, refresh_swarm), and the
// nearest-neighbour sort uses a scratch buffer sized in the constructor.
#include <algorithm>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <iterator>
#include <utility>

#include "env/coverage_env.h"

namespace swarmrl::env {

// The field map: per cell the active UAVs on it, and the map value as every
// UAV sees a cell it does not stand on (1.0 where another UAV stands), for
// `uavs` (every UAV counted on a cell and every active one must be among
// them). Only the cells they were counted on and now stand on change.
void CoverageEnv::place_uavs(const int* uavs, int count) {
  const int w = scenario_.width;
  for (int k = 0; k < count; ++k) {
    const int i = uavs[k];
    const int c = placed_cell_[i];
    if (c < 0) continue;
    --occupants_[c];
    field_map_[placed_field_[i]] = occupants_[c] ? 1.0f : base_map_[c];
    placed_cell_[i] = -1;
  }
  for (int k = 0; k < count; ++k) {
    const int i = uavs[k];
    if (!active_[i]) continue;
    const int c = y_[i] * w + x_[i];
    const int f = (y_[i] + field_pad_) * field_stride_ + x_[i] + field_pad_;
    ++occupants_[c];
    field_map_[f] = 1.0f;
    placed_cell_[i] = c;
    placed_field_[i] = f;
  }
}

// Every UAV in touched_ (an episode start, a restored field).
void CoverageEnv::touch_all() {
  for (int i = 0; i < scenario_.num_uavs; ++i) touched_[i] = changed_[i] = i;
  num_touched_ = num_changed_ = scenario_.num_uavs;
  num_flying_ = 0;
}

// The field map from scratch, after the grid was set (an episode start, a
// restored field).
void CoverageEnv::rebuild_field_map() {
  const int w = scenario_.width;
  for (int y = 0; y < scenario_.height; ++y) {  // the border (outside the grid) stays 1.0
    std::copy_n(base_map_.begin() + y * w, w, field_map_.begin() + field_index(y * w));
  }
  std::fill(occupants_.begin(), occupants_.end(), 0);
  std::fill(placed_cell_.begin(), placed_cell_.end(), -1);
  place_uavs(touched_.data(), num_touched_);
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

// LOCAL part 8's sums over the active UAVs (all among `uavs`), once per
// step, and their positions in index order for part 5.
void CoverageEnv::refresh_swarm(const int* uavs, int count) {
  if (scenario_.observation != ObservationKind::Local) return;  // PAPER reads none of it
  unvisited_share_ = static_cast<float>(static_cast<double>(unvisited_size_) / free_cells_);
  active_count_ = 0;
  active_condition_sum_h_ = 0;
  for (int k = 0; k < count; ++k) {
    const int i = uavs[k];
    if (!active_[i]) continue;
    swarm_x_[active_count_] = x_[i];
    swarm_y_[active_count_] = y_[i];
    swarm_id_[active_count_] = static_cast<std::uint32_t>(i);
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
  // The kind's parts in the order of its table, each writer inlined.
  if (scenario_.observation == ObservationKind::Local) {
    write_parts<kLocalParts>(i, o, std::make_index_sequence<std::size(kLocalParts)>{});
  } else {
    write_parts<kPaperParts>(i, o, std::make_index_sequence<std::size(kPaperParts)>{});
  }
}

template <const auto& kParts, std::size_t... I>
void CoverageEnv::write_parts(int i, float* o, std::index_sequence<I...>) const {
  ((o = write_part<kParts[I].part>(i, o)), ...);
}

// One part of UAV i's observation at o; returns the end of what it wrote.
template <ObsPart kPart>
float* CoverageEnv::write_part(int i, float* o) const {
  const Scenario& s = scenario_;
  const int n = s.num_uavs, w = s.width, h = s.height;
  const int xi = x_[i], yi = y_[i];
  if constexpr (kPart == ObsPart::Map) {  // cells holding another active UAV are 1
    // PAPER's field map has no border: its layout is the map's.
    std::memcpy(o, field_map_.data(), sizeof(float) * cells_);
    o[yi * w + xi] = own_cell_value(i);
    return o + cells_;
  } else if constexpr (kPart == ObsPart::OwnPosition) {
    o[0] = pos_x_[xi];
    o[1] = pos_y_[yi];
    return o + 2;
  } else if constexpr (kPart == ObsPart::OtherOffsets) {  // (0, 0) if inactive
    for (int j = 0; j < n; ++j) {
      if (j == i) continue;
      *o++ = active_[j] ? off_x_[x_[j] - xi + w - 1] : 0.0f;
      *o++ = active_[j] ? off_y_[y_[j] - yi + h - 1] : 0.0f;
    }
    return o;
  } else if constexpr (kPart == ObsPart::ClosestUnvisited) {  // (0, 0) if none
    const int target = closest_unvisited(xi, yi);
    o[0] = target < 0 ? 0.0f : off_x_[target % w - xi + w - 1];
    o[1] = target < 0 ? 0.0f : off_y_[target / w - yi + h - 1];
    return o + 2;
  } else if constexpr (kPart == ObsPart::Surroundings) {  // N, E, S, W; 1.0 outside
    for (int a = 0; a < kNumActions; ++a) {
      const int x = xi + kActionDx[a], y = yi + kActionDy[a];
      o[a] = (x < 0 || x >= w || y < 0 || y >= h) ? 1.0f : field_map_[field_index(y * w + x)];
    }
    return o + kNumActions;
  } else if constexpr (kPart == ObsPart::History) {  // most recent first, one-hot N, E, S, W
    std::memset(o, 0, sizeof(float) * kNumActions * kHistoryLength);
    for (int k = 0; k < kHistoryLength; ++k) {
      if (history_[i][k] >= 0) o[kNumActions * k + history_[i][k]] = 1.0f;
    }
    return o + kNumActions * kHistoryLength;
  } else if constexpr (kPart == ObsPart::OwnCondition) {
    *o = condition_f_[i];
    return o + 1;
  } else if constexpr (kPart == ObsPart::OtherConditions) {
    for (int j = 0; j < n; ++j) {
      if (j != i) *o++ = condition_f_[j];
    }
    return o;
  } else if constexpr (kPart == ObsPart::OtherActive) {
    for (int j = 0; j < n; ++j) {
      if (j != i) *o++ = active_[j] ? 1.0f : 0.0f;
    }
    return o;
  } else if constexpr (kPart == ObsPart::Wind) {
    o[0] = wind_f_[0];
    o[1] = wind_f_[1];
    return o + 2;
  } else if constexpr (kPart == ObsPart::LocalView) {
    return write_local_view(i, o);
  } else if constexpr (kPart == ObsPart::CoverageMap) {
    std::memcpy(o, coverage_map_.data(), sizeof(float) * coverage_map_.size());
    return o + coverage_map_.size();
  } else if constexpr (kPart == ObsPart::Neighbours) {
    return write_neighbours(i, o);
  } else {
    static_assert(kPart == ObsPart::Swarm);
    const int others = active_count_ - (active_[i] ? 1 : 0);
    const int others_h = active_condition_sum_h_ - (active_[i] ? condition_h_[i] : 0);
    o[0] = others_share_[others];
    o[1] = others > 0 ? static_cast<float>(others_h / (100.0 * others)) : 0.0f;
    o[2] = unvisited_share_;
    return o + 3;
  }
}

// LOCAL part 1: rows dy = -r..r (south first), in each dx = -r..r (west
// first); 1.0 outside the grid; the centre is the UAV's own cell. The field
// map has a border of r cells of 1.0 around the grid for LOCAL, so every row
// of the view is one copy.
float* CoverageEnv::write_local_view(int i, float* o) const {
  const int r = scenario_.view_radius;
  const int side = 2 * r + 1;
  // Row yi - r, column xi - r of the grid: (yi - r + pad, xi - r + pad) with pad = r.
  const float* row = field_map_.data() + static_cast<std::size_t>(y_[i]) * field_stride_ + x_[i];
  for (int dy = 0; dy < side; ++dy, row += field_stride_, o += side) {
    for (int dx = 0; dx < side; ++dx) o[dx] = row[dx];
  }
  (o - side * side)[r * side + r] = own_cell_value(i);
  return o;
}

// LOCAL part 5: the other active UAVs by (Manhattan distance, index), the
// first k as (dx, dy, condition, 1); empty slots all zeros. Keys distance *
// kMaxUavs + index in the scratch buffer, the k smallest taken in order (a
// partial selection sort: k is small, the swarm at most 64).
float* CoverageEnv::write_neighbours(int i, float* o) const {
  const int w = scenario_.width, h = scenario_.height;
  const int k = scenario_.neighbours;
  const int xi = x_[i], yi = y_[i];
  // Keys of every active UAV, in index order (refresh_swarm's arrays):
  // branch-free, so the compiler vectorises it.
  std::uint32_t* keys = neighbour_keys_.data();
  const int m = active_count_;
  for (int q = 0; q < m; ++q) {
    const auto d =
        static_cast<std::uint32_t>(std::abs(swarm_x_[q] - xi) + std::abs(swarm_y_[q] - yi));
    keys[q] = d * kMaxUavs + swarm_id_[q];
  }
  // An active UAV's own key is the smallest (distance 0, no other active
  // UAV on its cell): take one more and drop it.
  const int self = active_[i] ? 1 : 0;
  const int filled = std::min(k, m - self);
  for (int slot = -self; slot < filled; ++slot) {
    std::uint32_t smallest = UINT32_MAX;  // the smallest key left, then removed
    for (int q = 0; q < m; ++q) smallest = std::min(smallest, keys[q]);
    for (int q = 0; q < m; ++q) keys[q] = keys[q] == smallest ? UINT32_MAX : keys[q];
    if (slot < 0) continue;
    const int j = static_cast<int>(smallest % kMaxUavs);
    o[0] = off_x_[x_[j] - xi + w - 1];
    o[1] = off_y_[y_[j] - yi + h - 1];
    o[2] = condition_f_[j];
    o[3] = 1.0f;
    o += 4;
  }
  std::fill_n(o, 4 * (k - filled), 0.0f);
  return o + 4 * (k - filled);
}

}  // namespace swarmrl::env
