#include "system_run.h"

#include <array>
#include <cstdio>
#include <sys/wait.h>
#include <unistd.h>

namespace swarmrl::system_test {

ScriptResult run_script(const std::string& script, const std::string& args) {
  const std::string command = "bash " + std::string(SWARMRL_SOURCE_DIR) + "/tests/system/" + script + " " +
                              args + " 2>&1 </dev/null";
  FILE* pipe = popen(command.c_str(), "r");
  if (pipe == nullptr) return {-1, "popen failed"};
  std::string output;
  std::array<char, 4096> buffer{};
  while (fgets(buffer.data(), buffer.size(), pipe) != nullptr) output += buffer.data();
  const int status = pclose(pipe);
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, output};
}

bool is_root() { return geteuid() == 0; }

}  // namespace swarmrl::system_test
