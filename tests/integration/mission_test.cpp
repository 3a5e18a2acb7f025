// Fielded missions over real DDS on loopback (docs/missions.md): `swarmrl
// mission --launch` starts one `swarmrl uav` process per UAV. Each vendor and
// both mixed pairings ("MISSION+UAVS"); domains 192..195 (exactness), 216..219
// and 93..94 (DDS-Security), 73..74 (following a training), 78..79 (bad
// commands), 197..198 (8 UAV processes),
// 224..225 (a killed UAV) and 64..65 (a killed mission), each test its own
// partition.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include "idl/config_io.h"
#include "runtime/transport/transport.h"
#include "tests/common/files.h"
#include "tests/common/swarmrl_binary.h"
#include "tests/integration/dds_test_util.h"
#include "tests/integration/process_harness.h"

namespace swarmrl {
namespace {

namespace fs = std::filesystem;
using namespace std::chrono_literals;
using testing::ChildProcess;

const std::string& kTiny = testing::kTinyConfig;

std::vector<nlohmann::json> read_lines(const std::string& path) {
  std::vector<nlohmann::json> lines;
  std::ifstream in(path);
  for (std::string line; std::getline(in, line);) lines.push_back(nlohmann::json::parse(line));
  return lines;
}

// One tiny checkpoint for every test of this binary (`train --local`).
class MissionTest : public ::testing::TestWithParam<std::string> {
 protected:
  static void SetUpTestSuite() {
    root_ = fs::temp_directory_path() / ("swarmrl_mission_ckpt_" + std::to_string(::getpid()));
    fs::remove_all(root_);
    const auto r =
        testing::run_swarmrl("train --local --config " + kTiny + " --runs-dir " + root_.string() +
                             " --run tiny --set trainer.eval_episodes=0");
    ASSERT_EQ(r.exit_code, 0) << r.output;
    checkpoint_ = (root_ / "tiny/checkpoints/latest.ckpt").string();
    ASSERT_TRUE(fs::exists(checkpoint_));
  }
  static void TearDownTestSuite() { fs::remove_all(root_); }

  // swarmrl mission --launch on the pairing's vendors.
  std::vector<std::string> mission_args(int base, const std::string& name, const std::string& log,
                                        const std::vector<std::string>& extra) const {
    std::vector<std::string> args{"mission",
                                  "--config",
                                  kTiny,
                                  "--checkpoint",
                                  checkpoint_,
                                  "--launch",
                                  "--mission",
                                  testing::test_partition(name),
                                  "--log",
                                  log,
                                  "--transport",
                                  testing::learner_vendor(GetParam()),
                                  "--uav-transport",
                                  testing::actor_vendor(GetParam()),
                                  "--domain",
                                  std::to_string(testing::test_domain(base, GetParam())),
                                  "--set",
                                  "mission.join_timeout_s=30"};
    args.insert(args.end(), extra.begin(), extra.end());
    return args;
  }

  // Flies `episodes` greedy episodes of seed 5 with `extra` flags and expects
  // the log of `swarmrl rollout --deterministic`, byte for byte, no UAV lost.
  // `sets` (--set f=v) go to both, `checkpoint` (default: the suite's) too.
  void expect_rollouts_log(int base, const std::string& name, int episodes,
                           const std::vector<std::string>& extra,
                           const std::vector<std::string>& sets = {},
                           std::string checkpoint = {}) const {
    if (checkpoint.empty()) checkpoint = checkpoint_;
    testing::ScratchDir dir("mission_" + name, /*keep_on_failure=*/true);
    const std::string rollout_log = dir.file("rollout.jsonl"),
                      mission_log = dir.file("mission.jsonl");
    const std::string n = std::to_string(episodes);
    std::string set_flags;
    for (const auto& s : sets) set_flags += " --set " + s;
    const auto r = testing::run_swarmrl(
        "rollout --config " + kTiny + set_flags + " --policy checkpoint:" + checkpoint +
        " --deterministic --episodes " + n + " --seed 5 --log " + rollout_log);
    ASSERT_EQ(r.exit_code, 0) << r.output;
    // No UAV may be lost on a loaded machine: long lease, no miss limit that matters.
    std::vector<std::string> flags{"--deterministic",
                                   "--episodes",
                                   n,
                                   "--seed",
                                   "5",
                                   "--set",
                                   "transport.liveliness_lease_s=10",
                                   "--set",
                                   "mission.lost_after_missed=1000"};
    flags.insert(flags.end(), extra.begin(), extra.end());
    for (const auto& s : sets) {
      flags.push_back("--set");
      flags.push_back(s);
    }
    auto args = mission_args(base, name, mission_log, flags);
    args[4] = checkpoint;  // "--checkpoint" is args[3]
    ChildProcess mission(args, dir.file("mission.out"));
    ASSERT_TRUE(testing::exits_cleanly(mission, 120s)) << mission.log();

    const std::string expected = testing::slurp(rollout_log);
    ASSERT_FALSE(expected.empty());
    EXPECT_EQ(expected, testing::slurp(mission_log)) << mission.log();
    int ends = 0;
    for (const auto& line : read_lines(mission_log)) ends += line["type"] == "end";
    EXPECT_EQ(ends, episodes);
    EXPECT_NE(mission.log().find("0 UAV(s) lost"), std::string::npos) << mission.log();
  }

  static inline fs::path root_;
  static inline std::string checkpoint_;
};

// The strongest check that each UAV builds its observation exactly as the
// env does: greedy moves from UAV processes give the rollout's log, byte for
// byte, over several episodes.
TEST_P(MissionTest, DeterministicMissionLogEqualsRollout) {
  expect_rollouts_log(192, "exact", 3, {});
}

// A swarm of 8 UAV processes (domains 197..198): the same exactness, each UAV
// its own participant, on a grid whose sides hold two starts each.
class SwarmMissionTest : public MissionTest {};

TEST_P(SwarmMissionTest, EightUavProcessesGiveTheRolloutsLog) {
  const std::vector<std::string> sets{"env.num_uavs=8", "env.width=8", "env.height=8",
                                      "env.num_obstacles=3"};
  const fs::path runs = fs::temp_directory_path() /
                        ("swarmrl_mission_swarm_" + std::to_string(::getpid()) + GetParam());
  std::string flags;
  for (const auto& s : sets) flags += " --set " + s;
  const auto r = testing::run_swarmrl("train --local --config " + kTiny + flags + " --runs-dir " +
                                      runs.string() +
                                      " --run swarm --iterations 1 --set trainer.eval_episodes=0");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  expect_rollouts_log(197, "swarm8", 2, {}, sets,
                      (runs / "swarm/checkpoints/latest.ckpt").string());
  fs::remove_all(runs);
}

// --kill-uav 1 --at-step T: UAV 1's process is SIGKILLed before step T; the
// mission fails it at step T (failed true, action -1 from then on), UAV 0
// flies on, and the mission ends without a hang.
// Per vendor (the mixed pairings are covered by the exactness test).
class MissionKillTest : public MissionTest {};

TEST_P(MissionKillTest, KilledUavIsFailedAtItsStepAndTheSurvivorFliesOn) {
  testing::ScratchDir dir("mission_kill", /*keep_on_failure=*/true);
  // An episode in which both UAVs survive step 1 and step 2 is flown (the
  // tiny policy crashes early in most).
  int seed = -1;
  for (int s = 0; s < 20 && seed < 0; ++s) {
    const std::string probe = dir.file("probe.jsonl");
    const auto r =
        testing::run_swarmrl("rollout --config " + kTiny + " --policy checkpoint:" + checkpoint_ +
                             " --deterministic --seed " + std::to_string(s) + " --log " + probe);
    ASSERT_EQ(r.exit_code, 0) << r.output;
    const auto lines = read_lines(probe);
    if (lines.size() >= 4 && lines[1]["active"][0] == true && lines[1]["active"][1] == true)
      seed = s;
  }
  ASSERT_GE(seed, 0) << "no seed keeps both UAVs through step 1";
  const int kill_step = 2;
  const std::string log = dir.file("mission.jsonl");
  ChildProcess mission(
      mission_args(
          224, "kill", log,
          {"--deterministic", "--seed", std::to_string(seed), "--kill-uav", "1", "--at-step",
           std::to_string(kill_step), "--set", "mission.command_deadline_s=0.5", "--set",
           "mission.lost_after_missed=4", "--set", "transport.liveliness_lease_s=2"}),
      dir.file("mission.out"));
  ASSERT_TRUE(testing::exits_cleanly(mission, 90s));
  EXPECT_NE(mission.log().find("UAV 1 lost in episode 0 before step 2"), std::string::npos)
      << mission.log();

  const auto lines = read_lines(log);
  ASSERT_GE(lines.size(), 2u + kill_step);
  int flown_after = 0;
  for (const auto& line : lines) {
    if (line["type"] != "step") continue;
    const int t = line["t"];
    if (t < kill_step) {
      EXPECT_NE(line["actions"][1], -1) << "step " << t;
      EXPECT_EQ(line["failed"][1], false) << "step " << t;
    } else {
      EXPECT_EQ(line["actions"][1], -1) << "step " << t;
      EXPECT_EQ(line["failed"][1], t == kill_step) << "step " << t;
      EXPECT_EQ(line["active"][1], false) << "step " << t;
      if (line["actions"][0] != -1) ++flown_after;
    }
  }
  EXPECT_GE(flown_after, 1) << "UAV 0 flies on after UAV 1 is lost";
  ASSERT_EQ(lines.back()["type"], "end");
  EXPECT_EQ(lines.back()["failed"][1], true);
  // The log replays exactly, UAV 1 failed from outside at its step
  // (docs/environment.md "Replaying a log").
  const auto replay = testing::run_swarmrl("replay --log " + log);
  EXPECT_EQ(replay.exit_code, 0) << replay.output;
  EXPECT_NE(replay.output.find("episode 0: replays exactly, "), std::string::npos) << replay.output;
  EXPECT_NE(replay.output.find(", lost UAV(s) 1\n"), std::string::npos) << replay.output;
}

// A UAV process started again with the id of a UAV the mission has lost is
// refused: the state it reads marks its id lost, so it stops with exit 1 and
// says why, and the mission names it (domains 76..77); the mission flies on.
TEST_P(MissionKillTest, AUavRestartedAfterBeingLostIsRefusedForTheMission) {
  testing::ScratchDir dir("mission_rejoin", /*keep_on_failure=*/true);
  ChildProcess mission(
      mission_args(76, "rejoin", dir.file("mission.jsonl"),
                   {"--episodes", "100000", "--kill-uav", "1", "--at-step", "1", "--set",
                    "mission.command_deadline_s=0.5", "--set", "mission.lost_after_missed=4",
                    "--set", "transport.liveliness_lease_s=2"}),
      dir.file("mission.out"));
  const auto lost_by = std::chrono::steady_clock::now() + 60s;
  while (mission.log().find("UAV 1 lost in episode 0") == std::string::npos) {
    ASSERT_TRUE(mission.running()) << mission.log();
    ASSERT_LT(std::chrono::steady_clock::now(), lost_by) << mission.log();
    std::this_thread::sleep_for(20ms);
  }
  ChildProcess back({"uav", "--id", "1", "--checkpoint", checkpoint_, "--config", kTiny,
                     "--mission", testing::test_partition("rejoin"), "--transport", GetParam(),
                     "--domain", std::to_string(testing::test_domain(76, GetParam()))},
                    dir.file("uav1-again.out"));
  const auto code = back.wait(30s);
  ASSERT_TRUE(code.has_value()) << "the returning UAV hung\n" << back.log();
  EXPECT_EQ(*code, 1) << back.log();
  EXPECT_NE(back.log().find("swarmrl uav 1: mission '" + testing::test_partition("rejoin") +
                            "' has lost UAV 1 earlier"),
            std::string::npos)
      << back.log();
  EXPECT_NE(mission.log().find("UAV 1 (pid " + std::to_string(back.pid()) +
                               ") is back after being lost: refused"),
            std::string::npos)
      << mission.log();
  EXPECT_TRUE(mission.running()) << "the mission flies on with UAV 0\n" << mission.log();
  mission.kill(SIGINT);
  const auto mission_code = mission.wait(20s);
  ASSERT_TRUE(mission_code.has_value()) << mission.log();
  EXPECT_EQ(*mission_code, 130) << mission.log();
  // Stopped (most likely mid-episode: its log is then cut): what is there
  // replays, UAV 1 lost in episode 0 and failed before step 1 of every later one.
  const std::string log = dir.file("mission.jsonl");
  const auto replay = testing::run_swarmrl("replay --allow-cut-end --log " + log);
  EXPECT_EQ(replay.exit_code, 0) << replay.output;
  EXPECT_NE(replay.output.find("episode 1: replays exactly, "), std::string::npos) << replay.output;
  EXPECT_NE(replay.output.find(", lost UAV(s) 1\n"), std::string::npos) << replay.output;
  const bool cut = replay.output.find("; cut after episode ") != std::string::npos;
  EXPECT_EQ(testing::run_swarmrl("replay --log " + log).exit_code, cut ? 3 : 0) << replay.output;
}

// The mission process SIGKILLed mid-mission (it cannot say `finished`): each
// UAV, hearing no mission state for lost_after_missed + 1 command deadlines
// (here 1.5 s, before 2 x lease + one deadline = 2.5 s),
// stops by itself with exit status 1 and says why, instead of waiting forever.
class MissionGoneTest : public MissionTest {};

TEST_P(MissionGoneTest, UavsStopByThemselvesWhenTheMissionIsGone) {
  testing::ScratchDir dir("mission_gone", /*keep_on_failure=*/true);
  const std::string log = dir.file("mission.jsonl");
  const std::vector<std::string> common{
      "--config",    kTiny,
      "--mission",   testing::test_partition("gone"),
      "--transport", GetParam(),
      "--domain",    std::to_string(testing::test_domain(64, GetParam())),
      "--set",       "mission.command_deadline_s=0.5",
      "--set",       "mission.lost_after_missed=2"};
  auto with = [&common](std::vector<std::string> args) {
    args.insert(args.end(), common.begin(), common.end());
    return args;
  };
  ChildProcess mission(with({"mission", "--episodes", "100000", "--log", log}),
                       dir.file("mission.out"));
  std::vector<std::unique_ptr<ChildProcess>> uavs;
  for (int i = 0; i < 2; ++i) {
    uavs.push_back(std::make_unique<ChildProcess>(
        with({"uav", "--id", std::to_string(i), "--checkpoint", checkpoint_}),
        dir.file("uav" + std::to_string(i) + ".out")));
  }
  ASSERT_TRUE(mission.started());
  // Flying: the (buffered) episode log has reached the disk.
  const auto flying_by = std::chrono::steady_clock::now() + 60s;
  while (!fs::exists(log) || fs::file_size(log) == 0) {
    ASSERT_TRUE(mission.running()) << mission.log();
    ASSERT_LT(std::chrono::steady_clock::now(), flying_by) << "the mission never flew\n"
                                                           << mission.log();
    std::this_thread::sleep_for(20ms);
  }
  mission.kill(SIGKILL);
  const auto killed = std::chrono::steady_clock::now();
  for (int i = 0; i < 2; ++i) {
    const auto code = uavs[i]->wait(20s);
    ASSERT_TRUE(code.has_value()) << "UAV " << i << " hung after the mission died\n"
                                  << uavs[i]->log();
    EXPECT_EQ(*code, 1) << uavs[i]->log();
    EXPECT_NE(
        uavs[i]->log().find("swarmrl uav " + std::to_string(i) + ": no mission state for 1.5 s"),
        std::string::npos)
        << uavs[i]->log();
  }
  // 1.5 s of silence, not the 20 s bound: at most a few seconds after the kill.
  EXPECT_LT(std::chrono::steady_clock::now() - killed, 8s);
}

// The value of the line "NAME: VALUE ..." of a bench's output; NaN if absent.
double bench_value(const std::string& output, const std::string& name) {
  const auto at = output.find("\n" + name + ": ");
  if (at == std::string::npos) return std::nan("");
  return std::stod(output.substr(at + name.size() + 3));
}

class BenchMissionTest : public ::testing::TestWithParam<std::string> {};

// `swarmrl bench mission` (domains 88..89) flies one mission per swarm size
// with real UAV processes and prints what it timed; the figures themselves
// are measured by the bench, not asserted here.
TEST_P(BenchMissionTest, PrintsStepLatencyAndInferenceOfEachSwarmSize) {
  const auto r = testing::run_swarmrl(
      "bench mission --config " + kTiny + " --uavs 1 2 --episodes 2 --inference-calls 50" +
      " --transport " + GetParam() + " --domain " +
      std::to_string(testing::test_domain(88, GetParam())) + " --set mission.join_timeout_s=30");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  for (const std::string size : {"uav_1", "uavs_2"}) {
    const double steps = bench_value(r.output, size + "_steps_timed");
    const double p50 = bench_value(r.output, size + "_step_latency_p50_ms");
    const double p99 = bench_value(r.output, size + "_step_latency_p99_ms");
    const double inference = bench_value(r.output, size + "_inference_p50_ms");
    EXPECT_GE(steps, 2) << size << "\n" << r.output;  // at least a step per episode
    EXPECT_GT(p50, 0) << size << "\n" << r.output;
    EXPECT_GE(p99, p50) << size << "\n" << r.output;
    EXPECT_GT(inference, 0) << size << "\n" << r.output;
    EXPECT_GT(bench_value(r.output, size + "_join_s"), 0) << size << "\n" << r.output;
  }
  EXPECT_NE(r.output.find("swarm: 2 UAV process(es) over " + GetParam()), std::string::npos)
      << r.output;
}

TEST(BenchMission, RefusesASwarmSizeTheEnvDoesNotHave) {
  const auto r = testing::run_swarmrl("bench mission --uavs 65");  // env::kMaxUavs is 64
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("--uavs"), std::string::npos) << r.output;
}

// --follow RUN: the launched UAVs fly the weights the learner of a training
// run publishes while it trains (domains 73..74): every UAV flies a trained
// version (not the untrained model it starts from), says which, and the
// mission flies its episodes to the end.
class MissionFollowTest : public MissionTest {};

TEST_P(MissionFollowTest, UavsFlyTheWeightsOfARunningTraining) {
  testing::ScratchDir dir("mission_follow", /*keep_on_failure=*/true);
  const std::string domain = std::to_string(testing::test_domain(73, GetParam()));
  const std::string run = testing::test_partition("follow_run");
  const std::vector<std::string> common{"--config",    kTiny,
                                        "--run",       run,
                                        "--transport", GetParam(),
                                        "--domain",    domain,
                                        "--set",       "trainer.iterations=100000",
                                        "--set",       "actor.num_actors=1"};
  auto learner = testing::spawn_role(
      "learner", common, {"--runs-dir", dir.path().string(), "--quiet"}, dir.file("learner.log"));
  auto actor = testing::spawn_role("actor", common, {"--actor-id", "0"}, dir.file("actor.log"));
  ASSERT_TRUE(testing::wait_for_rows((dir.path() / run / "progress.csv").string(), 2, 60s))
      << learner->log();
  const std::string log = dir.file("mission.jsonl");
  ChildProcess mission({"mission",      "--config",
                        kTiny,          "--launch",
                        "--follow",     run,
                        "--run-config", (dir.path() / run / "config.pbtxt").string(),
                        "--mission",    testing::test_partition("follow"),
                        "--episodes",   "20",
                        "--log",        log,
                        "--transport",  GetParam(),
                        "--domain",     domain,
                        "--set",        "mission.join_timeout_s=30"},
                       dir.file("mission.out"));
  ASSERT_TRUE(testing::exits_cleanly(mission, 120s)) << mission.log();
  for (const std::string uav : {"0", "1"}) {
    const std::string line = "swarmrl uav " + uav + ": flying policy version ";
    const auto at = mission.log().find(line);
    ASSERT_NE(at, std::string::npos) << mission.log();
    // Two iterations were trained before the mission began.
    EXPECT_GE(std::stoll(mission.log().substr(at + line.size())), 1) << mission.log();
  }
  int ends = 0;
  for (const auto& l : read_lines(log)) ends += l["type"] == "end";
  EXPECT_EQ(ends, 20);
}

TEST(Mission, APolicyIsNeededForTheLaunchedUavsAndOnlyThem) {
  auto r = testing::run_swarmrl("mission --config " + kTiny + " --launch 2>&1");
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_NE(r.output.find("--checkpoint PATH or --follow RUN"), std::string::npos) << r.output;
  r = testing::run_swarmrl("mission --config " + kTiny + " --follow r1 2>&1");
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_NE(r.output.find("for the UAVs --launch starts"), std::string::npos) << r.output;
  // Following a run whose observations do not fit this mission.
  r = testing::run_swarmrl("uav --config " + kTiny + " --id 0 --follow r1 --run-config " +
                           std::string(SWARMRL_SOURCE_DIR) + "/configs/quickstart.pbtxt 2>&1");
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_NE(r.output.find("--follow r1: the run's config"), std::string::npos) << r.output;
  r = testing::run_swarmrl("uav --config " + kTiny + " --id 0 2>&1");
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_NE(r.output.find("expected --checkpoint PATH or --follow RUN"), std::string::npos)
      << r.output;
}

// The test plays both UAVs of a mission started without --launch (domains
// 78..79), so it decides what arrives when: in UAV 0's partition a command
// from an unknown id, one naming UAV 1, one with an out-of-range action, one
// for another episode and one of another mission process are each dropped
// and counted; one for a step that has passed is counted as late; the good
// commands are applied.
class MissionCommandsTest : public ::testing::TestWithParam<std::string> {};

TEST_P(MissionCommandsTest, BadCommandsAreDroppedAndCounted) {
  testing::ScratchDir dir("mission_commands", /*keep_on_failure=*/true);
  auto options = testing::test_options(GetParam(), 78, "commands");
  const std::string mission_name = options.partition;
  ChildProcess mission(
      {"mission", "--config", kTiny, "--mission", mission_name, "--transport", GetParam(),
       "--domain", std::to_string(options.domain), "--episodes", "1000", "--set",
       "mission.join_timeout_s=30", "--set", "mission.command_deadline_s=5", "--set",
       "mission.lost_after_missed=100", "--set", "transport.liveliness_lease_s=10"},
      dir.file("mission.out"));
  auto uavs = transport::make_transport(options);
  auto states = uavs->make_mission_state_reader();
  auto uav1_states = uavs->make_mission_state_reader();  // the mission waits for one per UAV
  std::vector<std::unique_ptr<transport::Writer<transport::UavCommand>>> commands;
  std::vector<std::unique_ptr<transport::Writer<transport::UavHealth>>> health;
  for (int i = 0; i < 2; ++i) {
    commands.push_back(uavs->make_uav_command_writer(transport::uav_partition(mission_name, i)));
    health.push_back(uavs->make_uav_health_writer(transport::uav_partition(mission_name, i)));
  }
  const std::uint64_t hash = config::config_hash(config::load_config_file(kTiny));
  transport::MissionState state;
  const auto flying_by = std::chrono::steady_clock::now() + 30s;
  bool flying = false;
  while (!flying) {  // health is VOLATILE: say it until the mission starts
    ASSERT_LT(std::chrono::steady_clock::now(), flying_by) << mission.log();
    for (int i = 0; i < 2; ++i) {
      transport::UavHealth h;
      h.uav_id = i;
      h.run_id = mission_name;
      h.config_hash = hash;
      h.pid = static_cast<std::int32_t>(::getpid());
      h.state = transport::UavState::starting;
      health[i]->write(h);
    }
    flying = states->take(state, 100ms) && state.phase == transport::MissionPhase::flying;
  }
  transport::UavCommand good;
  good.run_id = mission_name;
  good.config_hash = hash;
  good.mission_id = state.mission_id;
  good.episode = state.episode;
  good.step = state.step + 1;
  good.action = 0;
  const auto send = [&](int partition, transport::UavCommand c) {
    ASSERT_TRUE(commands[partition]->write(c));
    std::this_thread::sleep_for(100ms);  // taken before the next (KEEP_LAST 1 per UAV)
  };
  auto bad = good;
  bad.uav_id = 7;  // unknown id
  send(0, bad);
  bad.uav_id = 1;  // UAV 1's, in UAV 0's partition
  send(0, bad);
  bad = good;
  bad.action = 9;  // out of range
  send(0, bad);
  bad = good;
  bad.episode = good.episode + 5;  // another episode
  send(0, bad);
  bad = good;
  bad.mission_id = good.mission_id + 1;  // another mission process
  send(0, bad);
  for (int i = 0; i < 2; ++i) {
    good.uav_id = i;
    send(i, good);
  }
  // The step was applied: the next state is of the next step (or episode).
  transport::MissionState next;
  ASSERT_TRUE(states->take(next, 5s)) << mission.log();
  EXPECT_TRUE(next.step == state.step + 1 || next.episode == state.episode + 1) << mission.log();
  good.uav_id = 0;  // the step that has just passed
  send(0, good);
  mission.kill(SIGINT);
  ASSERT_EQ(mission.wait(20s), 130) << mission.log();
  // Late if the episode goes on; if both UAVs crashed at that step, a
  // command of the episode before is dropped as stale.
  const bool same_episode = next.episode == state.episode;
  EXPECT_NE(mission.log().find(same_episode ? "0 deadline(s) missed, 5 command(s) dropped, 1 late"
                                            : "0 deadline(s) missed, 6 command(s) dropped, 0 late"),
            std::string::npos)
      << mission.log();
}

// DDS-Security (`security init --uavs 2`): the mission flies under identity
// `mission` and each UAV under uav-I, every vendor and both mixed pairings
// (domains 216..219), and gives the rollout's log as the unsecured one does.
class SecureMissionTest : public MissionTest {
 protected:
  void SetUp() override {
    const auto r = testing::run_swarmrl("security init --dir " + keys_.path().string() +
                                        " --actors 0 --uavs 2 2>&1");
    ASSERT_EQ(r.exit_code, 0) << r.output;
    ASSERT_NE(r.output.find("uav-1"), std::string::npos) << r.output;
  }
  testing::ScratchDir keys_{"mission_keys"};
};

TEST_P(SecureMissionTest, ASecuredMissionGivesTheRolloutsLog) {
  expect_rollouts_log(216, "secure", 2, {"--security", keys_.path().string()});
}

// uav-1's identity may write commands and health only in UAV 1's partition:
// a writer in UAV 0's partition, or of the mission state, is refused by
// access control (domains 93..94).
class SecureUavIdentityTest : public ::testing::TestWithParam<std::string> {};

TEST_P(SecureUavIdentityTest, AUavMayWriteOnlyItsOwnCommandsAndHealth) {
  testing::ScratchDir keys("uav_keys");
  const auto r = testing::run_swarmrl("security init --dir " + keys.path().string() +
                                      " --actors 0 --uavs 2 2>&1");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  auto options = testing::test_options(GetParam(), 93, "uav_identity");
  options.security_dir = keys.path().string();
  options.security_identity = "uav-1";
  auto uav = transport::make_transport(options);
  const std::string own = transport::uav_partition(options.partition, 1);
  const std::string other = transport::uav_partition(options.partition, 0);
  EXPECT_NO_THROW(uav->make_uav_command_writer(own));
  EXPECT_NO_THROW(uav->make_uav_health_writer(own));
  EXPECT_NO_THROW(uav->make_mission_state_reader());
  EXPECT_NO_THROW(uav->make_weights_reader());
  const auto refused = [](auto&& make, const char* topic) {
    try {
      make();
      ADD_FAILURE() << "uav-1 created a writer of " << topic;
    } catch (const transport::TransportError& e) {
      EXPECT_NE(std::string(e.what()).find(topic), std::string::npos) << e.what();
    }
  };
  refused([&] { return uav->make_uav_command_writer(other); }, "swarmrl/uav_command");
  refused([&] { return uav->make_uav_health_writer(other); }, "swarmrl/uav_health");
  refused([&] { return uav->make_mission_state_writer(); }, "swarmrl/mission_state");
}

INSTANTIATE_TEST_SUITE_P(Vendors, MissionCommandsTest, ::testing::ValuesIn(testing::vendors()),
                         [](const auto& info) { return info.param; });
INSTANTIATE_TEST_SUITE_P(Vendors, MissionFollowTest, ::testing::ValuesIn(testing::vendors()),
                         [](const auto& info) { return info.param; });
INSTANTIATE_TEST_SUITE_P(Pairings, SecureMissionTest, ::testing::ValuesIn(testing::pairings()),
                         [](const auto& info) { return testing::pairing_name(info.param); });
INSTANTIATE_TEST_SUITE_P(Vendors, SecureUavIdentityTest, ::testing::ValuesIn(testing::vendors()),
                         [](const auto& info) { return info.param; });
INSTANTIATE_TEST_SUITE_P(Pairings, MissionTest, ::testing::ValuesIn(testing::pairings()),
                         [](const auto& info) { return testing::pairing_name(info.param); });
INSTANTIATE_TEST_SUITE_P(Vendors, MissionKillTest, ::testing::ValuesIn(testing::vendors()),
                         [](const auto& info) { return info.param; });
INSTANTIATE_TEST_SUITE_P(Vendors, MissionGoneTest, ::testing::ValuesIn(testing::vendors()),
                         [](const auto& info) { return info.param; });
INSTANTIATE_TEST_SUITE_P(Vendors, SwarmMissionTest, ::testing::ValuesIn(testing::vendors()),
                         [](const auto& info) { return info.param; });
INSTANTIATE_TEST_SUITE_P(Vendors, BenchMissionTest, ::testing::ValuesIn(testing::vendors()),
                         [](const auto& info) { return info.param; });

}  // namespace
}  // namespace swarmrl
