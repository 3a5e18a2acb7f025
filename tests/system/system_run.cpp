#include "tests/system/system_run.h"

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "tests/common/swarmrl_binary.h"

namespace swarmrl::system_test {

ScriptResult run_script(const std::string& script, const std::string& args) {
  return testing::run_shell("bash " + std::string(SWARMRL_SOURCE_DIR) + "/tests/system/" + script +
                            " " + args + " 2>&1 </dev/null");
}

bool is_root() { return geteuid() == 0; }

std::string fresh_output_dir(const std::string& name) {
  const std::filesystem::path dir = std::filesystem::path(SWARMRL_BINARY_DIR) / "system-test-out" / name;
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir.string();
}

namespace {

std::vector<std::string> split_commas(const std::string& line) {
  std::vector<std::string> cells;
  std::stringstream in(line);
  std::string cell;
  while (std::getline(in, cell, ',')) cells.push_back(cell);
  return cells;
}

}  // namespace

std::vector<CsvRow> read_csv(const std::string& path) {
  std::ifstream in(path);
  std::string line;
  if (!std::getline(in, line)) return {};
  const auto header = split_commas(line);
  std::vector<CsvRow> rows;
  while (std::getline(in, line)) {
    const auto cells = split_commas(line);
    CsvRow row;
    for (std::size_t i = 0; i < header.size() && i < cells.size(); ++i) row[header[i]] = cells[i];
    rows.push_back(std::move(row));
  }
  return rows;
}

std::string read_text(const std::string& path) { return testing::slurp(path); }

}  // namespace swarmrl::system_test
