// Files for tests: a fresh directory per test, removed afterwards, and whole
// files read or written as bytes.
#pragma once

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace swarmrl::testing {

// The whole content of a file; empty if it cannot be read.
inline std::string slurp(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

// Replaces the content of a file with `bytes`.
inline void spit(const std::filesystem::path& path, const std::string& bytes) {
  std::ofstream(path, std::ios::binary | std::ios::trunc) << bytes;
}

// <tmp>/swarmrl_<prefix>_<pid>_<test name>, empty when made, removed with the
// object (kept for a look if the test failed and `keep_on_failure`): tests of
// one binary run in parallel under ctest without sharing one.
class ScratchDir {
 public:
  explicit ScratchDir(const std::string& prefix, bool keep_on_failure = false)
      : keep_on_failure_(keep_on_failure),
        path_(std::filesystem::temp_directory_path() /
              ("swarmrl_" + prefix + "_" + std::to_string(::getpid()) + "_" +
               ::testing::UnitTest::GetInstance()->current_test_info()->name())) {
    std::filesystem::remove_all(path_);
    std::filesystem::create_directories(path_);
  }
  ~ScratchDir() {
    if (keep_on_failure_ && ::testing::Test::HasFailure()) return;
    std::error_code ignored;
    std::filesystem::remove_all(path_, ignored);
  }
  ScratchDir(const ScratchDir&) = delete;
  ScratchDir& operator=(const ScratchDir&) = delete;

  const std::filesystem::path& path() const { return path_; }
  std::string file(const std::string& name) const { return (path_ / name).string(); }

 private:
  bool keep_on_failure_;
  std::filesystem::path path_;
};

}  // namespace swarmrl::testing
