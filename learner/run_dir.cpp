#include "learner/run_dir.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "idl/config_io.h"
#include "learner/append_file.h"
#include "learner/checkpoint.h"
#include "learner/tensorboard_writer.h"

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

std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

// A file already holding `text` is left as it is: a resumed learner then
// needs no space for its config (a full disk, docs/design.md "Run files").
void write_text_atomically(const std::string& path, const std::string& text) {
  if (fs::exists(path) && slurp(path) == text) return;
  std::string error;
  if (!replace_whole(path, text, error)) throw std::runtime_error(error);
}

// The training_iteration of one progress.csv row (column `column`) or
// result.jsonl line; -1 if it has none.
std::int64_t csv_iteration(const std::string& line, std::size_t column) {
  std::size_t start = 0;
  for (std::size_t k = 0; k < column; ++k) {
    start = line.find(',', start);
    if (start == std::string::npos) return -1;
    ++start;
  }
  return std::strtoll(line.c_str() + start, nullptr, 10);
}
std::int64_t jsonl_iteration(const std::string& line) {
  const std::string key = "\"training_iteration\":";
  const auto at = line.find(key);
  return at == std::string::npos ? -1 : std::strtoll(line.c_str() + at + key.size(), nullptr, 10);
}

// `text` without the lines (after `keep_first` of them) whose iteration is
// above `last`; a last line without its newline (cut mid-write) goes too.
template <class IterationOf>
std::string lines_up_to(const std::string& text, std::int64_t last, int keep_first,
                        IterationOf iteration_of) {
  std::string kept;
  std::size_t at = 0;
  for (int n = 0; at < text.size(); ++n) {
    const auto end = text.find('\n', at);
    if (end == std::string::npos) break;
    const std::string line = text.substr(at, end - at);
    if (n < keep_first || iteration_of(line) <= last) kept += line + "\n";
    at = end + 1;
  }
  return kept;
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

std::size_t RunDirectory::append_metrics(const MetricsRow& row) {
  std::vector<std::pair<std::string, double>> columns;
  row.visit([&columns](const char* name, double value) { columns.emplace_back(name, value); });
  const auto value_of = [&columns](const std::string& name) {
    for (const auto& [n, v] : columns) {
      if (n == name) return v;
    }
    return std::nan("");  // a column of the header this row does not have
  };
  PendingRow p;
  std::string& csv = p.parts[0];
  if (csv_columns_.empty()) {
    for (const auto& [name, v] : columns) csv_columns_.push_back(name);
    for (std::size_t i = 0; i < csv_columns_.size(); ++i) {
      if (i) csv += ',';
      csv += csv_columns_[i];
    }
    csv += "\n";
  }
  for (std::size_t i = 0; i < csv_columns_.size(); ++i) {
    if (i) csv += ',';
    csv += number(value_of(csv_columns_[i]));
  }
  csv += "\n";

  std::string& jsonl = p.parts[1];
  jsonl.push_back('{');  // (not `= "{"`: g++ 12 warns of a false -Wrestrict there)
  bool first = true;
  for (const auto& [name, v] : columns) {
    jsonl += first ? "\"" : ",\"";
    jsonl += name;
    jsonl += "\":";
    jsonl += json_number(v);
    first = false;
  }
  jsonl += "}\n";

  if (events_path_.empty()) {  // this session's file, begun with its first row
    events_path_ = events_file_name(path_);
    p.parts[2] = file_version_record();
  }
  const double wall_time =
      std::chrono::duration<double>(std::chrono::system_clock::now().time_since_epoch()).count();
  p.parts[2] += scalars_record(row.training.training_iteration, wall_time, columns);
  pending_.push_back(std::move(p));
  return flush_pending();
}

std::size_t RunDirectory::flush_pending() {
  const std::array<std::string, 3> paths = {path_ + "/progress.csv", path_ + "/result.jsonl",
                                            events_path_};
  while (!pending_.empty()) {
    PendingRow& p = pending_.front();
    for (; p.written < 3; ++p.written) {
      if (!append_whole(paths[p.written], p.parts[p.written], write_error_)) return pending_.size();
    }
    pending_.pop_front();
  }
  write_error_.clear();
  return 0;
}

void RunDirectory::trim_after(std::int64_t iteration) {
  std::string error;
  // What is dropped is the end of the file (rows and records in order): cut
  // it off, which needs no free space; otherwise rewrite the file.
  const auto rewrite = [&](const std::string& path, const std::string& kept,
                           const std::string& text) {
    if (kept.size() == text.size()) return;
    if (text.compare(0, kept.size(), kept) == 0) {
      std::error_code ec;
      fs::resize_file(path, kept.size(), ec);
      if (ec) throw std::runtime_error("--resume: cannot cut '" + path + "': " + ec.message());
    } else if (!replace_whole(path, kept, error)) {
      throw std::runtime_error("--resume: " + error);
    }
  };
  const std::string csv_path = path_ + "/progress.csv";
  if (fs::exists(csv_path)) {
    std::size_t column = 0;
    while (column < csv_columns_.size() && csv_columns_[column] != "training_iteration") ++column;
    const std::string text = slurp(csv_path);
    rewrite(csv_path,
            lines_up_to(text, iteration, 1,
                        [column](const std::string& l) { return csv_iteration(l, column); }),
            text);
  }
  const std::string jsonl_path = path_ + "/result.jsonl";
  if (fs::exists(jsonl_path)) {
    const std::string text = slurp(jsonl_path);
    rewrite(jsonl_path, lines_up_to(text, iteration, 0, jsonl_iteration), text);
  }
  for (const auto& entry : fs::directory_iterator(path_)) {
    const std::string name = entry.path().filename().string();
    const bool temporary = name.size() > 4 && name.substr(name.size() - 4) == ".tmp";
    if (name.rfind("events.out.tfevents.", 0) != 0 || temporary) continue;
    const std::string text = slurp(entry.path().string());
    rewrite(entry.path().string(), events_up_to(text, iteration), text);
  }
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
