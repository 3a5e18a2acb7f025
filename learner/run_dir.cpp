#include "learner/run_dir.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <sstream>
#include <stdexcept>

#include "idl/config_io.h"
#include "learner/checkpoint.h"

namespace swarmrl::learner {
namespace fs = std::filesystem;
namespace {

std::string number(double v) {
  if (!std::isfinite(v)) return std::isnan(v) ? "NaN" : (v > 0 ? "Infinity" : "-Infinity");
  char buf[40];
  if (v == std::floor(v) && std::abs(v) < 1e15) {
    std::snprintf(buf, sizeof buf, "%.0f", v);
  } else {
    std::snprintf(buf, sizeof buf, "%.9g", v);
  }
  return buf;
}

// JSON has no NaN/Infinity: write null.
std::string json_number(double v) { return std::isfinite(v) ? number(v) : "null"; }

void write_text_atomically(const std::string& path, const std::string& text) {
  const std::string tmp = path + ".tmp";
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) throw std::runtime_error("cannot write '" + tmp + "'");
    out << text;
    if (!out.flush()) throw std::runtime_error("cannot write '" + tmp + "'");
  }
  fs::rename(tmp, path);
}

}  // namespace

RunDirectory::RunDirectory(std::string path, bool resume) : path_(std::move(path)) {
  std::error_code ec;
  if (!resume &&
      (fs::exists(path_ + "/progress.csv") || fs::exists(path_ + "/checkpoints/latest.ckpt"))) {
    throw std::runtime_error(
        "run directory '" + path_ +
        "' already holds a run; pass --resume to continue it or --run NAME for a new one");
  }
  if (resume && !fs::exists(latest_checkpoint())) {
    throw std::runtime_error("--resume: '" + latest_checkpoint() +
                             "' does not exist; nothing to resume");
  }
  fs::create_directories(checkpoint_dir(), ec);
  if (ec) throw std::runtime_error("cannot create run directory '" + path_ + "': " + ec.message());
  // Resuming: keep the existing header so rows stay aligned.
  std::ifstream csv(path_ + "/progress.csv");
  std::string header;
  if (csv && std::getline(csv, header) && !header.empty()) {
    std::stringstream items(header);
    std::string item;
    while (std::getline(items, item, ',')) csv_columns_.push_back(item);
  }
}

std::string RunDirectory::prepare(const std::string& path, bool resume,
                                  const pb::Config& resolved) {
  RunDirectory dir(path, resume);
  dir.write_config(resolved);
  return path + "/config.pbtxt";
}

void RunDirectory::write_config(const pb::Config& resolved) {
  write_text_atomically(path_ + "/config.pbtxt", config::to_text(resolved));
}

void RunDirectory::write_resources(const std::string& json) {
  write_text_atomically(path_ + "/resources.json", json);
}

void RunDirectory::append_metrics(const MetricsRow& row) {
  std::vector<std::pair<std::string, double>> columns;
  row.visit([&columns](const char* name, double value) { columns.emplace_back(name, value); });
  const auto value_of = [&columns](const std::string& name) {
    for (const auto& [n, v] : columns) {
      if (n == name) return v;
    }
    return std::nan("");  // a column of the header this row does not have
  };
  const std::string csv_path = path_ + "/progress.csv";
  std::ofstream csv(csv_path, std::ios::app);
  if (!csv) throw std::runtime_error("cannot append to '" + csv_path + "'");
  if (csv_columns_.empty()) {
    for (const auto& [name, v] : columns) csv_columns_.push_back(name);
    for (std::size_t i = 0; i < csv_columns_.size(); ++i) csv << (i ? "," : "") << csv_columns_[i];
    csv << "\n";
  }
  for (std::size_t i = 0; i < csv_columns_.size(); ++i)
    csv << (i ? "," : "") << number(value_of(csv_columns_[i]));
  csv << "\n";

  const std::string jsonl_path = path_ + "/result.jsonl";
  std::ofstream jsonl(jsonl_path, std::ios::app);
  if (!jsonl) throw std::runtime_error("cannot append to '" + jsonl_path + "'");
  jsonl << "{";
  bool first = true;
  for (const auto& [name, v] : columns) {
    jsonl << (first ? "" : ",") << "\"" << name << "\":" << json_number(v);
    first = false;
  }
  jsonl << "}\n";

  if (!events_) events_ = std::make_unique<TensorBoardWriter>(path_);
  const double wall_time =
      std::chrono::duration<double>(std::chrono::system_clock::now().time_since_epoch()).count();
  events_->write_scalars(row.training.training_iteration, wall_time, columns);
}

void RunDirectory::save_checkpoint(const pb::Checkpoint& checkpoint, int iteration, bool is_best,
                                   int every, int keep) {
  write_checkpoint(latest_checkpoint(), checkpoint);
  if (is_best) write_checkpoint(best_checkpoint(), checkpoint);
  if (every > 0 && iteration % every == 0) {
    char name[64];
    std::snprintf(name, sizeof name, "/iteration_%06d.ckpt", iteration);
    write_checkpoint(checkpoint_dir() + name, checkpoint);
    std::vector<std::string> numbered;
    for (const auto& entry : fs::directory_iterator(checkpoint_dir())) {
      const std::string file = entry.path().filename().string();
      if (file.rfind("iteration_", 0) == 0 && entry.path().extension() == ".ckpt") {
        numbered.push_back(entry.path().string());
      }
    }
    std::sort(numbered.begin(), numbered.end());
    const std::size_t k = static_cast<std::size_t>(std::max(keep, 1));
    for (std::size_t i = 0; i + k < numbered.size(); ++i) fs::remove(numbered[i]);
  }
}

}  // namespace swarmrl::learner
