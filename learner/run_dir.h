// The files of one training run, runs/NAME/ (DESIGN.md): the resolved
// config, progress.csv and result.jsonl (one row per iteration, RLlib-style
// column names) and checkpoints/ (best.ckpt, latest.ckpt, the last few by
// iteration).
#pragma once

#include <cstdint>
#include <fstream>
#include <string>
#include <utility>
#include <vector>

#include "swarmrl.pb.h"

namespace swarmrl::learner {

// One row of training metrics: ordered (column, value) pairs. A producer
// adds columns by calling set(); the first row written fixes the CSV header.
class MetricsRow {
 public:
  void set(const std::string& column, double value);
  const std::vector<std::pair<std::string, double>>& columns() const { return columns_; }
  double get(const std::string& column, double missing = 0.0) const;

 private:
  std::vector<std::pair<std::string, double>> columns_;
};

class RunDirectory {
 public:
  // Creates `path` and path/checkpoints. Without `resume`, refuses a
  // directory that already holds a run (progress.csv or checkpoints).
  RunDirectory(std::string path, bool resume);

  const std::string& path() const { return path_; }
  std::string checkpoint_dir() const { return path_ + "/checkpoints"; }
  std::string latest_checkpoint() const { return checkpoint_dir() + "/latest.ckpt"; }
  std::string best_checkpoint() const { return checkpoint_dir() + "/best.ckpt"; }

  void write_config(const pb::Config& resolved);
  // Appends to progress.csv (header from the first row's columns when the
  // file is new) and result.jsonl.
  void append_metrics(const MetricsRow& row);

  // latest.ckpt always; iteration_NNNNNN.ckpt every `every` iterations
  // (keeping the newest `keep`); best.ckpt when `is_best`.
  void save_checkpoint(const pb::Checkpoint& checkpoint, int iteration, bool is_best, int every, int keep);

 private:
  std::string path_;
  std::vector<std::string> csv_columns_;
};

}  // namespace swarmrl::learner
