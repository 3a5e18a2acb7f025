// Runs a system-test script and reads what it leaves behind (shared by the
// tests in tests/system).
#pragma once

#include <map>
#include <string>
#include <vector>

#include "tests/common/swarmrl_binary.h"

namespace swarmrl::system_test {

using ScriptResult = testing::CommandResult;

// Runs `bash tests/system/<script> <args>` from the source tree.
ScriptResult run_script(const std::string& script, const std::string& args = "");

// True when this process may create network namespaces and containers.
bool is_root();

// A fresh, empty directory for one test's outputs under the build tree.
std::string fresh_output_dir(const std::string& name);

// A progress.csv: one map (column -> value) per data row; empty if unreadable.
using CsvRow = std::map<std::string, std::string>;
std::vector<CsvRow> read_csv(const std::string& path);

// The whole text of a file; empty if unreadable.
std::string read_text(const std::string& path);

}  // namespace swarmrl::system_test
