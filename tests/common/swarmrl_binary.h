// Running the real `swarmrl` binary (or any shell command) from tests: its
// exit code and its combined stdout + stderr.
#pragma once

#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <string>

#include "tests/common/files.h"

namespace swarmrl::testing {

struct CommandResult {
  int exit_code;       // -1 when the command did not exit normally
  std::string output;  // stdout and stderr together (when the command adds 2>&1)
};

// COMMAND through the shell, its stdout captured.
inline CommandResult run_shell(const std::string& command) {
  FILE* pipe = popen(command.c_str(), "r");
  if (pipe == nullptr) return {-1, "popen failed: " + command};
  std::string output;
  std::array<char, 4096> buffer{};
  while (fgets(buffer.data(), buffer.size(), pipe) != nullptr) output += buffer.data();
  const int status = pclose(pipe);
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, output};
}

// `swarmrl ARGS 2>&1`.
inline CommandResult run_swarmrl(const std::string& args) {
  return run_shell(std::string(SWARMRL_BINARY_DIR) + "/bin/swarmrl " + args + " 2>&1");
}

}  // namespace swarmrl::testing
