// The distributed learner and actors as real processes over DDS on this
// host, per vendor: a short run, a late-joining actor, SIGKILL of an actor
// and of the learner, bad fragments, two runs on one domain, sync
// reproducibility. Every test has its own domain id and run directory; every
// wait has a timeout and every child is killed when the test ends.
#include <gtest/gtest.h>

#include <cmath>
#include <csignal>
#include <filesystem>
#include <initializer_list>
#include <map>
#include <memory>
#include <sstream>
#include <thread>

#include "env/scenario.h"
#include "idl/config_io.h"
#include "learner/checkpoint.h"
#include "runtime/transport/transport.h"
#include "tests/common/files.h"
#include "tests/integration/dds_test_util.h"
#include "tests/integration/process_harness.h"

namespace swarmrl {
namespace {

using namespace std::chrono_literals;
using testing::ChildProcess;
using testing::read_progress;
using testing::wait_for_rows;

const std::string& kConfig = testing::kTinyConfig;

class DistributedTest : public ::testing::TestWithParam<std::string> {
 protected:
  // Common flags: config, overrides, run, transport, domain. `vendor`: the
  // role's vendor (learner_vendor() / actor_vendor() of the pairing).
  std::vector<std::string> common(const std::string& run, int base,
                                  const std::vector<std::string>& sets,
                                  const std::string& vendor) const {
    std::vector<std::string> args{
        "--config",    kConfig, "--run",    run,
        "--transport", vendor,  "--domain", std::to_string(testing::test_domain(base, GetParam()))};
    for (const auto& s : sets) args.insert(args.end(), {"--set", s});
    return args;
  }
  std::unique_ptr<ChildProcess> learner(const std::string& run, int base,
                                        const std::vector<std::string>& sets, bool resume = false) {
    auto args = common(run, base, sets, testing::learner_vendor(GetParam()));
    args.insert(args.begin(), "learner");
    args.insert(args.end(), {"--runs-dir", runs_dir_.string(), "--quiet"});
    if (resume) args.push_back("--resume");
    return std::make_unique<ChildProcess>(args,
                                          log_path(run + "_learner" + (resume ? "_resumed" : "")));
  }
  std::unique_ptr<ChildProcess> actor(const std::string& run, int base, int id,
                                      const std::vector<std::string>& sets) {
    std::filesystem::create_directories(step_counts(run));
    return testing::spawn_role(
        "actor", common(run, base, sets, testing::actor_vendor(GetParam())),
        {"--actor-id", std::to_string(id), "--step-counts", step_counts(run)},
        log_path(run + "_actor" + std::to_string(id) + "_" + std::to_string(++spawned_)));
  }
  // `swarmrl train`'s vendors (the actors' own with --actor-transport) and domain.
  void add_train_transport(std::vector<std::string>& args, int base) const {
    args.insert(args.end(), {"--transport", testing::learner_vendor(GetParam()),
                             "--actor-transport", testing::actor_vendor(GetParam()), "--domain",
                             std::to_string(testing::test_domain(base, GetParam()))});
  }
  // A learner and actors 0 and 1 of `run`, started in that order.
  struct Trio {
    std::unique_ptr<ChildProcess> learner, actor0, actor1;
  };
  Trio start_trio(const std::string& run, int base, const std::vector<std::string>& sets) {
    return {learner(run, base, sets), actor(run, base, 0, sets), actor(run, base, 1, sets)};
  }
  // SIGKILL of the learner, a pause in which its actors wait for a learner,
  // then the learner again with --resume.
  std::unique_ptr<ChildProcess> kill_and_resume(ChildProcess& l, const std::string& run, int base,
                                                const std::vector<std::string>& sets,
                                                std::initializer_list<ChildProcess*> actors) {
    l.kill(SIGKILL);
    std::this_thread::sleep_for(1500ms);
    for (ChildProcess* a : actors) EXPECT_TRUE(a->running()) << a->log();
    return learner(run, base, sets, /*resume=*/true);
  }
  std::string log_path(const std::string& name) const {
    return (runs_dir_ / (name + ".log")).string();
  }
  std::string progress(const std::string& run) const {
    return (runs_dir_ / run / "progress.csv").string();
  }
  std::string step_counts(const std::string& run) const {
    return (runs_dir_ / (run + "_steps")).string();
  }
  // Every agent-step the run's actors published is accounted for by the
  // learner's step ledger (trained, dropped or lost, by reason), across
  // actor and learner restarts: the actors' own counts against the
  // learner's last progress.csv row and step_ledger.csv.
  void expect_steps_accounted(const std::string& run) const {
    std::map<std::string, std::int64_t> published;  // incarnation -> steps
    for (const auto& e : std::filesystem::directory_iterator(step_counts(run))) {
      // A killed actor may leave its half-written next count beside the whole one.
      if (e.path().extension() != ".steps") continue;
      std::istringstream in(testing::slurp(e.path().string()));
      std::string incarnation;
      std::int64_t actor = 0, sampled = 0, sent = 0, abandoned = 0;
      ASSERT_TRUE(in >> incarnation >> actor >> sampled >> sent >> abandoned) << e.path();
      // The file is written before each fragment goes out and after: a
      // killed actor may leave one fragment in flight, which the learner
      // may have heard.
      EXPECT_GE(sampled, sent + abandoned) << e.path();
      published[incarnation] = sampled - abandoned;
    }
    ASSERT_FALSE(published.empty());
    std::istringstream ledger(testing::slurp((runs_dir_ / run / "step_ledger.csv").string()));
    std::string line;
    std::getline(ledger, line);
    EXPECT_EQ(line, "incarnation,actor_id,heard_until");
    std::int64_t heard = 0;
    while (std::getline(ledger, line)) {
      const std::string incarnation = line.substr(0, line.find(','));
      const std::int64_t until = std::stoll(line.substr(line.rfind(',') + 1));
      ASSERT_TRUE(published.count(incarnation))
          << "ledger sender " << incarnation << " is none of the run's actors";
      EXPECT_LE(until, published[incarnation]) << incarnation;
      heard += until;
    }
    const auto csv = read_progress(progress(run));
    ASSERT_FALSE(csv.rows.empty());
    const std::size_t last = csv.rows.size() - 1;
    const auto at = [&](const char* column) {
      return static_cast<std::int64_t>(csv.at(last, column));
    };
    EXPECT_EQ(at("steps_trained"), at("timesteps_total"));
    EXPECT_EQ(at("steps_received"), at("steps_trained") + at("steps_dropped_stale") +
                                        at("steps_dropped_other_learner") + at("steps_pending"));
    EXPECT_EQ(heard, at("steps_received") + at("steps_lost_in_transit") +
                         at("steps_lost_before_heard") + at("steps_lost_in_restart"));
    EXPECT_EQ(at("steps_senders_forgotten"), 0);
  }

  testing::ScratchDir scratch_{"it", /*keep_on_failure=*/true};
  const std::filesystem::path runs_dir_ = scratch_.path();
  int spawned_ = 0;
};

TEST_P(DistributedTest, LearnerAndTwoActorsTrainThreeIterations) {
  // Without the mask an untrained swarm crashes: the crash counts cross the wire.
  const std::vector<std::string> sets{"model.action_mask=NO_MASK"};
  auto l = learner("basic", 160, sets);
  auto a0 = actor("basic", 160, 0, sets);
  auto a1 = actor("basic", 160, 1, sets);
  ASSERT_EQ(l->wait(30s), 0) << l->log();
  const auto csv = read_progress(progress("basic"));
  ASSERT_EQ(csv.rows.size(), 3u);
  int counted_cross = 0;
  for (std::size_t i = 0; i < 3; ++i) {
    EXPECT_EQ(csv.at(i, "training_iteration"), i + 1);
    EXPECT_EQ(csv.at(i, "num_fragments"), 2);  // one per actor (sync quota)
    EXPECT_EQ(csv.at(i, "alive_actors"), 2);
    EXPECT_EQ(csv.at(i, "dropped_bad_shape") + csv.at(i, "dropped_non_finite"), 0);
    EXPECT_EQ(csv.at(i, "version_diff_max"), 0);
    EXPECT_GE(csv.at(i, "crash_rate"), 0);
    EXPECT_LE(csv.at(i, "crash_rate"), 1);
    // The CROSS shares come from the actors' episode counts: a share, or
    // NaN where no ended episode paired a good and a bad UAV's moves.
    for (const char* share : {"cross_bad", "cross_good"}) {
      const double v = csv.at(i, share);
      EXPECT_TRUE(std::isnan(v) || (v >= 0 && v <= 1)) << share << " " << v;
    }
    counted_cross += !std::isnan(csv.at(i, "cross_bad"));
  }
  EXPECT_GT(counted_cross, 0) << "no CROSS share arrived from the actors";
  EXPECT_GT(csv.at(2, "crash_rate"), 0) << "no crashed mission arrived from the actors";
  EXPECT_GT(csv.at(2, "timesteps_total"), csv.at(0, "timesteps_total"));
  // The learner's Control stop ends the actors cleanly.
  EXPECT_EQ(a0->wait(10s), 0) << a0->log();
  EXPECT_EQ(a1->wait(10s), 0) << a1->log();
}

TEST_P(DistributedTest, LateJoiningActorGetsWeightsAndContributes) {
  // Iterations with one actor take ~10 ms, while discovering a late Fast DDS
  // participant from Cyclone over loopback unicast can take a second or two:
  // train until progress.csv shows the joiner's fragments (the time budget
  // only bounds a broken run), then stop the learner with SIGTERM.
  const std::vector<std::string> sets{"trainer.iterations=0", "trainer.time_budget_s=120",
                                      "actor.num_actors=1"};
  const auto path = progress("late");
  auto l = learner("late", 164, sets);
  auto a0 = actor("late", 164, 0, sets);
  ASSERT_TRUE(wait_for_rows(path, 2, 30s)) << l->log();
  const std::size_t joined_at = read_progress(path).rows.size();
  auto a1 = actor("late", 164, 1, sets);  // joins a running training
  const auto contributed = [&](const testing::ProgressCsv& csv) {
    for (std::size_t i = joined_at; i < csv.rows.size(); ++i) {
      if (csv.at(i, "alive_actors") == 2 && csv.at(i, "num_fragments") > csv.at(0, "num_fragments"))
        return true;
    }
    return false;
  };
  EXPECT_TRUE(testing::wait_for_progress(path, contributed, 30s)) << a1->log();
  l->kill(SIGTERM);
  ASSERT_EQ(l->wait(30s), 0) << l->log();
  const auto csv = read_progress(path);
  EXPECT_EQ(csv.at(0, "alive_actors"), 1);
  EXPECT_EQ(csv.at(0, "version_diff_max"), 0);
}

TEST_P(DistributedTest, ActorKilledMidIterationDoesNotStopTraining) {
  // Driven by what progress.csv shows, not by sleeps or iteration counts:
  // how long a vendor takes to notice a SIGKILLed participant (Fast DDS: up
  // to its participant lease) and to discover a restarted one varies with
  // load. The time budget only bounds a broken run; the learner is stopped
  // with SIGTERM once the restarted actor has contributed.
  const std::vector<std::string> sets{"trainer.iterations=0", "trainer.time_budget_s=120"};
  const auto path = progress("kill_actor");
  auto l = learner("kill_actor", 168, sets);
  auto a0 = actor("kill_actor", 168, 0, sets);
  auto a1 = actor("kill_actor", 168, 1, sets);
  ASSERT_TRUE(wait_for_rows(path, 2, 30s)) << l->log();
  a1->kill(SIGKILL);
  const std::size_t killed_at = read_progress(path).rows.size();
  const auto alone_row = [&](const testing::ProgressCsv& csv) -> std::size_t {
    for (std::size_t i = killed_at; i < csv.rows.size(); ++i) {
      if (csv.at(i, "alive_actors") == 1 && csv.at(i, "num_fragments") == 1) return i;
    }
    return 0;
  };
  // Training goes on from the surviving actor once the lost one is noticed.
  ASSERT_TRUE(testing::wait_for_progress(
      path, [&](const auto& csv) { return alone_row(csv) > 0; }, 30s))
      << "no iteration completed from the surviving actor\n"
      << l->log();
  const std::size_t alone_at = alone_row(read_progress(path));
  auto a1b = actor("kill_actor", 168, 1, sets);  // restarted: latest weights via TRANSIENT_LOCAL
  const auto rejoined = [&](const testing::ProgressCsv& csv) {
    for (std::size_t i = alone_at + 1; i < csv.rows.size(); ++i) {
      if (csv.at(i, "alive_actors") == 2 && csv.at(i, "num_fragments") == 2) return true;
    }
    return false;
  };
  EXPECT_TRUE(testing::wait_for_progress(path, rejoined, 30s))
      << "the restarted actor never contributed again\n"
      << a1b->log();
  l->kill(SIGTERM);  // a clean stop: checkpoint written, exit 0
  ASSERT_EQ(l->wait(30s), 0) << l->log();
  const auto csv = read_progress(path);
  for (std::size_t i = 0; i < csv.rows.size(); ++i) {
    EXPECT_EQ(csv.at(i, "training_iteration"), static_cast<double>(i + 1));
  }
  EXPECT_TRUE(std::filesystem::exists(runs_dir_ / "kill_actor" / "checkpoints" / "latest.ckpt"));
  expect_steps_accounted("kill_actor");  // the killed actor's unsent tail included
}

TEST_P(DistributedTest, LearnerKilledThenResumedWithTheSameActors) {
  const std::vector<std::string> sets{"trainer.iterations=40"};
  auto [l, a0, a1] = start_trio("kill_learner", 172, sets);
  ASSERT_TRUE(wait_for_rows(progress("kill_learner"), 3, 30s)) << l->log();
  auto resumed = kill_and_resume(*l, "kill_learner", 172, sets, {a0.get(), a1.get()});
  ASSERT_EQ(resumed->wait(60s), 0) << resumed->log();
  const auto csv = read_progress(progress("kill_learner"));
  ASSERT_FALSE(csv.rows.empty());
  EXPECT_EQ(csv.at(csv.rows.size() - 1, "training_iteration"), 40);
  EXPECT_EQ(a0->wait(10s), 0) << a0->log();
  EXPECT_EQ(a1->wait(10s), 0) << a1->log();
  // What the killed learner held since its checkpoint, or was sent while it
  // was down, is counted as lost, not trained.
  expect_steps_accounted("kill_learner");
}

// Fragments of another run, another config, the wrong observation size and a
// NaN, injected on the run's partition: dropped, counted, never trained on.
// They are written before the run's actor starts (the learner waits for it),
// so a slow cross-vendor discovery cannot let the run finish first.
TEST_P(DistributedTest, BadFragmentsAreDroppedAndCounted) {
  const std::vector<std::string> sets{"trainer.iterations=30", "actor.num_actors=1"};
  auto l = learner("bad", 176, sets);

  pb::Config config = config::load_config(kConfig, sets);
  config::resolve_defaults(config);
  const int obs_size = env::Scenario::from_config(config.env()).obs_size();
  transport::TransportOptions options;
  options.vendor = testing::actor_vendor(GetParam());  // plays a foreign actor
  options.domain = testing::test_domain(176, GetParam());
  options.partition = "bad";
  auto t = transport::make_transport(options);
  auto writer = t->make_trajectory_writer();
  ASSERT_TRUE(writer->wait_for_matched(1, 30s)) << l->log();
  transport::TrajectoryFragment good;
  good.run_id = "bad";
  good.config_hash = config::config_hash(config);
  good.actor_id = 99;
  good.obs_size = obs_size;
  good.num_actions = env::kNumActions;
  good.env_steps = 2;
  good.obs.assign(2 * static_cast<std::size_t>(obs_size), 0.5f);
  good.actions = {0, 1};
  good.rewards = {1, 1};
  good.logp = {-1.4f, -1.4f};
  good.logits.assign(8, 0.f);
  good.values = {0, 0};
  good.terminated = {0, 1};
  good.truncated = {0, 0};
  good.bootstrap_values = {0, 0};
  auto foreign = good;
  foreign.run_id = "someone_else";
  auto other_hash = good;
  other_hash.config_hash ^= 1;
  auto wrong_obs = good;
  wrong_obs.obs_size = obs_size + 1;
  wrong_obs.obs.push_back(0.f);
  wrong_obs.obs.push_back(0.f);
  auto nan = good;
  nan.rewards[1] = std::nanf("");
  for (const auto* f : {&foreign, &other_hash, &wrong_obs, &nan}) ASSERT_TRUE(writer->write(*f));

  auto a0 = actor("bad", 176, 0, sets);
  ASSERT_EQ(l->wait(60s), 0) << l->log();
  const auto csv = read_progress(progress("bad"));
  ASSERT_EQ(csv.rows.size(), 30u);
  const std::size_t last = csv.rows.size() - 1;
  EXPECT_EQ(csv.at(last, "dropped_foreign_run"), 1);
  EXPECT_EQ(csv.at(last, "dropped_config_hash"), 1);
  EXPECT_EQ(csv.at(last, "dropped_bad_shape"), 1);
  EXPECT_EQ(csv.at(last, "dropped_non_finite"), 1);
  for (std::size_t i = 0; i < csv.rows.size(); ++i) {
    EXPECT_TRUE(std::isfinite(csv.at(i, "policy_loss")));
    EXPECT_EQ(csv.at(i, "alive_actors"), 1);
  }
}

// `swarmrl flood` on the run for the whole of it (issue 30): random samples on
// every topic, half of them under the run's own header, and RTPS garbage,
// while the learner is killed and resumed. Nothing of it is trained on or
// counted as an actor, the resumed learner is still heard by its actors
// (the flood's ever new learner ids fill at most a writer's share of their
// readers on Fast DDS, and are never admitted on Cyclone DDS, whose readers
// stalled on them: runtime/transport/admission.h), and the log says each kind
// of drop a bounded number of times. Every vendor pairing, the flood on the
// actors' vendor.
class FloodTest : public DistributedTest {};
TEST_P(FloodTest, AFloodOfWrongSamplesIsDroppedWhileTheLearnerRestarts) {
  const std::vector<std::string> sets{"trainer.iterations=30"};
  auto flood_args = common("flood", 184, sets, testing::actor_vendor(GetParam()));
  flood_args.insert(flood_args.begin(), "flood");
  flood_args.insert(flood_args.end(),
                    {"--rate", "300", "--seconds", "300", "--garbage-to", "127.0.0.1"});
  ChildProcess flood(flood_args, log_path("flood_rogue"));
  auto [l, a0, a1] = start_trio("flood", 184, sets);
  ASSERT_TRUE(wait_for_rows(progress("flood"), 3, 60s)) << l->log();
  auto resumed = kill_and_resume(*l, "flood", 184, sets, {a0.get(), a1.get()});
  ASSERT_EQ(resumed->wait(90s), 0) << resumed->log();
  EXPECT_EQ(a0->wait(15s), 0) << a0->log();
  EXPECT_EQ(a1->wait(15s), 0) << a1->log();
  flood.kill(SIGINT);
  ASSERT_TRUE(flood.wait(15s).has_value()) << flood.log();
  EXPECT_NE(flood.log().find("the run's weights were heard"), std::string::npos) << flood.log();

  const auto csv = read_progress(progress("flood"));
  ASSERT_EQ(csv.rows.size(), 30u);
  for (std::size_t i = 0; i < csv.rows.size(); ++i) {
    EXPECT_EQ(csv.at(i, "training_iteration"), i + 1);
    EXPECT_EQ(csv.at(i, "alive_actors"), 2) << "row " << i;
    EXPECT_TRUE(std::isfinite(csv.at(i, "policy_loss"))) << "row " << i;
  }
  const std::size_t last = csv.rows.size() - 1;
  // Under the run's own header the flood's fragments meet the shape check.
  EXPECT_GT(csv.at(last, "dropped_bad_shape"), 0);
  EXPECT_GT(csv.at(last, "dropped_config_hash") + csv.at(last, "dropped_foreign_run"), 0);
  expect_steps_accounted("flood");  // and no rogue fragment in the ledger
  for (const auto* p : {l.get(), resumed.get()}) {
    const std::string log = p->log();
    std::size_t lines = 0;
    for (std::size_t at = log.find("dropped a fragment"); at != std::string::npos;
         at = log.find("dropped a fragment", at + 1)) {
      ++lines;
    }
    EXPECT_LE(lines, 9u) << log;  // 8 senders and faults, then one "more such" line
  }
}

TEST_P(DistributedTest, TwoRunsOnOneDomainDoNotMix) {
  const std::vector<std::string> sets{"actor.num_actors=1", "trainer.iterations=5"};
  auto la = learner("run_a", 180, sets);
  auto lb = learner("run_b", 180, sets);
  auto aa = actor("run_a", 180, 0, sets);
  auto ab = actor("run_b", 180, 0, sets);
  ASSERT_EQ(la->wait(30s), 0) << la->log();
  ASSERT_EQ(lb->wait(30s), 0) << lb->log();
  for (const std::string run : {"run_a", "run_b"}) {
    const auto csv = read_progress(progress(run));
    ASSERT_EQ(csv.rows.size(), 5u) << run;
    for (std::size_t i = 0; i < csv.rows.size(); ++i) {
      EXPECT_EQ(csv.at(i, "alive_actors"), 1) << run;
      EXPECT_EQ(csv.at(i, "num_fragments"), 2) << run;  // quota 2 of its single actor
      EXPECT_EQ(csv.at(i, "dropped_foreign_run") + csv.at(i, "dropped_config_hash"), 0) << run;
    }
  }
}

TEST_P(DistributedTest, SyncRunsWithTheSameSeedAreIdentical) {
  std::vector<std::vector<float>> weights;
  std::vector<std::vector<double>> rewards;
  for (const std::string run : {"repro_1", "repro_2"}) {
    std::vector<std::string> args{
        "train",  "--config", kConfig, "--actors", "2",          "--iterations",    "5",
        "--seed", "11",       "--run", run,        "--runs-dir", runs_dir_.string()};
    add_train_transport(args, 184);
    ChildProcess train(args, log_path(run));
    ASSERT_EQ(train.wait(60s), 0) << train.log();
    const auto csv = read_progress(progress(run));
    ASSERT_EQ(csv.rows.size(), 5u);
    std::vector<double> r;
    for (std::size_t i = 0; i < 5; ++i) r.push_back(csv.at(i, "episode_reward_mean"));
    rewards.push_back(r);
    const auto ckpt =
        learner::read_checkpoint((runs_dir_ / run / "checkpoints" / "latest.ckpt").string());
    weights.emplace_back(ckpt.weights().begin(), ckpt.weights().end());
  }
  EXPECT_EQ(rewards[0], rewards[1]);
  ASSERT_FALSE(weights[0].empty());
  EXPECT_EQ(weights[0], weights[1]) << "weights differ after 5 sync iterations";
}

TEST_P(DistributedTest, AsyncUsesFragmentsAtMostMaxPolicyLagOld) {
  const std::string run = "async";
  std::vector<std::string> args{"train",
                                "--config",
                                kConfig,
                                "--actors",
                                "2",
                                "--iterations",
                                "8",
                                "--set",
                                "trainer.mode=ASYNC",
                                "--set",
                                "trainer.max_policy_lag=1",
                                "--run",
                                run,
                                "--runs-dir",
                                runs_dir_.string()};
  add_train_transport(args, 188);
  ChildProcess train(args, log_path(run));
  ASSERT_EQ(train.wait(60s), 0) << train.log();
  const auto csv = read_progress(progress(run));
  ASSERT_EQ(csv.rows.size(), 8u);
  ASSERT_GE(csv.column("version_diff_avg"), 0);
  for (std::size_t i = 0; i < csv.rows.size(); ++i) {
    EXPECT_GE(csv.at(i, "version_diff_min"), 0);
    EXPECT_LE(csv.at(i, "version_diff_min"), csv.at(i, "version_diff_avg"));
    EXPECT_LE(csv.at(i, "version_diff_avg"), csv.at(i, "version_diff_max"));
    EXPECT_LE(csv.at(i, "version_diff_max"), 1);
  }
}

// A second learner of the same run (anyone on the domain can start one while
// security is off) and a forged stop: both learners and the actors report the
// second, the actors keep following the first, which trains on at its pace
// to the end of its budget, and a stop from another learner id stops nothing.
TEST_P(DistributedTest, ASecondLearnerOfTheRunIsReportedAndIgnored) {
  const std::string run = "vic";
  const std::vector<std::string> sets{"trainer.iterations=0", "trainer.time_budget_s=8"};
  auto first = learner(run, 208, sets);
  auto a0 = actor(run, 208, 0, sets);
  auto a1 = actor(run, 208, 1, sets);
  ASSERT_TRUE(wait_for_rows(progress(run), 3, 30s)) << first->log();

  const auto rogue_dir = runs_dir_ / "rogue";
  auto args = common(run, 208, {"trainer.iterations=100000"}, testing::learner_vendor(GetParam()));
  args.insert(args.begin(), "learner");
  args.insert(args.end(), {"--runs-dir", rogue_dir.string(), "--quiet"});
  ChildProcess rogue(args, log_path("rogue_learner"));
  const auto rows_when_rogue_started = read_progress(progress(run)).rows.size();

  transport::TransportOptions options;  // a forged stop from a learner id of nobody's
  options.vendor = testing::actor_vendor(GetParam());
  options.domain = testing::test_domain(208, GetParam());
  options.partition = run;
  auto t = transport::make_transport(options);
  auto control = t->make_control_writer();
  ASSERT_TRUE(control->wait_for_matched(2, 30s));
  transport::Control stop;
  stop.run_id = run;
  stop.learner_id = 0xBADBADBADULL;
  stop.command = transport::ControlCommand::stop;
  ASSERT_TRUE(control->write(stop));

  std::this_thread::sleep_for(3s);
  EXPECT_TRUE(a0->running()) << a0->log();
  EXPECT_TRUE(a1->running()) << a1->log();
  ASSERT_EQ(first->wait(60s), 0) << first->log();
  EXPECT_EQ(a0->wait(20s), 0) << a0->log();
  EXPECT_EQ(a1->wait(20s), 0) << a1->log();
  EXPECT_TRUE(rogue.running()) << rogue.log();  // it trains on nothing: no actor follows it
  rogue.kill(SIGTERM);
  rogue.wait(20s);

  const auto csv = read_progress(progress(run));
  ASSERT_FALSE(csv.rows.empty());
  const std::size_t last = csv.rows.size() - 1;
  EXPECT_GE(csv.rows.size(), rows_when_rogue_started + 10) << "the first learner slowed down";
  EXPECT_GE(csv.at(last, "time_total_s"), 7.0) << "the first learner stopped before its budget";
  EXPECT_EQ(csv.at(last, "other_learners"), 1);
  EXPECT_EQ(csv.at(last, "alive_actors"), 2);
  const auto has = [](const std::string& log, const char* text) {
    return log.find(text) != std::string::npos;
  };
  EXPECT_TRUE(has(first->log(), "a second learner of run 'vic'")) << first->log();
  EXPECT_TRUE(has(rogue.log(), "a second learner of run 'vic' is on the domain")) << rogue.log();
  EXPECT_TRUE(has(a0->log(), "a second learner of run 'vic'") ||
              has(a1->log(), "a second learner of run 'vic'"))
      << a0->log() << a1->log();
  const auto rogue_progress = rogue_dir / run / "progress.csv";
  EXPECT_TRUE(!std::filesystem::exists(rogue_progress) ||
              read_progress(rogue_progress.string()).rows.empty())
      << "the second learner trained";
}

// Ctrl-C of `swarmrl train` stops the learner and every actor, promptly.
TEST_P(DistributedTest, InterruptedTrainStopsEveryProcess) {
  const std::string run = "interrupt";
  std::vector<std::string> args{"train", "--config",     kConfig,           "--actors",
                                "2",     "--iterations", "100000",          "--run",
                                run,     "--runs-dir",   runs_dir_.string()};
  add_train_transport(args, 192);
  ChildProcess train(args, log_path(run));
  ASSERT_TRUE(wait_for_rows(progress(run), 1, 30s)) << train.log();
  train.kill(SIGINT);
  const auto code = train.wait(15s);
  ASSERT_TRUE(code.has_value()) << "train did not stop\n" << train.log();
  EXPECT_NE(*code, 0);
  // No `swarmrl learner/actor --run interrupt` is left: their pids are gone.
  const std::string log = train.log();
  EXPECT_NE(log.find("learner pid"), std::string::npos) << log;
  const int learner_pid = std::stoi(log.substr(log.find("learner pid") + 12));
  EXPECT_NE(::kill(learner_pid, 0), 0) << "learner " << learner_pid << " still alive";
}

// The binary rebuilt (the old file unlinked) while `swarmrl train` runs: the
// evaluation child after training still starts, from the running binary.
TEST(DistributedTrain, EvaluatesEvenWhenTheBinaryIsReplacedMidRun) {
  const auto dir =
      std::filesystem::temp_directory_path() / ("swarmrl_replaced_" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  const auto copy = dir / "swarmrl_copy";
  std::filesystem::copy_file(testing::swarmrl_binary(), copy);
  const std::string vendor = testing::vendors().front();
  ChildProcess train(
      {"train", "--config", kConfig, "--actors", "1", "--iterations", "0", "--set",
       "trainer.time_budget_s=3", "--run", "r", "--runs-dir", dir.string(), "--transport", vendor,
       "--domain", std::to_string(testing::test_domain(156, vendor))},
      (dir / "train.log").string(), copy.string());
  ASSERT_TRUE(wait_for_rows((dir / "r" / "progress.csv").string(), 1, 30s)) << train.log();
  std::filesystem::remove(copy);  // what a rebuild does to the old file
  ASSERT_EQ(train.wait(60s), 0) << train.log();
  EXPECT_TRUE(std::filesystem::exists(dir / "r" / "eval" / "report.json")) << train.log();
  std::filesystem::remove_all(dir);
}

INSTANTIATE_TEST_SUITE_P(Vendors, FloodTest, ::testing::ValuesIn(testing::pairings()),
                         [](const auto& info) { return testing::pairing_name(info.param); });
INSTANTIATE_TEST_SUITE_P(Vendors, DistributedTest, ::testing::ValuesIn(testing::pairings()),
                         [](const auto& info) { return testing::pairing_name(info.param); });

}  // namespace
}  // namespace swarmrl
