// configs/quickstart.pbtxt itself, trained by the real binary (`swarmrl
// train --local`) for 60 iterations (about 1 M agent-steps, under a minute on
// an idle 2-core machine): the training episodes' full-coverage rate must
// average 85% over the last 10 iterations (measured: 100%). A broken mask,
// reward, loss or config shows here: the same config without the mask
// averages 47% there (39% to 64%).
#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>
#include <numeric>
#include <string>
#include <vector>

#include "tests/common/progress_csv.h"
#include "tests/common/swarmrl_binary.h"

namespace {
namespace fs = std::filesystem;

TEST(QuickstartLearns, FullCoverageAfterSixtyIterations) {
  const fs::path root =
      fs::temp_directory_path() / ("swarmrl_quickstart_" + std::to_string(::getpid()));
  fs::remove_all(root);
  const auto r = swarmrl::testing::run_swarmrl(
      "train --local --config " + std::string(SWARMRL_SOURCE_DIR) +
      "/configs/quickstart.pbtxt --run q --runs-dir " + root.string() +
      " --iterations 60 --set trainer.time_budget_s=0"
      " --set trainer.eval_episodes=10 --seed 1");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto csv = swarmrl::testing::read_progress((root / "q" / "progress.csv").string());
  ASSERT_GE(csv.column("full_coverage_rate"), 0);
  std::vector<double> coverage;
  for (std::size_t i = 0; i < csv.rows.size(); ++i) coverage.push_back(csv.at(i, "full_coverage_rate"));
  ASSERT_EQ(coverage.size(), 60u);
  const double late = std::accumulate(coverage.end() - 10, coverage.end(), 0.0) / 10;
  EXPECT_GE(late, 0.85) << "full-coverage rate over the last 10 iterations: " << late;
  EXPECT_LT(coverage.front(), 0.2);  // it had to learn it
  fs::remove_all(root);
}

}  // namespace
