// The one declaration of the observation (docs/environment.md "Observation of
// UAV i" and "Local observation"): each kind's parts, in order, with the size
// of each part. The observation's size (Scenario::obs_size), where each part
// starts (ObsLayout, read by the learner's action mask) and the order the
// writers write in (CoverageEnv::write_observation walks kind_parts()) all
// derive from the tables below.
#pragma once

#include <array>
#include <span>

#include "env/scenario.h"

namespace swarmrl::env {

enum class ObsPart {
  // PAPER (and LOCAL where it shares a part).
  Map,               // height*width map values
  OwnPosition,       // x/(width-1), y/(height-1)
  OtherOffsets,      // per other UAV, index order
  ClosestUnvisited,  // offset to the closest unvisited free cell
  Surroundings,      // map value to the N, E, S, W
  History,           // 5 one-hot blocks of 4
  OwnCondition,
  OtherConditions,
  OtherActive,
  Wind,
  // LOCAL only.
  LocalView,    // (2r+1)^2 map values around the UAV
  CoverageMap,  // G*G blocks: share of unvisited free cells
  Neighbours,   // k slots of (dx, dy, condition, 1)
  Swarm,        // active others, their mean condition, unvisited share
};
constexpr int kObsParts = static_cast<int>(ObsPart::Swarm) + 1;

// A part's size, linear in the scenario's dimensions: fixed + per_cell *
// width*height + per_other * (num_uavs-1) + per_view_cell * (2r+1)^2 +
// per_block * G^2 + per_neighbour * k.
struct ObsPartSize {
  int fixed = 0, per_cell = 0, per_other = 0, per_view_cell = 0, per_block = 0, per_neighbour = 0;
};

struct ObsPartSpec {
  ObsPart part;
  const char* name;  // as docs/environment.md names it
  ObsPartSize size;
};

// docs/environment.md "Observation of UAV i": PAPER's parts in order.
inline constexpr ObsPartSpec kPaperParts[] = {
    {ObsPart::Map, "map", {.per_cell = 1}},
    {ObsPart::OwnPosition, "own position", {.fixed = 2}},
    {ObsPart::OtherOffsets, "offsets to the other UAVs", {.per_other = 2}},
    {ObsPart::ClosestUnvisited, "offset to the closest unvisited free cell", {.fixed = 2}},
    {ObsPart::Surroundings, "surroundings", {.fixed = kNumActions}},
    {ObsPart::History, "movement history", {.fixed = kNumActions * kHistoryLength}},
    {ObsPart::OwnCondition, "own condition", {.fixed = 1}},
    {ObsPart::OtherConditions, "other UAVs' conditions", {.per_other = 1}},
    {ObsPart::OtherActive, "other UAVs' active flags", {.per_other = 1}},
    {ObsPart::Wind, "wind", {.fixed = 2}},
};

// docs/environment.md "Local observation": LOCAL's parts in order.
inline constexpr ObsPartSpec kLocalParts[] = {
    {ObsPart::LocalView, "local view", {.per_view_cell = 1}},
    {ObsPart::CoverageMap, "coverage map", {.per_block = 1}},
    {ObsPart::OwnPosition, "own position", {.fixed = 2}},
    {ObsPart::ClosestUnvisited, "offset to the closest unvisited free cell", {.fixed = 2}},
    {ObsPart::Neighbours, "nearest other UAVs", {.per_neighbour = 4}},
    {ObsPart::History, "movement history", {.fixed = kNumActions * kHistoryLength}},
    {ObsPart::OwnCondition, "own condition", {.fixed = 1}},
    {ObsPart::Swarm, "swarm", {.fixed = 3}},
    {ObsPart::Wind, "wind", {.fixed = 2}},
};

constexpr std::span<const ObsPartSpec> kind_parts(ObservationKind kind) {
  if (kind == ObservationKind::Local) return kLocalParts;
  return kPaperParts;
}

// Where each part of one kind starts, for one scenario's dimensions.
class ObsLayout {
 public:
  struct Dims {
    ObservationKind kind = ObservationKind::Paper;
    int width = 10, height = 10, num_uavs = 2;
    int view_radius = 5, coarse_blocks = 8, neighbours = 3;
  };

  constexpr ObsLayout() : ObsLayout(Dims{}) {}
  constexpr explicit ObsLayout(const Dims& dims) : dims_(dims) {
    offset_.fill(-1);
    size_.fill(0);
    int at = 0;
    for (const ObsPartSpec& spec : kind_parts(dims.kind)) {
      const int index = static_cast<int>(spec.part);
      offset_[index] = at;
      size_[index] = part_size(spec.size);
      at += size_[index];
    }
    total_ = at;
  }
  static ObsLayout of(const Scenario& s) {
    return ObsLayout(Dims{s.observation, s.width, s.height, s.num_uavs, s.view_radius,
                          s.coarse_blocks, s.neighbours});
  }

  const Dims& dims() const { return dims_; }
  ObservationKind kind() const { return dims_.kind; }
  int num_uavs() const { return dims_.num_uavs; }
  constexpr int size() const { return total_; }
  bool has(ObsPart part) const { return offset_[static_cast<int>(part)] >= 0; }
  // Start of a part (-1 if this kind has no such part) and its size.
  int offset(ObsPart part) const { return offset_[static_cast<int>(part)]; }
  int size_of(ObsPart part) const { return size_[static_cast<int>(part)]; }

  // Named starts, as code reading one part asks for it.
  int map() const { return offset(ObsPart::Map); }
  int own_position() const { return offset(ObsPart::OwnPosition); }
  int other_offsets() const { return offset(ObsPart::OtherOffsets); }
  int closest_unvisited() const { return offset(ObsPart::ClosestUnvisited); }
  int surroundings() const { return offset(ObsPart::Surroundings); }
  int history() const { return offset(ObsPart::History); }
  int own_condition() const { return offset(ObsPart::OwnCondition); }
  int other_conditions() const { return offset(ObsPart::OtherConditions); }
  int other_active() const { return offset(ObsPart::OtherActive); }
  int wind() const { return offset(ObsPart::Wind); }
  int local_view() const { return offset(ObsPart::LocalView); }
  int coverage_map() const { return offset(ObsPart::CoverageMap); }
  int neighbours() const { return offset(ObsPart::Neighbours); }
  int swarm() const { return offset(ObsPart::Swarm); }

  // LOCAL: the view's side 2r+1, and the index in it of offset (dx, dy) from
  // the UAV (|dx|, |dy| <= r).
  int view_side() const { return 2 * dims_.view_radius + 1; }
  int view_index(int dx, int dy) const {
    return (dy + dims_.view_radius) * view_side() + dx + dims_.view_radius;
  }

  // Divisors of the normalised positions and offsets: a dimension of 1
  // divides by 1, not 0.
  int x_divisor() const { return dims_.width > 1 ? dims_.width - 1 : 1; }
  int y_divisor() const { return dims_.height > 1 ? dims_.height - 1 : 1; }

 private:
  constexpr int part_size(const ObsPartSize& p) const {
    const int view = (2 * dims_.view_radius + 1) * (2 * dims_.view_radius + 1);
    return p.fixed + p.per_cell * dims_.width * dims_.height + p.per_other * (dims_.num_uavs - 1) +
           p.per_view_cell * view + p.per_block * dims_.coarse_blocks * dims_.coarse_blocks +
           p.per_neighbour * dims_.neighbours;
  }

  Dims dims_;
  std::array<int, kObsParts> offset_{};
  std::array<int, kObsParts> size_{};
  int total_ = 0;
};

// The sizes docs/environment.md states: PAPER height*width + 31 + 4*(num_uavs-1)
// (135 for the paper scenario), LOCAL (2r+1)^2 + G^2 + 4k + 30 (227 by default).
static_assert(ObsLayout().size() == 10 * 10 + 31 + 4 * (2 - 1));
static_assert(ObsLayout(ObsLayout::Dims{.kind = ObservationKind::Local}).size() == 227);

}  // namespace swarmrl::env
