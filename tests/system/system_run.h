// Runs a system-test script and reads what it leaves behind (shared by the
// tests in tests/system).
#pragma once

#include <string>

namespace swarmrl::system_test {

struct ScriptResult {
  int exit_code;       // -1 when the script did not exit normally
  std::string output;  // stdout and stderr together
};

// Runs `bash tests/system/<script> <args>` from the source tree.
ScriptResult run_script(const std::string& script, const std::string& args = "");

// True when this process may create network namespaces and containers.
bool is_root();

}  // namespace swarmrl::system_test
