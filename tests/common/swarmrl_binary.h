// Running the real `swarmrl` binary from tests: its exit code and its
// combined stdout + stderr, and reading back the files it wrote.
#pragma once

#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace swarmrl::testing {

struct CommandResult {
  int exit_code;
  std::string output;
};

// `swarmrl ARGS 2>&1` through the shell; exit_code -1 if it did not exit normally.
inline CommandResult run_swarmrl(const std::string& args) {
  const std::string command = std::string(SWARMRL_BINARY_DIR) + "/bin/swarmrl " + args + " 2>&1";
  FILE* pipe = popen(command.c_str(), "r");
  if (pipe == nullptr) return {-1, ""};
  std::string output;
  std::array<char, 4096> buffer{};
  while (fgets(buffer.data(), buffer.size(), pipe) != nullptr) output += buffer.data();
  const int status = pclose(pipe);
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, output};
}

inline std::string slurp(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

}  // namespace swarmrl::testing
