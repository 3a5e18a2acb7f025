// bench/seeds.sh on a tiny config: it trains every seed, evaluates each
// seed's best and latest checkpoint sampled and greedy beside the planner,
// summarises them, checks the targets, resumes without redoing work, and
// refuses bad arguments with a message.
#include <gtest/gtest.h>

#include "tests/common/swarmrl_binary.h"

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

namespace {

namespace fs = std::filesystem;
using swarmrl::testing::slurp;

class SeedsScript : public ::testing::Test {
 protected:
  void SetUp() override {
    // Two iterations of a tiny network on a small grid: seconds per seed.
    std::ofstream(config_) << "env { width: 5 height: 5 num_uavs: 2 num_obstacles: 1 }\n"
                              "model { hidden_sizes: [8] }\n"
                              "ppo { train_batch_size: 200 minibatch_size: 100 num_epochs: 1 }\n"
                              "trainer { iterations: 2 eval_episodes: 1 }\n"
                              "actor { num_envs: 2 fragment_length: 50 num_actors: 1 }\n";
  }
  swarmrl::testing::CommandResult seeds(const std::string& args) const {
    return swarmrl::testing::run_shell("SWARMRL=" + std::string(SWARMRL_BINARY_DIR) +
                                       "/bin/swarmrl bash " + std::string(SWARMRL_SOURCE_DIR) +
                                       "/bench/seeds.sh " + args + " 2>&1");
  }
  std::string common() const {
    return config_ + " 2 --local --episodes 3 --eval-seed 77 --out " + out_.string();
  }
  swarmrl::testing::ScratchDir scratch_{"seeds"};
  const std::string config_ = scratch_.file("tiny.pbtxt");
  const fs::path out_ = fs::path(scratch_.file("out"));
};

// Table rows of one seed: "| S | local | best_sampled | ...".
int rows_of_seed(const std::string& summary, int seed) {
  std::istringstream in(summary);
  std::string line;
  int n = 0;
  while (std::getline(in, line)) n += line.rfind("| " + std::to_string(seed) + " | local | ", 0) == 0;
  return n;
}

TEST_F(SeedsScript, TrainsEvaluatesSummarisesAndResumes) {
  const auto r = seeds(common() + " --first-seed 3 --targets unmasked");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const std::string summary = slurp(out_ / "summary.md");
  EXPECT_EQ(rows_of_seed(summary, 3), 4) << summary;  // best/latest x sampled/greedy
  EXPECT_EQ(rows_of_seed(summary, 4), 4) << summary;
  EXPECT_EQ(rows_of_seed(summary, 0), 0) << summary;
  EXPECT_NE(summary.find("| | | baseline-wind |"), std::string::npos) << summary;
  for (const char* stat : {"| min | | 8 evaluations |", "| median |", "| max |"})
    EXPECT_NE(summary.find(stat), std::string::npos) << stat << "\n" << summary;
  EXPECT_NE(summary.find("targets: "), std::string::npos) << summary;
  EXPECT_NE(summary.find("of 3 hold on all 2 seeds (8 evaluations)"), std::string::npos) << summary;

  // Each evaluation is the one `swarmrl eval` writes for that checkpoint.
  const fs::path run = out_ / "seed_3/run";
  const auto e = swarmrl::testing::run_swarmrl(
      "eval --config " + (run / "config.pbtxt").string() + " --policy checkpoint:" +
      (run / "checkpoints/latest.ckpt").string() + " --episodes 3 --seed 77 --deterministic --out " +
      scratch_.file("direct"));
  ASSERT_EQ(e.exit_code, 0) << e.output;
  EXPECT_EQ(slurp(out_ / "seed_3/eval_latest_greedy/report.json"),
            slurp(fs::path(scratch_.file("direct")) / "report.json"));
  // Seeds 3 and 4 (--first-seed 3), each its own trainer.seed.
  for (int s : {3, 4}) {
    const std::string resolved =
        slurp(out_ / ("seed_" + std::to_string(s)) / "run/config.pbtxt");
    EXPECT_NE(resolved.find("seed: " + std::to_string(s) + "\n"), std::string::npos) << resolved;
  }

  // Again: nothing is trained or evaluated twice; a removed evaluation is redone.
  const auto trained_at = fs::last_write_time(out_ / "seed_4/run/progress.csv");
  fs::remove_all(out_ / "seed_4/eval_best_sampled");
  const auto again = seeds(common() + " --first-seed 3 --targets unmasked");
  ASSERT_EQ(again.exit_code, 0) << again.output;
  EXPECT_EQ(again.output.find(": training ("), std::string::npos) << again.output;
  EXPECT_EQ(fs::last_write_time(out_ / "seed_4/run/progress.csv"), trained_at);
  EXPECT_TRUE(fs::exists(out_ / "seed_4/eval_best_sampled/report.json"));
  EXPECT_EQ(slurp(out_ / "summary.md"), summary);
}

// An unfinished training (a checkpoint, no "trained" mark) goes on with --resume.
TEST_F(SeedsScript, AStoppedTrainingResumes) {
  ASSERT_EQ(seeds(config_ + " 1 --local --episodes 2 --out " + out_.string()).exit_code, 0);
  fs::remove(out_ / "seed_0/trained");
  fs::remove_all(out_ / "seed_0/eval_best_sampled");
  const auto r = seeds(config_ + " 1 --local --episodes 2 --out " + out_.string() +
                       " --iterations 3");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("seed 0: resuming its training"), std::string::npos) << r.output;
  std::ifstream csv(out_ / "seed_0/run/progress.csv");
  int lines = 0;
  for (std::string line; std::getline(csv, line);) ++lines;
  EXPECT_EQ(lines, 1 + 3);  // header, iterations 1-2, then 3 after the resume
}

TEST_F(SeedsScript, RefusesBadArgumentsWithAMessage) {
  struct Case {
    std::string args, message;
  };
  for (const Case& c : {Case{config_ + " 0 --local", "N='0': expected a whole number >= 1"},
                        Case{config_ + " two", "N='two'"},
                        Case{"/nonexistent.pbtxt 2", "config '/nonexistent.pbtxt' is not a file"},
                        Case{config_ + " 2 --actors x", "--actors 'x': expected a whole number"},
                        Case{config_ + " 2 --targets fast", "--targets 'fast': expected"},
                        Case{config_ + " 2 --frobnicate", "unknown option '--frobnicate'"}}) {
    const auto r = seeds(c.args + " --out " + out_.string());
    EXPECT_EQ(r.exit_code, 2) << c.args << "\n" << r.output;
    EXPECT_NE(r.output.find(c.message), std::string::npos) << c.args << "\n" << r.output;
  }
  EXPECT_FALSE(fs::exists(out_ / "seed_0")) << "a refused call trained something";
}

}  // namespace
