// DDS-Security end to end, real processes on loopback with the certificates
// of `swarmrl security init` (domains 40..63, one base per test, 4 apart):
// a secure run trains over each vendor and both mixed swarms; participants
// without credentials or with another CA's see and inject nothing; an
// actor's identity cannot publish weights; bad security files end a process
// with one message naming the file, before it made anything.
#include <gtest/gtest.h>

#include <filesystem>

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

// `swarmrl security init --dir DIR --actors N`, asserting it succeeded.
void init_swarm(const fs::path& dir, int actors) {
  const auto r = testing::run_swarmrl("security init --dir " + dir.string() + " --actors " +
                                      std::to_string(actors) + " 2>&1");
  ASSERT_EQ(r.exit_code, 0) << r.output;
}

// Param: a vendor or a pairing "LEARNER+ACTORS" (dds_test_util.h).
class SecureSwarm : public ::testing::TestWithParam<std::string> {
 protected:
  void SetUp() override { init_swarm(swarm_, 2); }

  std::vector<std::string> common(const std::string& run, int base,
                                  const std::vector<std::string>& sets,
                                  const std::string& vendor) const {
    std::vector<std::string> args{
        "--config",    testing::kTinyConfig,
        "--run",       run,
        "--transport", vendor,
        "--domain",    std::to_string(testing::test_domain(base, GetParam())),
        "--security",  swarm_.string()};
    for (const auto& s : sets) args.insert(args.end(), {"--set", s});
    return args;
  }
  std::unique_ptr<ChildProcess> learner(const std::string& run, int base,
                                        const std::vector<std::string>& sets) {
    return testing::spawn_role("learner",
                               common(run, base, sets, testing::learner_vendor(GetParam())),
                               {"--runs-dir", runs_.string(), "--quiet"},
                               (scratch_.path() / (run + "_learner.log")).string());
  }
  std::unique_ptr<ChildProcess> actor(const std::string& run, int base, int id,
                                      const std::vector<std::string>& sets) {
    return testing::spawn_role(
        "actor", common(run, base, sets, testing::actor_vendor(GetParam())),
        {"--actor-id", std::to_string(id)},
        (scratch_.path() / (run + "_actor" + std::to_string(id) + ".log")).string());
  }
  // An in-test participant on the run's domain and partition, of the actors' vendor.
  transport::TransportOptions participant(const std::string& run, int base) const {
    transport::TransportOptions o;
    o.vendor = testing::actor_vendor(GetParam());
    o.domain = testing::test_domain(base, GetParam());
    o.partition = run;
    o.loopback_only = true;
    return o;
  }
  std::string progress(const std::string& run) const {
    return (runs_ / run / "progress.csv").string();
  }

  testing::ScratchDir scratch_{"sec", /*keep_on_failure=*/true};
  const fs::path swarm_ = scratch_.path() / "swarm";
  const fs::path runs_ = scratch_.path() / "runs";
};

class SecureTraining : public SecureSwarm {};

TEST_P(SecureTraining, LearnerAndTwoActorsTrainThreeIterations) {
  auto l = learner("secure", 40, {});
  auto a0 = actor("secure", 40, 0, {});
  auto a1 = actor("secure", 40, 1, {});
  ASSERT_EQ(l->wait(60s), 0) << l->log();
  const auto csv = testing::read_progress(progress("secure"));
  ASSERT_EQ(csv.rows.size(), 3u);
  for (std::size_t i = 0; i < 3; ++i) {
    EXPECT_EQ(csv.at(i, "num_fragments"), 2);  // one per actor: both authenticated
    EXPECT_EQ(csv.at(i, "alive_actors"), 2);
  }
  EXPECT_EQ(a0->wait(20s), 0) << a0->log();  // the stop reached them (encrypted, keyed)
  EXPECT_EQ(a1->wait(20s), 0) << a1->log();
}

INSTANTIATE_TEST_SUITE_P(Pairings, SecureTraining, ::testing::ValuesIn(testing::pairings()),
                         [](const auto& info) { return testing::pairing_name(info.param); });

class SecureIsolation : public SecureSwarm {};

// Takes whatever arrives within `window`; the count of samples.
template <class Reader, class Msg>
int drain(Reader& reader, Msg& sample, std::chrono::milliseconds window) {
  int n = 0;
  const auto deadline = std::chrono::steady_clock::now() + window;
  while (std::chrono::steady_clock::now() < deadline) {
    if (reader.take(sample, 20ms)) ++n;
  }
  return n;
}

// An unauthenticated participant and one holding a certificate of another
// CA (a swarm of its own, made by security init) join the run's domain and
// partition while it trains: they read nothing, their trajectory writers
// match no reader, and the learner never counts a fragment of theirs.
TEST_P(SecureIsolation, ParticipantsWithoutCredentialsOrWithAnotherCaSeeAndInjectNothing) {
  const std::vector<std::string> sets{"trainer.iterations=100000"};  // trains until stopped
  auto l = learner("guarded", 44, sets);
  auto a0 = actor("guarded", 44, 0, sets);
  auto a1 = actor("guarded", 44, 1, sets);
  ASSERT_TRUE(testing::wait_for_rows(progress("guarded"), 1, 60s)) << l->log();

  const fs::path other = scratch_.path() / "other_swarm";
  init_swarm(other, 1);
  auto plain = participant("guarded", 44);
  auto foreign = participant("guarded", 44);
  foreign.security_dir = other.string();
  foreign.security_identity = "actor-0";
  for (const auto& options : {plain, foreign}) {
    SCOPED_TRACE(options.security_dir.empty() ? "unauthenticated" : "another CA");
    const bool unauthenticated = options.security_dir.empty();
    auto t = transport::make_transport(options);
    auto weights = t->make_weights_reader();
    auto fragments = t->make_trajectory_writer();
    transport::TrajectoryFragment bogus;
    bogus.run_id = "guarded";  // would count as dropped_config_hash if it arrived
    bogus.config_hash = 1;
    bogus.actor_id = 77;
    for (int i = 0; i < 5; ++i) fragments->write(bogus);
    transport::PolicyWeights w;
    transport::ActorStatus s;
    transport::TrainingProgress p;
    EXPECT_EQ(drain(*weights, w, 1500ms), 0);
    if (unauthenticated) {  // the other swarm's actor-0 may not read these even in its own swarm
      auto status = t->make_actor_status_reader();
      auto progress_reader = t->make_progress_reader();
      EXPECT_EQ(drain(*status, s, 500ms), 0);
      EXPECT_EQ(drain(*progress_reader, p, 500ms), 0);
    }
    EXPECT_EQ(fragments->matched(), 0);
    EXPECT_EQ(weights->matched(), 0);
  }
  // A monitor process of the other swarm tries too: the failed handshakes
  // its vendor reports reach the outputs only as our summary.
  const auto monitor = testing::run_shell("timeout 5 " SWARMRL_BINARY_DIR
                                          "/bin/swarmrl monitor --run guarded --transport " +
                                          testing::actor_vendor(GetParam()) + " --domain " +
                                          std::to_string(testing::test_domain(44, GetParam())) +
                                          " --security " + other.string() + " 2>&1");
  ASSERT_TRUE(l->running()) << "the run ended before the intruders were checked\n" << l->log();
  l->kill(SIGTERM);  // a clean stop: exit 0
  ASSERT_EQ(l->wait(30s), 0) << l->log();
  const auto csv = testing::read_progress(progress("guarded"));
  ASSERT_GE(csv.rows.size(), 2u);
  const std::size_t last = csv.rows.size() - 1;
  EXPECT_EQ(csv.at(last, "dropped_config_hash"), 0);
  EXPECT_EQ(csv.at(last, "dropped_foreign_run") + csv.at(last, "dropped_bad_shape"), 0);
  EXPECT_EQ(csv.at(last, "alive_actors"), 2);
  // The vendors' own handshake and access-control lines reach no process's
  // output, only our summary of them. (Which side logs a failed handshake
  // depends on who initiates it, by GUID; measured: the other swarm's Cyclone
  // monitor always does, Fast DDS logs none at its default verbosity.)
  for (const std::string& log : {l->log(), a0->log(), a1->log(), monitor.output}) {
    for (const char* raw : {"[SECURITY", "Begin handshake", "dds_", "fsm:"}) {
      EXPECT_EQ(log.find(raw), std::string::npos) << raw << " in\n" << log;
    }
  }
  // Cyclone logs the failed handshake on the side that begins it, the one
  // whose GUID compares lower: the monitor or a process of the run, by the
  // fresh certificates' subjects. Our summary stands in that one's output.
  if (testing::actor_vendor(GetParam()) == "cyclonedds") {
    const std::string summary = ": DDS-Security: a participant failed authentication";
    const std::string all = l->log() + a0->log() + a1->log() + monitor.output;
    EXPECT_NE(all.find(summary), std::string::npos) << all;
  }
}

// An actor's identity (actor-2, added with security add-actor) may read
// weights but not write them: access control refuses the writer, and the
// run trains on undisturbed.
TEST_P(SecureIsolation, AnActorIdentityCannotPublishWeights) {
  const auto added = testing::run_swarmrl("security add-actor --dir " + swarm_.string() + " 2>&1");
  ASSERT_EQ(added.exit_code, 0) << added.output;
  ASSERT_NE(added.output.find("actor-2"), std::string::npos) << added.output;
  const std::vector<std::string> sets{"trainer.iterations=100000"};
  auto l = learner("weights_guard", 48, sets);
  auto a0 = actor("weights_guard", 48, 0, sets);
  auto a1 = actor("weights_guard", 48, 1, sets);
  ASSERT_TRUE(testing::wait_for_rows(progress("weights_guard"), 1, 60s)) << l->log();
  auto rogue = participant("weights_guard", 48);
  rogue.security_dir = swarm_.string();
  rogue.security_identity = "actor-2";
  auto t = transport::make_transport(rogue);
  auto reader = t->make_weights_reader();  // allowed: actors read weights
  try {
    auto writer = t->make_weights_writer();
    FAIL() << "an actor identity created a weights writer";
  } catch (const transport::TransportError& e) {
    EXPECT_NE(std::string(e.what()).find("swarmrl/weights"), std::string::npos) << e.what();
  }
  const auto rows = testing::read_progress(progress("weights_guard")).rows.size();
  ASSERT_TRUE(testing::wait_for_rows(progress("weights_guard"), rows + 3, 30s))
      << "training stalled\n"
      << l->log();
  l->kill(SIGTERM);
  ASSERT_EQ(l->wait(30s), 0) << l->log();
  const auto csv = testing::read_progress(progress("weights_guard"));
  EXPECT_EQ(csv.at(csv.rows.size() - 1, "alive_actors"), 2);
}

INSTANTIATE_TEST_SUITE_P(Vendors, SecureIsolation, ::testing::ValuesIn(testing::vendors()),
                         [](const auto& info) { return info.param; });

class SecurityFileErrors : public SecureSwarm {
 protected:
  // A learner with the swarm as it is now: must exit 1 within seconds with
  // one line naming `file` and `why`, having made no run directory.
  void expect_refused(const fs::path& file, const std::string& why) {
    auto l = learner("refused", 52, {});
    ASSERT_EQ(l->wait(20s), 1) << l->log();
    const std::string log = l->log();
    EXPECT_NE(log.find("swarmrl learner: error: security: " + file.string()), std::string::npos)
        << log;
    EXPECT_NE(log.find(why), std::string::npos) << log;
    EXPECT_EQ(std::count(log.begin(), log.end(), '\n'), 1) << "nothing but the message:\n" << log;
    EXPECT_FALSE(fs::exists(runs_ / "refused")) << "the learner made its run directory";
  }
  fs::path learner_file(const std::string& name) const {
    return swarm_ / "learner" / (name + "-" + testing::learner_vendor(GetParam()) + ".p7s");
  }
  fs::path learner_cert() const {
    return swarm_ / "learner" / ("cert-" + testing::learner_vendor(GetParam()) + ".pem");
  }
};

TEST_P(SecurityFileErrors, TamperedPermissionsEndTheLearnerWithAClearError) {
  std::string text = testing::slurp(learner_file("permissions"));
  const auto at = text.find("<publish><topics>");
  ASSERT_NE(at, std::string::npos);
  text.insert(at + 17, "<topic>swarmrl/trajectories</topic>");  // the learner grants itself a topic
  testing::spit(learner_file("permissions"), text);
  expect_refused(learner_file("permissions"),
                 "signature does not verify against the permissions CA");
}

TEST_P(SecurityFileErrors, MissingExpiredMismatchedAndUnsignedFilesAreEachNamed) {
  const fs::path cert = learner_cert();
  const std::string good_cert = testing::slurp(cert);
  fs::remove(cert);
  expect_refused(cert, "missing");

  // Expired: the learner's own key, certified by the swarm's CA until yesterday.
  const auto r =
      testing::run_shell("openssl req -new -key " + (swarm_ / "learner" / "key.pem").string() +
                         " -subj /O=swarmrl/CN=learner 2>/dev/null | openssl x509 -req -CA " +
                         (swarm_ / "identity_ca.pem").string() + " -CAkey " +
                         (swarm_ / "ca" / "identity_ca_key.pem").string() + " -days -1 -out " +
                         cert.string() + " 2>&1");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  expect_refused(cert, "certificate expired on");
  testing::spit(cert, good_cert);

  const fs::path key = swarm_ / "learner" / "key.pem";
  const std::string good_key = testing::slurp(key);
  fs::copy_file(swarm_ / "actor-0" / "key.pem", key, fs::copy_options::overwrite_existing);
  expect_refused(key, "not the private key of");
  testing::spit(key, good_key);

  const fs::path governance = swarm_ / "governance.p7s";
  testing::spit(governance, testing::slurp(swarm_ / "governance.xml"));
  expect_refused(governance, "not an S/MIME signed document");
}

INSTANTIATE_TEST_SUITE_P(Vendors, SecurityFileErrors, ::testing::ValuesIn(testing::vendors()),
                         [](const auto& info) { return info.param; });

}  // namespace
}  // namespace swarmrl
