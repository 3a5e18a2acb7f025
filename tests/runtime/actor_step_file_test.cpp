#include "runtime/training/actor_step_file.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

namespace swarmrl::process {
namespace {

namespace fs = std::filesystem;

std::string read_all(const fs::path& p) {
  std::ifstream in(p);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

TEST(ActorStepFile, EachWriteLeavesTheWholeLatestCount) {
  const fs::path dir = fs::temp_directory_path() / ("step_file_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  ActorStepFile file(dir.string(), 3, 0x1234);
  const fs::path path = dir / "actor-3-0000000000001234.steps";
  EXPECT_EQ(read_all(path), "0000000000001234 3 0 0 0\n");
  file.write({.sampled = 300, .published = 200, .abandoned = 100});
  EXPECT_EQ(read_all(path), "0000000000001234 3 300 200 100\n");
  EXPECT_EQ(std::distance(fs::directory_iterator(dir), fs::directory_iterator{}), 1);
  fs::remove_all(dir);
}

TEST(ActorStepFile, RefusesADirectoryItCannotWrite) {
  EXPECT_THROW(ActorStepFile("/nonexistent/steps", 0, 1), std::invalid_argument);
  ActorStepFile nowhere("", 0, 1);  // no directory asked for: writes nothing
  nowhere.write({.sampled = 1, .published = 1});
}

}  // namespace
}  // namespace swarmrl::process
