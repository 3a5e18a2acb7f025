// What `swarmrl monitor --mission NAME` draws: the newest mission state of a
// fielded mission (docs/missions.md "Watching") as text, a header, the grid
// and one line per UAV. Pure state + text rendering; the command feeds it.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "env/field_state.h"
#include "runtime/transport/messages.h"

namespace swarmrl::process {

class MissionView {
 public:
  // The characters of a cell. Visited cells are a lighter mark than
  // obstacles so that the obstacles stand out on a covered field.
  static constexpr char kObstacle = '#';
  static constexpr char kUnvisited = '.';
  static constexpr char kVisited = ':';
  static constexpr char kDownUav = 'x';  // lost or inactive (crashed, failed)

  explicit MissionView(std::string mission) : mission_(std::move(mission)) {}

  // Keeps `state` if it is of this mission and its sizes agree, else counts
  // it as ignored and keeps the previous one.
  void on_state(const transport::MissionState& state);

  bool has_state() const { return has_state_; }
  std::uint64_t ignored() const { return ignored_; }
  // Free cells visited, and free cells, of the newest state.
  int visited_cells() const;
  int free_cells() const;
  std::string render() const;

 private:
  std::string mission_;
  bool has_state_ = false;
  std::uint64_t ignored_ = 0;
  // The newest state: its field (get_field) and what the field does not hold.
  env::FieldState field_;
  int episode_ = 0;
  int width_ = 0;
  int height_ = 0;
  transport::MissionPhase phase_ = transport::MissionPhase::flying;
  std::vector<std::uint8_t> lost_;
};

}  // namespace swarmrl::process
