// The rules of the include graph (docs/design.md, "Layout"), as functions a
// test can call on the real tree or on made-up include lines.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace swarmrl::architecture {

struct Violation {
  std::string file;  // relative to the repository root
  int line = 0;
  std::string what;
};

// Every .h/.cpp of the project (relative paths), build trees and runs excluded.
std::vector<std::string> project_sources(const std::filesystem::path& root);

// One `#include "target"` of `file`: path-qualified, pointing down the arrows,
// no other folder's internal/ header.
std::vector<Violation> check_include(const std::string& file, int line, const std::string& target,
                                     const std::filesystem::path& root);
// One `#include <target>`: DDS vendor headers only inside their backend.
std::vector<Violation> check_system_include(const std::string& file, int line, const std::string& target);

// Both checks over every include line of `files`.
std::vector<Violation> check_tree(const std::filesystem::path& root, const std::vector<std::string>& files);

}  // namespace swarmrl::architecture
