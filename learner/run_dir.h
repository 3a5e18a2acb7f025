// The files of one training run, runs/NAME/ (docs/design.md): the resolved
// config, its memory estimate (resources.json), progress.csv and
// result.jsonl (one row per iteration, RLlib-style column names), TensorBoard
// events (events.out.tfevents.*) and checkpoints/ (best.ckpt, latest.ckpt,
// the last few by iteration).
#pragma once

#include <array>
#include <cstdint>
#include <deque>
#include <string>
#include <utility>
#include <vector>

#include "idl/swarmrl.pb.h"
#include "learner/metrics_row.h"

namespace swarmrl::learner {

class RunDirectory {
 public:
  // Creates `path` and path/checkpoints. Without `resume`, refuses a
  // directory that already holds a run (progress.csv or checkpoints).
  RunDirectory(std::string path, bool resume);

  // What `swarmrl train` does before it starts the learner and actor
  // processes: the same checks as the constructor, then the resolved config
  // written to path/config.pbtxt, whose path it returns (every child reads it).
  static std::string prepare(const std::string& path, bool resume, const pb::Config& resolved);

  const std::string& path() const { return path_; }
  std::string checkpoint_dir() const { return path_ + "/checkpoints"; }
  std::string latest_checkpoint() const { return checkpoint_dir() + "/latest.ckpt"; }
  std::string best_checkpoint() const { return checkpoint_dir() + "/best.ckpt"; }

  void write_config(const pb::Config& resolved);
  // path/resources.json: the memory estimate of the run (learner/memory_estimate.h).
  void write_resources(const std::string& json);
  // Appends the row to progress.csv (header from the first row's columns
  // when the file is new; a resumed run keeps its header), result.jsonl
  // (every column of the row) and the session's TensorBoard events file
  // (every column a scalar at step training_iteration; a new file per
  // session), each whole or not at all. A row that cannot be written (a full
  // disk) waits in memory, in order, and goes first at the next call. Returns
  // how many rows still wait: 0 when every row so far is on disk.
  std::size_t append_metrics(const MetricsRow& row);
  // Why the last waiting row could not be written.
  const std::string& write_error() const { return write_error_; }
  // Tries the waiting rows again; returns how many still wait.
  std::size_t flush() { return flush_pending(); }
  // On resume from the checkpoint of iteration `iteration`: drops the rows
  // and events of later iterations, written by a learner that was killed
  // before it checkpointed them, so that none is doubled when they are
  // trained again.
  void trim_after(std::int64_t iteration);

  // latest.ckpt always; iteration_NNNNNN.ckpt every `every` iterations
  // (keeping the newest `keep`); best.ckpt when `is_best`.
  void save_checkpoint(const pb::Checkpoint& checkpoint, int iteration, bool is_best, int every,
                       int keep);

 private:
  // One row's three appends (csv, jsonl, events), and how many are on disk.
  struct PendingRow {
    std::array<std::string, 3> parts;
    int written = 0;
  };
  std::size_t flush_pending();

  std::string path_;
  std::vector<std::string> csv_columns_;
  std::string events_path_;  // this session's, named with its first row
  std::deque<PendingRow> pending_;
  std::string write_error_;
};

}  // namespace swarmrl::learner
