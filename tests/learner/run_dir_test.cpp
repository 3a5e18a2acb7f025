#include "learner/run_dir.h"

#include <gtest/gtest.h>

#include <sys/mount.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <thread>

#include "idl/config_io.h"
#include "idl/tensorboard.pb.h"
#include "learner/checkpoint.h"
#include "learner/progress_line.h"
#include "learner/training_session.h"
#include "tests/common/files.h"
#include "tests/common/fragment_builder.h"
#include "tests/common/progress_csv.h"

namespace swarmrl::learner {
namespace {
namespace fs = std::filesystem;
using testing::slurp;

// A 3-input model, smaller than any env's observation: the session trains
// whatever spec it is given.
ModelSpec toy_spec() {
  ModelSpec spec;
  spec.obs_size = 3;
  spec.num_actions = 4;
  spec.hidden_sizes = {8, 8};
  return spec;
}

class RunDirTest : public ::testing::Test {
 protected:
  testing::ScratchDir scratch_{"run"};
  const fs::path root_ = scratch_.path();
};

// The column names are the files' contract (RLlib-style, unchanged since the
// first run; new columns only at the end): pinned here, not derived from the code under test.
constexpr const char* kTrainingHeader =
    "training_iteration,timesteps_total,episode_reward_mean,episode_len_mean,episodes_this_iter,"
    "full_coverage_rate,kl,entropy,kl_coeff,vf_loss,policy_loss,steps_per_s,time_total_s,learn_"
    "time_s,"
    "env_steps_total,episodes_total,vf_explained_var,clip_fraction,grad_norm,policy_version,policy_"
    "lag_mean,"
    "policy_lag_max,sample_time_share,learn_time_share,cur_lr,crash_rate,cross_bad,cross_good";

TEST_F(RunDirTest, WritesCsvAndJsonlRowsWithAFixedHeader) {
  RunDirectory run((root_ / "r").string(), false);
  MetricsRow a;
  a.training.training_iteration = 1;
  a.training.episode_reward_mean = -12.5;
  run.append_metrics(a);
  MetricsRow b;
  b.training.training_iteration = 2;
  b.training.episode_reward_mean = std::nan("");
  b.transport = TransportMetrics{};
  b.transport->num_fragments = 3;  // late columns go to result.jsonl, not the CSV header
  run.append_metrics(b);
  std::string tail;
  for (int i = 0; i < 25; ++i) tail += ",0";
  EXPECT_EQ(slurp(root_ / "r/progress.csv"),
            std::string(kTrainingHeader) + "\n1,0,-12.5" + tail + "\n2,0,NaN" + tail + "\n");
  const std::string jsonl = slurp(root_ / "r/result.jsonl");
  const auto second = jsonl.find('\n') + 1;
  EXPECT_EQ(
      jsonl.find("\"training_iteration\":1,\"timesteps_total\":0,\"episode_reward_mean\":-12.5,"),
      1u)
      << jsonl;
  EXPECT_EQ(jsonl.find("\"num_fragments\""), jsonl.find("\"num_fragments\":3,\"alive_actors\":0"))
      << jsonl;
  EXPECT_GT(jsonl.find("\"num_fragments\""), second) << "only the second row has transport columns";
  EXPECT_NE(jsonl.find("\"episode_reward_mean\":null", second), std::string::npos) << jsonl;
}

TEST_F(RunDirTest, RefusesToOverwriteARunAndResumesOnlyWithACheckpoint) {
  const std::string dir = (root_ / "r").string();
  EXPECT_THROW(RunDirectory(dir, true), std::runtime_error);  // nothing to resume
  {
    RunDirectory run(dir, false);
    MetricsRow a;
    a.training.training_iteration = 1;
    run.append_metrics(a);
  }
  EXPECT_THROW(RunDirectory(dir, false), std::runtime_error);
}

TEST_F(RunDirTest, KeepsTheLastCheckpointsAndTheBest) {
  RunDirectory run((root_ / "r").string(), false);
  pb::Config config;
  config::resolve_defaults(config);
  pb::Checkpoint c;
  *c.mutable_config() = config;
  c.add_weights(1.0f);
  for (int i = 1; i <= 5; ++i) {
    c.set_iteration(i);
    run.save_checkpoint(c, i, i == 2, 1, 2);
  }
  EXPECT_TRUE(fs::exists(root_ / "r/checkpoints/iteration_000005.ckpt"));
  EXPECT_TRUE(fs::exists(root_ / "r/checkpoints/iteration_000004.ckpt"));
  EXPECT_FALSE(fs::exists(root_ / "r/checkpoints/iteration_000003.ckpt"));
  EXPECT_EQ(read_checkpoint(run.best_checkpoint()).iteration(), 2);
  EXPECT_EQ(read_checkpoint(run.latest_checkpoint()).iteration(), 5);
}

TEST_F(RunDirTest, SessionResumesWhereItStopped) {
  pb::Config config;
  config::resolve_defaults(config);
  config.mutable_model()->clear_hidden_sizes();
  config.mutable_model()->add_hidden_sizes(4);
  config.mutable_trainer()->set_iterations(2);
  config.mutable_ppo()->set_minibatch_size(2);
  config.mutable_ppo()->set_num_epochs(1);
  const TrajectoryFragment f =
      testing::learner_fragment({.obs_size = 3, .num_actions = 4}, 2, {{1.0, 1, true, 1.0}});
  SessionOptions opts;
  opts.run_dir = (root_ / "s").string();
  opts.progress = false;
  AlignedFloats weights;
  {
    TrainingSession s(config, toy_spec(), opts);
    s.train_iteration({f}, std::nullopt, {env::Rng(9).state()});
    EXPECT_FALSE(s.done());
    s.train_iteration({f}, std::nullopt, {env::Rng(9).state()});
    EXPECT_TRUE(s.done());
    weights = s.weights();
  }
  config.mutable_trainer()->set_iterations(3);
  opts.resume = true;
  TrainingSession r(config, toy_spec(), opts);
  EXPECT_EQ(r.iteration(), 2);
  EXPECT_EQ(r.policy_version(), 2);
  EXPECT_EQ(r.weights(), weights);
  ASSERT_EQ(r.resumed_worker_rngs().size(), 1u);
  EXPECT_EQ(r.resumed_worker_rngs()[0], env::Rng(9).state());
  const MetricsRow row = r.train_iteration({f}, std::nullopt, {});
  EXPECT_EQ(row.training.training_iteration, 3);
  EXPECT_EQ(row.training.timesteps_total, 6);
  EXPECT_EQ(row.training.full_coverage_rate, 1.0);
  // Another env config refuses to resume.
  config.mutable_env()->set_width(6);
  EXPECT_THROW(TrainingSession(config, toy_spec(), opts), CheckpointError);
}

// The iterations of a run's rows: progress.csv's first column, result.jsonl's
// training_iteration, and the steps of every events file's scalar records.
struct RunRows {
  std::vector<int> csv, jsonl, events;
};
RunRows run_rows(const fs::path& dir) {
  RunRows r;
  std::istringstream csv(slurp(dir / "progress.csv"));
  std::string line;
  std::getline(csv, line);  // header
  while (std::getline(csv, line)) r.csv.push_back(std::stoi(line));
  std::istringstream jsonl(slurp(dir / "result.jsonl"));
  while (std::getline(jsonl, line)) r.jsonl.push_back(std::stoi(line.substr(22)));
  std::vector<fs::path> files;
  for (const auto& e : fs::directory_iterator(dir)) {
    if (e.path().filename().string().rfind("events.out.tfevents.", 0) == 0)
      files.push_back(e.path());
  }
  std::sort(files.begin(), files.end());
  for (const auto& f : files) {  // TFRecords: 8-byte length, 4-byte CRC, Event, 4-byte CRC
    const std::string all = slurp(f);
    for (std::size_t at = 0; at + 16 <= all.size();) {
      std::uint64_t length = 0;
      std::memcpy(&length, all.data() + at, 8);
      tb::Event event;
      EXPECT_TRUE(event.ParseFromArray(all.data() + at + 12, static_cast<int>(length)));
      if (event.has_summary()) r.events.push_back(static_cast<int>(event.step()));
      at += 16 + length;
    }
  }
  return r;
}

MetricsRow row_of(int iteration) {
  MetricsRow r;
  r.training.training_iteration = iteration;
  return r;
}

// A 64 KiB tmpfs at `path` for as long as it lives (mounting needs root, as
// the system tests do), and a way to fill it up.
class SmallDisk {
 public:
  explicit SmallDisk(fs::path path) : path_(std::move(path)) {
    fs::create_directories(path_);
    mounted_ = ::mount("swarmrl-test", path_.c_str(), "tmpfs", 0, "size=64k") == 0;
    error_ = mounted_ ? "" : std::strerror(errno);
  }
  ~SmallDisk() {
    if (mounted_) ::umount(path_.c_str());
  }
  bool mounted() const { return mounted_; }
  const std::string& error() const { return error_; }
  void fill() const {
    std::ofstream out(path_ / "fill", std::ios::binary);
    const std::string block(4096, 'x');
    for (int k = 0; k < 64 && out; ++k) out << block << std::flush;
  }
  void free() const { fs::remove(path_ / "fill"); }

 private:
  fs::path path_;
  bool mounted_ = false;
  std::string error_;
};

// Issue 30: a full disk. A tmpfs of 64 KiB, filled up: rows go on into the
// pages the files already have until one cannot be written whole; from then
// on rows wait (each file holds a prefix of the rows, none half written),
// and once there is room they go first, so every iteration is on disk once.
TEST_F(RunDirTest, RowsWaitWhileTheDiskIsFullAndNoneIsLostOrDoubled) {
  const fs::path small = root_ / "small";
  const SmallDisk disk(small);
  ASSERT_TRUE(disk.mounted()) << "mounting a tmpfs needs root: " << disk.error();
  RunDirectory run((small / "r").string(), false);
  EXPECT_EQ(run.append_metrics(row_of(1)), 0u);
  disk.fill();
  int first_waiting = 0;
  for (int i = 2; i < 100 && first_waiting == 0; ++i) {
    if (run.append_metrics(row_of(i)) > 0) first_waiting = i;
  }
  ASSERT_GT(first_waiting, 0) << "the disk never filled";
  EXPECT_EQ(run.append_metrics(row_of(first_waiting + 1)), 2u);
  EXPECT_NE(run.write_error().find("No space left on device"), std::string::npos)
      << run.write_error();
  const RunRows full = run_rows(small / "r");
  for (const auto* rows : {&full.csv, &full.jsonl, &full.events}) {
    ASSERT_GE(rows->size(), static_cast<std::size_t>(first_waiting - 1));
    ASSERT_LE(rows->size(), static_cast<std::size_t>(first_waiting));
    for (std::size_t k = 0; k < rows->size(); ++k) EXPECT_EQ((*rows)[k], static_cast<int>(k) + 1);
  }
  disk.free();
  EXPECT_EQ(run.append_metrics(row_of(first_waiting + 2)), 0u);
  EXPECT_TRUE(run.write_error().empty());
  std::vector<int> all;
  for (int i = 1; i <= first_waiting + 2; ++i) all.push_back(i);
  const RunRows after = run_rows(small / "r");
  EXPECT_EQ(after.csv, all);
  EXPECT_EQ(after.jsonl, all);
  EXPECT_EQ(after.events, all);
}

// Issue 30: a learner killed while the disk is full resumes on it: its config
// is already there, and trimming the rows after its checkpoint cuts the files
// short, which needs no space.
TEST_F(RunDirTest, AResumeStartsOnAFullDisk) {
  const fs::path small = root_ / "full";
  const SmallDisk disk(small);
  ASSERT_TRUE(disk.mounted()) << "mounting a tmpfs needs root: " << disk.error();
  pb::Config config;
  config::resolve_defaults(config);
  {
    RunDirectory run((small / "r").string(), false);
    run.write_config(config);
    for (int i = 1; i <= 4; ++i) ASSERT_EQ(run.append_metrics(row_of(i)), 0u);
    std::ofstream(small / "r/checkpoints/latest.ckpt") << "x";
  }
  disk.fill();
  RunDirectory resumed((small / "r").string(), true);
  EXPECT_NO_THROW(resumed.write_config(config));
  EXPECT_NO_THROW(resumed.trim_after(2));
  const RunRows rows = run_rows(small / "r");
  EXPECT_EQ(rows.csv, (std::vector<int>{1, 2}));
  EXPECT_EQ(rows.jsonl, (std::vector<int>{1, 2}));
  EXPECT_EQ(rows.events, (std::vector<int>{1, 2}));
}

// Issue 30: a learner killed after writing the rows of iterations 4 and 5 but
// before their checkpoints. Resumed from iteration 3, it trims them, so when
// 4 and 5 are trained again no iteration is doubled, in any of the files.
TEST_F(RunDirTest, AResumeTrimsTheRowsWrittenAfterItsCheckpoint) {
  {
    RunDirectory run((root_ / "k").string(), false);
    for (int i = 1; i <= 5; ++i) run.append_metrics(row_of(i));
    std::ofstream(root_ / "k/checkpoints/latest.ckpt") << "x";  // resume needs one
  }
  // A row cut mid-write at the end goes as well.
  std::ofstream(root_ / "k/result.jsonl", std::ios::app) << "{\"training_iteration\":6,\"timest";
  std::this_thread::sleep_for(std::chrono::milliseconds(1100));  // the next session's own file
  RunDirectory resumed((root_ / "k").string(), true);
  resumed.trim_after(3);
  const RunRows trimmed = run_rows(root_ / "k");
  EXPECT_EQ(trimmed.csv, (std::vector<int>{1, 2, 3}));
  EXPECT_EQ(trimmed.jsonl, (std::vector<int>{1, 2, 3}));
  EXPECT_EQ(trimmed.events, (std::vector<int>{1, 2, 3}));
  for (int i = 4; i <= 6; ++i) resumed.append_metrics(row_of(i));
  const RunRows again = run_rows(root_ / "k");
  EXPECT_EQ(again.csv, (std::vector<int>{1, 2, 3, 4, 5, 6}));
  EXPECT_EQ(again.jsonl, (std::vector<int>{1, 2, 3, 4, 5, 6}));
  EXPECT_EQ(again.events, (std::vector<int>{1, 2, 3, 4, 5, 6}));
  EXPECT_NE(slurp(root_ / "k/progress.csv").find("training_iteration,"), std::string::npos)
      << "the header stays";
}

// A session of a 4-unit network, three iterations of one epoch, writing
// RUN_DIR/<name>: for the tests of its per-iteration statistics.
// The config of a 4-unit network trained one epoch per iteration, and the
// options of a quiet session in RUN_DIR/<name>.
pb::Config toy_session_config(int iterations) {
  pb::Config config;
  config::resolve_defaults(config);
  config.mutable_model()->clear_hidden_sizes();
  config.mutable_model()->add_hidden_sizes(4);
  config.mutable_trainer()->set_iterations(iterations);
  config.mutable_ppo()->set_minibatch_size(2);
  config.mutable_ppo()->set_num_epochs(1);
  return config;
}
SessionOptions quiet_session(const fs::path& root, const std::string& name) {
  SessionOptions opts;
  opts.run_dir = (root / name).string();
  opts.progress = false;
  return opts;
}

TrainingSession three_iteration_session(const fs::path& root, const std::string& name) {
  return TrainingSession(toy_session_config(3), toy_spec(), quiet_session(root, name));
}

// Issue 30 (found by bench/soak.sh): a run whose last iterations met a full
// disk ended with their rows and checkpoint still in memory, and lost them.
// Now the end waits for the disk a while: every row lands once, and the last
// checkpoint is the last iteration's; if the disk stays full, the end says
// so and fails.
TEST_F(RunDirTest, ARunThatEndsOnAFullDiskWaitsForItAndLosesNoRow) {
  const fs::path small = root_ / "end";
  const SmallDisk disk(small);
  ASSERT_TRUE(disk.mounted()) << "mounting a tmpfs needs root: " << disk.error();
  const pb::Config config = toy_session_config(0);
  SessionOptions opts = quiet_session(small, "r");
  const auto iterate = [&](TrainingSession& s) {
    s.train_iteration({testing::learner_fragment({.obs_size = 3, .num_actions = 4}, 2)},
                      std::nullopt, {});
  };
  {
    TrainingSession s(config, toy_spec(), opts);
    iterate(s);
    disk.fill();
    for (int i = 2; i <= 8; ++i) iterate(s);
    EXPECT_FALSE(s.finish(std::chrono::milliseconds(1500))) << "the disk is still full";
  }
  disk.free();
  {
    opts.resume = true;
    TrainingSession s(config, toy_spec(), opts);
    const int resumed_at = s.iteration();
    iterate(s);
    disk.fill();
    for (int i = 0; i < 8; ++i) iterate(s);  // rows wait: 64 KiB holds them once freed
    std::thread freer([&disk] {
      std::this_thread::sleep_for(std::chrono::milliseconds(1500));
      disk.free();
    });
    const bool written = s.finish(std::chrono::seconds(20));
    freer.join();
    EXPECT_TRUE(written);
    const int last = resumed_at + 9;
    EXPECT_EQ(read_checkpoint(opts.run_dir + "/checkpoints/latest.ckpt").iteration(), last);
    std::vector<int> all;
    for (int i = 1; i <= last; ++i) all.push_back(i);
    const RunRows rows = run_rows(small / "r");
    EXPECT_EQ(rows.csv, all);
    EXPECT_EQ(rows.jsonl, all);
    EXPECT_EQ(rows.events, all);
  }
}

// full_coverage_rate and crash_rate over the last 100 episodes, by hand: a
// mission with one or two crashed UAVs counts once, as in eval's crash_rate.
TEST_F(RunDirTest, SessionCountsCrashedMissionsOverTheLast100Episodes) {
  TrainingSession s = three_iteration_session(root_, "c");
  // Iteration 1: 4 episodes, 1 complete, 2 with crashes (one of them both UAVs).
  const std::vector<EpisodeStats> first{{1.0, 5, true, 1.0, 0},
                                        {1.0, 5, false, 0.5, 1},
                                        {1.0, 5, false, 0.5, 2},
                                        {1.0, 5, false, 0.9, 0}};
  MetricsRow row = s.train_iteration(
      {testing::learner_fragment({.obs_size = 3, .num_actions = 4}, 2, first)}, std::nullopt, {});
  EXPECT_DOUBLE_EQ(row.training.full_coverage_rate, 0.25);
  EXPECT_DOUBLE_EQ(row.training.crash_rate, 0.5);
  // Iteration 2: 98 clean complete episodes fill the window to 102; the
  // oldest 2 (one complete, one crashed) leave it: 1 crashed of 100, 98 + 0 complete.
  const std::vector<EpisodeStats> clean(98, EpisodeStats{1.0, 5, true, 1.0, 0});
  row = s.train_iteration({testing::learner_fragment({.obs_size = 3, .num_actions = 4}, 2, clean)},
                          std::nullopt, {});
  EXPECT_DOUBLE_EQ(row.training.crash_rate, 0.01);
  EXPECT_DOUBLE_EQ(row.training.full_coverage_rate, 0.98);
  const std::string csv = slurp(root_ / "c/progress.csv");
  // crash_rate, then the CROSS shares: no episode counted a move.
  EXPECT_NE(csv.find(",0.01,NaN,NaN\n"), std::string::npos) << csv;
}

// The CROSS shares are of the episodes that ended in the iteration (not the
// 100-episode window): moves pooled over them, NaN when none counted.
TEST_F(RunDirTest, SessionRecordsTheCrossSharesOfEachIteration) {
  TrainingSession s = three_iteration_session(root_, "x");
  const auto episode = [](int moves_bad, int cross_bad, int moves_good, int cross_good) {
    EpisodeStats e{1.0, 5, true, 1.0, 0};
    e.moves_bad = moves_bad;
    e.cross_bad = cross_bad;
    e.moves_good = moves_good;
    e.cross_good = cross_good;
    return e;
  };
  const auto iterate = [&](const std::vector<EpisodeStats>& episodes) {
    return s
        .train_iteration(
            {testing::learner_fragment({.obs_size = 3, .num_actions = 4}, 2, episodes)},
            std::nullopt, {})
        .training;
  };
  // Pooled: (30 + 10) / (40 + 60) bad, (5 + 15) / (40 + 60) good.
  TrainingMetrics m = iterate({episode(40, 30, 40, 5), episode(60, 10, 60, 15)});
  EXPECT_DOUBLE_EQ(m.cross_bad, 0.4);
  EXPECT_DOUBLE_EQ(m.cross_good, 0.2);
  m = iterate({episode(10, 10, 20, 0)});  // the first iteration's episodes no longer count
  EXPECT_DOUBLE_EQ(m.cross_bad, 1.0);
  EXPECT_DOUBLE_EQ(m.cross_good, 0.0);
  m = iterate({episode(0, 0, 0, 0)});  // no step paired a good and a bad UAV
  EXPECT_TRUE(std::isnan(m.cross_bad));
  EXPECT_TRUE(std::isnan(m.cross_good));
  const auto csv = swarmrl::testing::read_progress((root_ / "x/progress.csv").string());
  ASSERT_EQ(csv.rows.size(), 3u);
  EXPECT_DOUBLE_EQ(csv.at(0, "cross_bad"), 0.4);
  EXPECT_DOUBLE_EQ(csv.at(1, "cross_good"), 0.0);
  EXPECT_TRUE(std::isnan(csv.at(2, "cross_bad")));
}

// best.ckpt by full coverage over a window of 2 episodes, one per iteration,
// across a resume: the resumed session's first, partial window does not
// replace the best of the first session.
TEST_F(RunDirTest, SessionKeepsItsBestCheckpointAcrossAResume) {
  pb::Config config;
  config::resolve_defaults(config);
  config.mutable_model()->clear_hidden_sizes();
  config.mutable_model()->add_hidden_sizes(4);
  config.mutable_trainer()->set_iterations(2);
  config.mutable_trainer()->set_best_by(pb::FULL_COVERAGE_RATE);
  config.mutable_trainer()->set_best_window_episodes(2);
  config.mutable_ppo()->set_minibatch_size(2);
  config.mutable_ppo()->set_num_epochs(1);
  const auto fragment = [](bool complete) {
    return testing::learner_fragment({.obs_size = 3, .num_actions = 4}, 2,
                                     {{1.0, 1, complete, 1.0}});
  };
  SessionOptions opts;
  opts.run_dir = (root_ / "s").string();
  opts.progress = false;
  const auto best_iteration = [&] {
    return read_checkpoint(opts.run_dir + "/checkpoints/best.ckpt").iteration();
  };
  {
    TrainingSession s(config, toy_spec(), opts);
    s.train_iteration({fragment(true)}, std::nullopt, {});
    EXPECT_EQ(best_iteration(), 1);  // a partial window: the best so far
    s.train_iteration({fragment(false)}, std::nullopt, {});
    EXPECT_EQ(best_iteration(), 2);  // the first full window (0.5) replaces it
  }
  config.mutable_trainer()->set_iterations(4);
  opts.resume = true;
  TrainingSession r(config, toy_spec(), opts);
  r.train_iteration({fragment(true)}, std::nullopt, {});
  EXPECT_EQ(best_iteration(), 2);  // partial 1.0 after the resume does not count
  r.train_iteration({fragment(true)}, std::nullopt, {});
  EXPECT_EQ(best_iteration(), 4);  // full 1.0 > 0.5
  EXPECT_DOUBLE_EQ(read_checkpoint(opts.run_dir + "/checkpoints/best.ckpt").best_score(), 1.0);
}

TEST(ProgressLine, PlainLinesWhenPipedRedrawnOnATerminal) {
  ProgressInfo info;
  info.iteration = 3;
  info.iterations = 10;
  info.timesteps = 12000;
  info.steps_per_s = 4000;
  info.reward_mean = -50.25;
  info.coverage_rate = 0.5;
  info.crash_rate = 0.125;
  info.kl = 0.01;
  info.entropy = 1.2;
  info.time_left_s = 75;
  EXPECT_EQ(format_progress(info),
            "iter 3/10  steps 12000  4000 steps/s  reward -50.2  coverage 50%  crashes 12%  "
            "cross bad - good -  kl 0.0100  entropy 1.200  left 1:15");
  info.cross_bad = 0.784;
  info.cross_good = 0.25;
  EXPECT_NE(format_progress(info).find("cross bad 0.78 good 0.25  kl"), std::string::npos)
      << format_progress(info);
  char* buf = nullptr;
  std::size_t size = 0;
  std::FILE* mem = open_memstream(&buf, &size);
  {
    ProgressLine piped(mem, false);
    piped.update(info);
    piped.update(info);
  }
  std::fflush(mem);
  EXPECT_EQ(std::string(buf, size), format_progress(info) + "\n" + format_progress(info) + "\n");
  std::fclose(mem);
  std::free(buf);
  mem = open_memstream(&buf, &size);
  {
    ProgressLine tty(mem, true);
    tty.update(info);
  }
  std::fflush(mem);
  EXPECT_EQ(std::string(buf, size), "\r\033[2K" + format_progress(info) + "\n");
  std::fclose(mem);
  std::free(buf);
}

}  // namespace
}  // namespace swarmrl::learner
