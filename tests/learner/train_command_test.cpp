// `swarmrl train --local`, `--resume`, `report` and `eval --policy
// checkpoint:` through the real binary on a tiny mission.
#include <gtest/gtest.h>

#include "tests/common/progress_csv.h"
#include "tests/common/swarmrl_binary.h"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace {
namespace fs = std::filesystem;

using Result = swarmrl::testing::CommandResult;
Result run(const std::string& args) { return swarmrl::testing::run_swarmrl(args); }
using swarmrl::testing::slurp;
using swarmrl::testing::spit;

class TrainCommand : public ::testing::Test {
 protected:
  TrainCommand() {
    std::ofstream(config_) << "env { width: 4 height: 4 num_obstacles: 1 }\n"
                              "model { hidden_sizes: [16] }\n"
                              "ppo { train_batch_size: 200 minibatch_size: 50 num_epochs: 2 }\n"
                              "actor { num_envs: 2 fragment_length: 20 num_actors: 2 }\n"
                              "trainer { eval_episodes: 10 }\n";
  }
  std::string train(const std::string& extra) const {
    return "train --local --config " + config_.string() + " --runs-dir " + root_.string() + " " +
           extra;
  }
  swarmrl::testing::ScratchDir scratch_{"train"};
  const fs::path root_ = scratch_.path();
  const fs::path config_ = root_ / "tiny.pbtxt";
};

TEST_F(TrainCommand, WritesTheRunDirectoryAndResumes) {
  Result r = run(train("--run r --iterations 2"));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const fs::path dir = root_ / "r";
  for (const char* f : {"config.pbtxt", "progress.csv", "result.jsonl", "checkpoints/latest.ckpt",
                        "checkpoints/best.ckpt", "eval/report.json"}) {
    EXPECT_TRUE(fs::exists(dir / f)) << f;
  }
  const std::string csv = slurp(dir / "progress.csv");
  EXPECT_EQ(csv.rfind("training_iteration,timesteps_total,episode_reward_mean,episode_len_mean,"
                      "episodes_this_iter,full_coverage_rate,kl,entropy,kl_coeff,vf_loss,policy_"
                      "loss,steps_per_s",
                      0),
            0u)
      << csv;
  EXPECT_NE(slurp(dir / "config.pbtxt").find("width: 4"), std::string::npos);
  EXPECT_NE(r.output.find("iter 2/2"), std::string::npos) << r.output;  // piped: plain lines

  // Same run again without --resume: refused; with --resume: goes on to iteration 3.
  r = run(train("--run r --iterations 2"));
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.output.find("--resume"), std::string::npos) << r.output;
  r = run(train("--run r --iterations 3 --resume"));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("at iteration 2"), std::string::npos) << r.output;
  std::istringstream rows(slurp(dir / "progress.csv"));
  std::string line;
  int n = 0;
  while (std::getline(rows, line)) ++n;
  EXPECT_EQ(n, 4);  // header + 3 iterations

  // Evaluating the checkpoint.
  r = run("eval --config " + (dir / "config.pbtxt").string() +
          " --policy checkpoint:" + (dir / "checkpoints/best.ckpt").string() +
          " --deterministic --episodes 5 --out " + (root_ / "ev").string());
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_TRUE(fs::exists(root_ / "ev/report.json"));
}

TEST_F(TrainCommand, RefusesCorruptOrForeignCheckpoints) {
  ASSERT_EQ(run(train("--run r --iterations 1")).exit_code, 0);
  const fs::path latest = root_ / "r/checkpoints/latest.ckpt";
  const std::string good = slurp(latest);
  std::string bad = good;
  bad[bad.size() / 2] = static_cast<char>(bad[bad.size() / 2] ^ 1);
  spit(latest, bad);
  Result r = run(train("--run r --iterations 2 --resume"));
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.output.find("latest.ckpt"), std::string::npos) << r.output;
  spit(latest, good.substr(0, good.size() - 7));
  r = run(train("--run r --iterations 2 --resume"));
  EXPECT_EQ(r.exit_code, 1) << r.output;
  spit(latest, good);
  r = run(train("--run r --iterations 2 --resume --set env.width=5"));
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.output.find("another env/model config"), std::string::npos) << r.output;
  r = run("eval --policy checkpoint:" + (root_ / "nope.ckpt").string() + " --out " +
          (root_ / "ev").string());
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.output.find("nope.ckpt"), std::string::npos) << r.output;
}

TEST_F(TrainCommand, BadInputIsNamed) {
  Result r = run(train("--run r --set ppo.minibatch_size=0 --iterations 1"));
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.output.find("ppo.minibatch_size"), std::string::npos) << r.output;
  r = run(train("--run r --set ppo.nonsense=1"));
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.output.find("nonsense"), std::string::npos) << r.output;
  r = run(train("--run r --iterations 0"));
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.output.find("never stop"), std::string::npos) << r.output;
  r = run(train("--resume"));
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.output.find("--run NAME"), std::string::npos) << r.output;
}

// Issue 12: a train batch of 2e9 agent-steps once grew the learner to an
// out-of-memory kill; now `swarmrl train` refuses it before any process or
// run directory exists, with the estimate and the limit.
TEST_F(TrainCommand, RefusesWhatCannotFitInMemory) {
  for (const std::string mode : {"--local ", ""}) {
    const Result r =
        run("train " + mode + "--config " + config_.string() + " --runs-dir " + root_.string() +
            " --run huge --set ppo.train_batch_size=2000000000 --iterations 1");
    EXPECT_EQ(r.exit_code, 1) << mode << r.output;
    EXPECT_NE(r.output.find("of memory"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("available ("), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("ppo.train_batch_size"), std::string::npos) << r.output;
    EXPECT_FALSE(fs::exists(root_ / "huge")) << mode;
  }
}

TEST_F(TrainCommand, RunDirectoryHoldsTheMemoryEstimate) {
  ASSERT_EQ(run(train("--run r --iterations 1 --set trainer.eval_episodes=0")).exit_code, 0);
  const std::string json = slurp(root_ / "r" / "resources.json");
  // tiny.pbtxt: 200 agent-steps, rounds of 2 actors x 2 envs x 2 UAVs x 20 steps.
  EXPECT_NE(json.find("\"learner_batch_transitions\": 359"), std::string::npos) << json;
  EXPECT_NE(json.find("\"limit_bytes\": "), std::string::npos) << json;
}

// ppo.lr_schedule from the command line: each iteration's cur_lr is the
// schedule at the agent-steps trained before it, also after a resume.
TEST_F(TrainCommand, TheLearningRateFollowsItsSchedule) {
  const std::string common =
      "--run r --set trainer.eval_episodes=0 --set ppo.lr_schedule=0,0.01,600,0.001";
  Result r = run(train(common + " --iterations 2"));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  r = run(train(common + " --iterations 4 --resume"));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto csv = swarmrl::testing::read_progress((root_ / "r" / "progress.csv").string());
  ASSERT_GE(csv.column("cur_lr"), 0) << "no cur_lr column";
  ASSERT_EQ(csv.rows.size(), 4u);
  double steps_before = 0;
  for (std::size_t i = 0; i < csv.rows.size(); ++i) {
    const double expected =
        steps_before >= 600 ? 0.001 : 0.01 + (0.001 - 0.01) * steps_before / 600;
    EXPECT_NEAR(csv.at(i, "cur_lr"), expected, 1e-9)
        << "iteration " << i + 1 << " after " << steps_before << " agent-steps";
    steps_before = csv.at(i, "timesteps_total");
  }
  EXPECT_GT(steps_before, 600) << "the run should pass the schedule's last point";

  r = run(train("--run bad --set ppo.lr_schedule=0,0.01,100"));
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_NE(r.output.find("ppo.lr_schedule: expected pairs timestep, lr"), std::string::npos)
      << r.output;
}

TEST_F(TrainCommand, ReportDrawsTheFigures) {
  ASSERT_EQ(run(train("--run r --iterations 2")).exit_code, 0);
  const Result r = run("report --run " + (root_ / "r").string() + " --episodes 4");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  for (const char* f :
       {"report.md", "figures/fig3_learning_curve.png", "figures/fig4_visit_histogram.png",
        "figures/fig5_wind_load.png", "figures/fig2_mission_policy.png",
        "figures/fig2_mission_baseline.png", "figures/fig2_mission_baseline-wind.png",
        "figures/fig2_mission_baseline-replan.png", "figures/fig2_mission_policy-greedy.png",
        "eval/policy/report.json", "eval/policy-greedy/report.json",
        "eval/baseline-wind/report.json", "eval/baseline-replan/report.json"}) {
    EXPECT_TRUE(fs::exists(root_ / "r" / f)) << f;
    EXPECT_GT(fs::file_size(root_ / "r" / f), 100u) << f;
  }
  // The two policy columns are `swarmrl eval` of the checkpoint, sampled and greedy.
  for (const char* mode : {"policy", "policy-greedy"}) {
    const bool greedy = std::string(mode) == "policy-greedy";
    const fs::path out = root_ / (std::string("eval_") + mode);
    const Result e =
        run("eval --config " + (root_ / "r/config.pbtxt").string() +
            " --policy checkpoint:" + (root_ / "r/checkpoints/best.ckpt").string() +
            " --episodes 4 --seed 1000 --out " + out.string() + (greedy ? " --deterministic" : ""));
    ASSERT_EQ(e.exit_code, 0) << e.output;
    EXPECT_EQ(slurp(root_ / "r/eval" / mode / "report.json"), slurp(out / "report.json")) << mode;
  }
  const std::string md = slurp(root_ / "r/report.md");
  EXPECT_NE(md.find("| full-coverage rate |"), std::string::npos);
  // The dynamics' metrics are always there; a static run has no failures and no dynamic figures.
  EXPECT_NE(md.find("| failure rate | 0.000 | 0.000 | 0.000 | 0.000 | 0.000 |"), std::string::npos)
      << md;
  EXPECT_NE(md.find("| full-coverage rate after a failure | n/a | n/a | n/a | n/a | n/a |"),
            std::string::npos)
      << md;
  EXPECT_EQ(md.find("## Dynamics"), std::string::npos) << md;
  EXPECT_FALSE(fs::exists(root_ / "r/figures/condition_over_mission.png"));

  // The learning curve's data: agent-steps, return, coverage, crash rate and
  // the CROSS shares of bad and good UAVs of each iteration.
  const auto csv = swarmrl::testing::read_progress((root_ / "r/progress.csv").string());
  std::istringstream dat(slurp(root_ / "r/figures/learning_curve.dat"));
  int iterations_with_cross = 0;
  for (std::size_t i = 0; i < csv.rows.size(); ++i) {
    std::string steps, reward, coverage, crashes, cross_bad, cross_good;
    ASSERT_TRUE(dat >> steps >> reward >> coverage >> crashes >> cross_bad >> cross_good)
        << "row " << i;
    EXPECT_EQ(std::stod(steps), csv.at(i, "timesteps_total"));
    EXPECT_EQ(std::stod(crashes), csv.at(i, "crash_rate"));
    const double bad = csv.at(i, "cross_bad"), good = csv.at(i, "cross_good");
    if (std::isnan(bad)) {
      EXPECT_EQ(cross_bad, "NaN") << "row " << i;
      continue;
    }
    EXPECT_EQ(std::stod(cross_bad), bad);
    EXPECT_EQ(std::stod(cross_good), good);
    EXPECT_GE(bad, 0);
    EXPECT_LE(bad, 1);
    EXPECT_GE(good, 0);
    EXPECT_LE(good, 1);
    ++iterations_with_cross;
  }
  // Conditions span 0.1-1.0: most missions pair a good and a bad UAV.
  EXPECT_GT(iterations_with_cross, 0) << "no iteration counted a CROSS share";
}

// --timesteps N stops after the first iteration that brings the agent-steps
// trained on to N or more, whatever the iteration limit and the wall time.
TEST_F(TrainCommand, TimestepsBudgetStopsAtTheFirstIterationReachingIt) {
  const Result r = run(train("--run steps --iterations 50 --timesteps 500"));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto csv = swarmrl::testing::read_progress((root_ / "steps/progress.csv").string());
  ASSERT_GE(csv.rows.size(), 2u);
  ASSERT_LT(csv.rows.size(), 50u);
  const std::size_t last = csv.rows.size() - 1;
  EXPECT_GE(csv.at(last, "timesteps_total"), 500);
  EXPECT_LT(csv.at(last - 1, "timesteps_total"), 500);
  EXPECT_NE(slurp(root_ / "steps/config.pbtxt").find("timesteps_total: 500"), std::string::npos);
}

// A run recorded before progress.csv had crash_rate (and the CROSS shares
// after it) still gets its report: the curve has a gap there, not an error.
TEST_F(TrainCommand, ReportDrawsARunWithoutTheCrashRateColumn) {
  ASSERT_EQ(run(train("--run old --iterations 2")).exit_code, 0);
  const fs::path csv = root_ / "old/progress.csv";
  std::istringstream in(slurp(csv));
  std::string out, line;
  while (std::getline(in, line)) {
    for (int k = 0; k < 3; ++k) line = line.substr(0, line.rfind(','));  // the 3 newest columns
    out += line + "\n";
  }
  ASSERT_NE(out.find("cur_lr\n"), std::string::npos) << out;
  std::ofstream(csv) << out;
  const Result r = run("report --run " + (root_ / "old").string() + " --episodes 2");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_GT(fs::file_size(root_ / "old/figures/fig3_learning_curve.png"), 100u);
  EXPECT_NE(slurp(root_ / "old/figures/learning_curve.dat").find(" NaN\n"), std::string::npos);
}

// A report of latest.ckpt goes beside the best one's instead of over it; the
// first line says how best.ckpt was chosen.
TEST_F(TrainCommand, AReportOfAnotherCheckpointKeepsTheBestOnes) {
  ASSERT_EQ(run(train("--run r --iterations 3 --set trainer.best_by=FULL_COVERAGE_RATE"
                      " --set trainer.best_window_episodes=7"))
                .exit_code,
            0);
  const std::string dir = (root_ / "r").string();
  ASSERT_EQ(run("report --run " + dir + " --episodes 2").exit_code, 0);
  const std::string best_md = slurp(root_ / "r/report.md");
  EXPECT_NE(
      best_md.find("best.ckpt's score (full-coverage rate over the newest 7 training missions"),
      std::string::npos)
      << best_md;
  const std::string best_json = slurp(root_ / "r/eval/policy/report.json");
  const Result r = run("report --run " + dir + " --episodes 3 --checkpoint latest");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("report-latest.md"), std::string::npos) << r.output;
  EXPECT_EQ(slurp(root_ / "r/report.md"), best_md);
  EXPECT_EQ(slurp(root_ / "r/eval/policy/report.json"), best_json);
  const std::string latest_md = slurp(root_ / "r/report-latest.md");
  EXPECT_NE(latest_md.find("checkpoints/latest.ckpt`: iteration 3"), std::string::npos)
      << latest_md;
  EXPECT_NE(latest_md.find("](figures-latest/fig3_learning_curve.png)"), std::string::npos);
  EXPECT_TRUE(fs::exists(root_ / "r/figures-latest/fig3_learning_curve.png"));
  EXPECT_TRUE(fs::exists(root_ / "r/eval-latest/policy-greedy/report.json"));
  // Another run's best.ckpt goes beside them too, named by its run.
  fs::create_directories(root_ / "o/checkpoints");
  fs::copy_file(root_ / "r/checkpoints/best.ckpt", root_ / "o/checkpoints/best.ckpt");
  const Result o = run("report --run " + dir + " --episodes 2 --checkpoint " +
                       (root_ / "o/checkpoints/best.ckpt").string());
  ASSERT_EQ(o.exit_code, 0) << o.output;
  EXPECT_TRUE(fs::exists(root_ / "r/report-o-best.md")) << o.output;
  EXPECT_TRUE(fs::exists(root_ / "r/eval-o-best/policy/report.json"));
  EXPECT_EQ(slurp(root_ / "r/report.md"), best_md);
  EXPECT_EQ(slurp(root_ / "r/eval/policy/report.json"), best_json);
}

// The cells of report.md's row `name`, one per policy.
std::vector<std::string> row(const std::string& md, const std::string& name) {
  const auto start = md.find("| " + name + " |");
  if (start == std::string::npos) return {};
  std::istringstream line(
      md.substr(start + name.size() + 4, md.find('\n', start) - start - name.size() - 4));
  std::vector<std::string> cells;
  std::string cell;
  while (std::getline(line, cell, '|')) {
    if (cell.size() > 2) cells.push_back(cell.substr(1, cell.size() - 2));
  }
  return cells;
}

// A tiny run with every dynamic on: one UAV fails suddenly in step 1 of every
// mission, the wind turns after step 1 or 2.
TEST_F(TrainCommand, ReportOfADynamicRunDrawsConditionAndFailures) {
  std::string config = slurp(config_);
  config.replace(config.find("num_obstacles: 1"), 16,
                 "num_obstacles: 1 wear_head: 5 wear_cross: 1 wear_tail: 5 wearout_max: 0.5 "
                 "sudden_failure_prob: 1 sudden_failure_last_step: 1 wind_shift_prob: 1 "
                 "wind_shift_last_step: 2");
  spit(config_, config);
  ASSERT_EQ(run(train("--run d --iterations 2")).exit_code, 0);
  const Result r = run("report --run " + (root_ / "d").string() + " --episodes 6");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  for (const char* f :
       {"figures/condition_over_mission.png", "figures/failure_rates.png",
        "figures/failure_mission_policy.png", "figures/failure_mission_policy-greedy.png",
        "figures/failure_mission_baseline.png", "figures/failure_mission_baseline-wind.png",
        "figures/failure_mission_baseline-replan.png"}) {
    EXPECT_TRUE(fs::exists(root_ / "d" / f)) << f;
    EXPECT_GT(fs::file_size(root_ / "d" / f), 1000u) << f;
  }
  const std::string md = slurp(root_ / "d/report.md");
  EXPECT_NE(md.find("## Dynamics"), std::string::npos) << md;
  EXPECT_NE(md.find("figures/condition_over_mission.png"), std::string::npos);
  // Every mission loses a UAV in step 1 (the planners, columns 2-4, never crash there).
  const auto failures = row(md, "failure rate");
  ASSERT_EQ(failures.size(), 5u) << md;
  for (std::size_t p = 2; p < 5; ++p) EXPECT_EQ(failures[p], "1.000") << md;
  const auto availability = row(md, "availability");
  ASSERT_EQ(availability.size(), 5u) << md;
  for (const auto& a : availability) EXPECT_LE(std::stod(a), 0.5) << md;
  EXPECT_EQ(row(md, "mean condition loss, bad UAVs").size(), 5u) << md;
  EXPECT_EQ(row(md, "wear-out rate").size(), 5u) << md;
  // The condition data: step 0 .. longest mission, 6 columns (bad, good: mean p10 p90) per policy.
  std::istringstream dat(slurp(root_ / "d/figures/condition_over_mission.dat"));
  std::string line;
  std::getline(dat, line);  // header comment
  int rows = 0;
  while (std::getline(dat, line)) {
    std::istringstream cells(line);
    std::string c;
    int n = 0;
    while (cells >> c) ++n;
    EXPECT_EQ(n, 1 + 5 * 6) << line;
    ++rows;
  }
  EXPECT_GT(rows, 2);
}

}  // namespace
