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
#include <sstream>
#include <string>
#include <vector>

#include "swarmrl_binary.h"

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
  std::istringstream csv(swarmrl::testing::slurp(root / "q" / "progress.csv"));
  std::string line;
  std::getline(csv, line);
  int column = -1;
  {
    std::istringstream header(line);
    std::string name;
    for (int i = 0; std::getline(header, name, ','); ++i) {
      if (name == "full_coverage_rate") column = i;
    }
  }
  ASSERT_GE(column, 0) << line;
  std::vector<double> coverage;
  while (std::getline(csv, line)) {
    std::istringstream row(line);
    std::string cell;
    for (int i = 0; std::getline(row, cell, ','); ++i) {
      if (i == column) coverage.push_back(std::stod(cell));
    }
  }
  ASSERT_EQ(coverage.size(), 60u);
  const double late = std::accumulate(coverage.end() - 10, coverage.end(), 0.0) / 10;
  EXPECT_GE(late, 0.85) << "full-coverage rate over the last 10 iterations: " << late;
  EXPECT_LT(coverage.front(), 0.2);  // it had to learn it
  fs::remove_all(root);
}

}  // namespace
