// What `swarmrl monitor` shows: the alive actors of a run (from
// actor_status, minus those whose liveliness was lost) and the learner's
// latest progress. Pure state + text rendering; the command feeds it.
#pragma once

#include <cstdint>
#include <map>
#include <optional>
#include <string>

#include "runtime/transport/messages.h"

namespace swarmrl::process {

class MonitorView {
 public:
  explicit MonitorView(std::string run) : run_(std::move(run)) {}

  void on_status(const transport::ActorStatus& status);
  void on_lost(std::int32_t actor_id);
  void on_progress(const transport::TrainingProgress& progress);

  int alive_actors() const { return static_cast<int>(actors_.size()); }
  const std::optional<transport::TrainingProgress>& progress() const { return progress_; }
  std::string render() const;

 private:
  std::string run_;
  std::map<std::int32_t, transport::ActorStatus> actors_;
  std::optional<transport::TrainingProgress> progress_;
};

}  // namespace swarmrl::process
