// The dependency arrows of docs/design.md, read off the include lines of every
// source file: app -> runtime -> actor -> learner -> env -> idl, includes
// path-qualified from the repository root, internal/ headers private to their
// folder, DDS vendor headers only inside their backend. A wrong include fails
// here, whatever the CMake targets happen to allow.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <string>
#include <vector>

#include "tests/architecture/include_graph.h"

namespace swarmrl::architecture {
namespace {

const std::filesystem::path kRoot = SWARMRL_SOURCE_DIR;

std::string describe(const std::vector<Violation>& violations) {
  std::string out;
  for (const auto& v : violations)
    out += v.file + ":" + std::to_string(v.line) + ": " + v.what + "\n";
  return out;
}

TEST(ArchitectureTest, TheTreeFollowsTheRules) {
  const auto files = project_sources(kRoot);
  ASSERT_GT(files.size(), 100u) << "the scan found too few source files under " << kRoot;
  const auto violations = check_tree(kRoot, files);
  EXPECT_TRUE(violations.empty()) << describe(violations);
}

// The checker itself, on made-up include lines: each rule can fail.
TEST(ArchitectureTest, AnUpwardArrowIsAViolation) {
  const auto v = check_include("env/coverage_env.cpp", 3, "learner/mlp.h", kRoot);
  ASSERT_EQ(v.size(), 1u);
  EXPECT_NE(v[0].what.find("env may not include learner"), std::string::npos) << v[0].what;
  struct Arrow {
    const char* file;
    const char* include;
    bool allowed;
  };
  const Arrow arrows[] = {
      {"learner/mlp.cpp", "env/scenario.h", true},
      {"runtime/training/learner_process.cpp", "app/command.h", false},
      {"actor/rollout_worker.cpp", "runtime/transport/transport.h", false},
      {"app/commands/train_command.cpp", "runtime/process/supervisor.h", true},
      // The runtime's own folders, one way: lifecycle <- training <- missions <- monitor.
      {"runtime/process/supervisor.cpp", "runtime/training/fragment_codec.h", false},
      {"runtime/training/actor_process.cpp", "runtime/mission/mission_codec.h", false},
      {"runtime/mission/uav_process.cpp", "runtime/monitor/mission_view.h", false},
      {"runtime/mission/uav_process.cpp", "runtime/training/weights_subscription.h", true},
      {"runtime/monitor/mission_view.cpp", "runtime/mission/mission_codec.h", true},
      // The Python module sits above the command line, whose config options it reads.
      {"python/config.cpp", "app/config_options.h", true},
      {"env/env_batch.cpp", "python/bindings.h", false},
  };
  for (const Arrow& a : arrows) {
    EXPECT_EQ(check_include(a.file, 1, a.include, kRoot).empty(), a.allowed)
        << a.file << " -> " << a.include;
  }
}

TEST(ArchitectureTest, ABareIncludeIsAViolation) {
  const auto v = check_include("env/coverage_env.cpp", 7, "scenario.h", kRoot);
  ASSERT_EQ(v.size(), 1u);
  EXPECT_NE(v[0].what.find("path-qualified"), std::string::npos) << v[0].what;
}

TEST(ArchitectureTest, AnotherFoldersInternalHeaderIsAViolation) {
  EXPECT_FALSE(check_include("runtime/training/actor_process.cpp", 1,
                             "runtime/fastdds/internal/qos.h", kRoot)
                   .empty());
  EXPECT_FALSE(
      check_include("runtime/cyclonedds/qos.cpp", 1, "runtime/fastdds/internal/qos.h", kRoot)
          .empty());
  EXPECT_TRUE(
      check_include("runtime/fastdds/qos.cpp", 1, "runtime/fastdds/internal/qos.h", kRoot).empty());
  // A backend's own tests see its internals.
  EXPECT_TRUE(check_include("tests/runtime/fastdds/participant_qos_test.cpp", 1,
                            "runtime/fastdds/internal/qos.h", kRoot)
                  .empty());
}

TEST(ArchitectureTest, AVendorHeaderOutsideItsBackendIsAViolation) {
  EXPECT_FALSE(
      check_system_include("learner/trainer.cpp", 1, "fastdds/dds/domain/DomainParticipant.hpp")
          .empty());
  EXPECT_FALSE(
      check_system_include("runtime/training/learner_process.cpp", 1, "dds/dds.h").empty());
  EXPECT_FALSE(check_system_include("runtime/fastdds/qos.cpp", 1, "dds/dds.h").empty());
  EXPECT_TRUE(check_system_include("runtime/cyclonedds/qos.cpp", 1, "dds/dds.h").empty());
  EXPECT_TRUE(
      check_system_include("runtime/fastdds/qos.cpp", 1, "fastdds/dds/core/policy/QosPolicies.hpp")
          .empty());
}

}  // namespace
}  // namespace swarmrl::architecture
