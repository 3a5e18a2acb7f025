// configs/quickstart.pbtxt itself, trained by the real binary (`swarmrl
// train --local`) for 60 iterations (about 1 M agent-steps, under a minute on
// an idle 2-core machine): the training episodes' full-coverage rate,
// averaged over 10 consecutive iterations, must reach 85% somewhere in the
// run. Measured with seeds 0, 1, 2 on the 64 x 64 quickstart of 2026-12-21:
// best 0.910, 0.979, 0.982. The same config without the mask stays at
// 0.0-0.2% there (seeds 1, 2), so a broken mask, reward, loss or config
// shows. The best window, not the last: with the quickstart's rewards the
// rate can dip after it first reaches 95% (the last ten iterations averaged
// 0.72-0.97 with the 128 x 128 quickstart, 0.91-0.98 now) before the
// 10-minute run settles at 100% (docs/results.md, "The rewards of the
// quickstart").
#include <gtest/gtest.h>

#include <unistd.h>

#include <algorithm>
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
  double best = 0;
  for (auto window = coverage.begin(); window + 10 <= coverage.end(); ++window)
    best = std::max(best, std::accumulate(window, window + 10, 0.0) / 10);
  EXPECT_GE(best, 0.85) << "best full-coverage rate over 10 consecutive iterations: " << best;
  EXPECT_LT(coverage.front(), 0.2);  // it had to learn it
  fs::remove_all(root);
}

}  // namespace
