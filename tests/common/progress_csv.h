// A run's progress.csv read back as numbers: the header's column names and
// one row of values per iteration (tests of training commands and processes).
#pragma once

#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace swarmrl::testing {

// progress.csv as rows of column -> value.
struct ProgressCsv {
  std::vector<std::string> header;
  std::vector<std::vector<double>> rows;
  int column(const std::string& name) const {
    for (std::size_t i = 0; i < header.size(); ++i) {
      if (header[i] == name) return static_cast<int>(i);
    }
    return -1;
  }
  double at(std::size_t row, const std::string& name) const {
    const int c = column(name);
    return c < 0 || row >= rows.size() ? -1e300 : rows[row][static_cast<std::size_t>(c)];
  }
};

inline ProgressCsv read_progress(const std::string& path) {
  ProgressCsv csv;
  std::ifstream in(path);
  std::string line;
  bool first = true;
  while (std::getline(in, line)) {
    std::stringstream ss(line);
    std::string cell;
    std::vector<std::string> cells;
    while (std::getline(ss, cell, ',')) cells.push_back(cell);
    if (first) {
      csv.header = cells;
      first = false;
      continue;
    }
    std::vector<double> row;
    for (const auto& c : cells) row.push_back(std::strtod(c.c_str(), nullptr));
    csv.rows.push_back(row);
  }
  return csv;
}

}  // namespace swarmrl::testing
