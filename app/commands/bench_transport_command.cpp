// `swarmrl bench transport`: weights broadcast latency (p50/p99, 0.8 MB and
// 8 MB, over shared memory alone and over UDPv4 alone) and trajectory
// throughput (MB/s), between this process and a child `--echo` process of
// the same binary on this host (two processes, so the vendor's intraprocess
// shortcut is not measured). Latency is the time from write() until the
// child's small acknowledgement (a Control sample) is back: one delivery of
// the large sample plus one small-message hop. With --security every case
// runs again with DDS-Security on (a fresh swarm directory of its own, the
// governance of --protection), its lines prefixed "secure_".
#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <cstdio>
#include <memory>
#include <stdexcept>
#include <thread>
#include <vector>

#include "app/commands.h"
#include "app/percentile.h"
#include "app/transport_flags.h"
#include "runtime/training/distributed_train.h"
#include "runtime/security/documents.h"
#include "runtime/security/security_dir.h"
#include "runtime/transport/transport.h"
#include "runtime/transport/weights_checksum.h"

extern char** environ;

namespace swarmrl::cli {

namespace {

using Clock = std::chrono::steady_clock;
using namespace std::chrono_literals;

struct BenchOptions {
  std::string vendor = "fastdds";
  int domain = 231;
  int samples = 20;
  double seconds = 3;
  // --echo child role
  bool echo = false;
  std::string mode = "weights";  // weights | trajectories
  std::string link = "shm";      // shm | udp
  std::string run = "bench";
  // DDS-Security: compare secured beside unsecured; the directory and this
  // end's identity (the bench makes both).
  bool compare_security = false;
  std::string protection = "data";
  std::string security_dir;
  std::string identity = "bench-a";
};

// The label prefix of a case: "secure_" with security on.
const char* prefix(const BenchOptions& o) { return o.security_dir.empty() ? "" : "secure_"; }

transport::TransportOptions bench_transport(const BenchOptions& o) {
  transport::TransportOptions t;
  t.vendor = o.vendor;
  t.domain = o.domain;
  t.partition = o.run;
  t.shared_memory = o.link == "shm";
  t.udp = o.link == "udp";
  t.trajectory_history_depth = 8;
  t.security_dir = o.security_dir;
  t.security_identity = o.identity;
  return t;
}

// The child: acknowledges every weights sample (seq = policy_version) or
// counts trajectory fragments (seq = fragments received so far).
int run_echo(const BenchOptions& o) {
  auto t = transport::make_transport(bench_transport(o));
  auto ack = t->make_control_writer();
  const auto deadline = Clock::now() + 120s;
  transport::Control c;
  c.run_id = o.run;
  c.learner_id = 1;  // a sender id (0 is none: not admitted, runtime/transport/admission.h)
  if (o.mode == "weights") {
    auto reader = t->make_weights_reader();
    transport::PolicyWeights w;
    while (Clock::now() < deadline) {
      if (!reader->take(w, 500ms)) continue;
      if (w.iteration == 0) break;  // end marker
      c.seq = w.policy_version;
      ack->write(c);
    }
  } else {
    auto reader = t->make_trajectory_reader();
    transport::TrajectoryFragment f;
    while (Clock::now() < deadline) {
      if (!reader->take(f, 500ms)) continue;
      if (f.fragment_seq == 0) break;  // end marker
      ++c.seq;
      ack->write(c);
    }
  }
  return 0;
}

class EchoChild {
 public:
  EchoChild(const BenchOptions& o, const std::string& mode) {
    std::vector<std::string> args{process::self_executable(), "bench", "transport", "--echo",
                                  "--mode", mode, "--link", o.link, "--transport", o.vendor,
                                  "--domain", std::to_string(o.domain), "--run", o.run};
    if (!o.security_dir.empty()) {
      args.insert(args.end(), {"--security-dir", o.security_dir, "--identity", "bench-b"});
    }
    std::vector<char*> argv;
    for (auto& a : args) argv.push_back(a.data());
    argv.push_back(nullptr);
    if (posix_spawn(&pid_, argv[0], nullptr, nullptr, argv.data(), environ) != 0) {
      throw std::runtime_error("bench transport: cannot start the echo process");
    }
  }
  ~EchoChild() {
    const auto deadline = Clock::now() + 3s;
    int status = 0;
    while (::waitpid(pid_, &status, WNOHANG) == 0) {
      if (Clock::now() > deadline) {
        ::kill(pid_, SIGKILL);
        ::waitpid(pid_, &status, 0);
        break;
      }
      std::this_thread::sleep_for(10ms);
    }
  }

 private:
  pid_t pid_ = -1;
};

bool wait_ack(transport::Reader<transport::Control>& acks, std::uint64_t seq, std::chrono::milliseconds timeout) {
  const auto deadline = Clock::now() + timeout;
  transport::Control c;
  while (Clock::now() < deadline) {
    if (acks.take(c, 20ms) && c.seq >= seq) return true;
  }
  return false;
}

// This process's end of one case: the writer of the measured topic and the
// reader of the echo child's acknowledgements, both matched with the child.
// Members in that order: the child is waited for first, before the endpoints
// and the participant (one Transport) go.
template <class Msg>
struct BenchEnd {
  using MakeWriter =
      std::unique_ptr<transport::Writer<Msg>> (transport::Transport::*)(const std::string&);

  BenchEnd(const BenchOptions& o, const std::string& mode, MakeWriter make_writer)
      : participant(transport::make_transport(bench_transport(o))),
        writer(((*participant).*make_writer)({})),  // the run's partition
        acks(participant->make_control_reader()),
        child(o, mode) {
    if (!writer->wait_for_matched(1, 20s) || !acks->wait_for_matched(1, 20s)) {
      throw std::runtime_error("bench transport: the echo process did not match");
    }
  }

  std::unique_ptr<transport::Transport> participant;
  std::unique_ptr<transport::Writer<Msg>> writer;
  std::unique_ptr<transport::Reader<transport::Control>> acks;
  EchoChild child;
};

void bench_weights(BenchOptions o, std::size_t floats, const char* label) {
  o.run = "bench_w_" + std::to_string(::getpid()) + "_" + o.link + "_" + std::to_string(floats);
  BenchEnd<transport::PolicyWeights> end(o, "weights", &transport::Transport::make_weights_writer);
  auto& writer = end.writer;
  transport::PolicyWeights w;
  w.run_id = o.run;
  w.learner_id = 1;
  w.params.assign(floats, 0.5f);
  std::vector<double> ms;
  for (int i = 1; i <= o.samples + 2; ++i) {  // 2 warm-up samples
    w.policy_version = static_cast<std::uint64_t>(i);
    w.iteration = 1;
    w.params[0] = static_cast<float>(i);
    w.checksum = transport::weights_checksum(w.params);  // a learner's, before the clock starts
    const auto t0 = Clock::now();
    if (!writer->write(w) || !wait_ack(*end.acks, w.policy_version, 20s)) {
      throw std::runtime_error(std::string("bench transport: weights ") + label + " not acknowledged");
    }
    if (i > 2) ms.push_back(std::chrono::duration<double, std::milli>(Clock::now() - t0).count());
  }
  w.iteration = 0;  // end marker
  writer->write(w);
  std::printf("%sweights_latency_%s_%s_p50_ms: %.2f\n", prefix(o), label, o.link.c_str(), percentile(ms, 0.5));
  std::printf("%sweights_latency_%s_%s_p99_ms: %.2f\n", prefix(o), label, o.link.c_str(), percentile(ms, 0.99));
  std::fflush(stdout);
}

void bench_trajectories(BenchOptions o) {
  o.run = "bench_t_" + std::to_string(::getpid()) + "_" + o.link;
  BenchEnd<transport::TrajectoryFragment> end(o, "trajectories",
                                              &transport::Transport::make_trajectory_writer);
  auto& writer = end.writer;
  // A fragment of the paper config: 8 envs x 50 steps x 2 UAVs, obs 135, 4 actions.
  transport::TrajectoryFragment f;
  f.run_id = o.run;
  const std::size_t n = 800;
  f.obs.assign(n * 135, 0.5f);
  f.logits.assign(n * 4, 0.f);
  f.actions.assign(n, 0);
  f.rewards.assign(n, 0.f);
  f.logp.assign(n, 0.f);
  f.values.assign(n, 0.f);
  f.terminated.assign(n, 0);
  f.truncated.assign(n, 0);
  f.bootstrap_values.assign(n, 0.f);
  const double bytes = static_cast<double>((f.obs.size() + f.logits.size() + 5 * n) * 4 + 2 * n);
  std::uint64_t sent = 0;
  const auto t0 = Clock::now();
  while (std::chrono::duration<double>(Clock::now() - t0).count() < o.seconds) {
    f.fragment_seq = sent + 1;
    if (writer->write(f)) ++sent;
  }
  if (!wait_ack(*end.acks, sent, 30s))
    throw std::runtime_error("bench transport: fragments not all acknowledged");
  const double s = std::chrono::duration<double>(Clock::now() - t0).count();
  f.fragment_seq = 0;
  writer->write(f);
  std::printf("trajectory_fragment_bytes: %.0f\n", bytes);
  std::printf("%strajectory_throughput_%s_MB_per_s: %.1f\n", prefix(o), o.link.c_str(),
              bytes * static_cast<double>(sent) / s / 1e6);
  std::fflush(stdout);
}

}  // namespace

Command add_bench_transport_command(CLI::App& bench) {
  auto o = std::make_shared<BenchOptions>();
  Command command = make_command(bench, "transport", "DDS weights latency (0.8/8 MB, SHM/UDP) and trajectory throughput");
  CLI::App& app = *command.app;
  app.add_option("--transport", o->vendor, "DDS vendor")->check(CLI::IsMember({"fastdds", "cyclonedds"}));
  CLI::Option* domain =
      app.add_option("--domain", o->domain, "DDS domain id (a quiet one; 229 with --security)")->check(CLI::Range(0, 232));
  app.add_option("--samples", o->samples, "Weights samples per case")->check(CLI::Range(3, 10000));
  app.add_option("--seconds", o->seconds, "Seconds of trajectory streaming per link")->check(CLI::PositiveNumber);
  app.add_flag("--echo", o->echo, "(internal) run as the echo process");
  app.add_option("--mode", o->mode, "(internal) echo: weights | trajectories")
      ->check(CLI::IsMember({"weights", "trajectories"}));
  app.add_option("--link", o->link, "(internal) echo: shm | udp")->check(CLI::IsMember({"shm", "udp"}));
  app.add_option("--run", o->run, "(internal) echo: partition");
  app.add_flag("--security", o->compare_security,
               "Run every case again with DDS-Security on (a swarm directory made for the bench)");
  app.add_option("--protection", o->protection, "With --security: the governance's protection (data | full)")
      ->check(CLI::IsMember({"data", "full"}));
  app.add_option("--security-dir", o->security_dir, "(internal) echo: security directory");
  app.add_option("--identity", o->identity, "(internal) echo: identity in it");
  command.run = [o, domain] {
    if (o->echo) return run_echo(*o);
    if (o->compare_security && domain->count() == 0) o->domain = 229;  // secured domains end at 230
    std::printf("vendor: %s\n", o->vendor.c_str());
    std::vector<std::string> dirs{""};
    if (o->compare_security) {
      if (o->domain > security::kMaxSecureDomain) {
        throw std::invalid_argument("bench transport --security: --domain " + std::to_string(o->domain) +
                                    "; expected 0.." + std::to_string(security::kMaxSecureDomain));
      }
      security::InitOptions init;
      init.dir = std::filesystem::temp_directory_path() / ("swarmrl_bench_security_" + std::to_string(::getpid()));
      init.actors = 0;
      init.protection = security::parse_protection(o->protection);
      init.extra_identities = {"bench-a", "bench-b"};
      security::init_security_dir(init);
      std::printf("security: %s protection\n", o->protection.c_str());
      dirs.push_back(init.dir);
    }
    for (const std::string link : {"shm", "udp"}) {
      for (const auto& dir : dirs) {  // unsecured, then secured, one after the other
        BenchOptions b = *o;
        b.link = link;
        b.security_dir = dir;
        bench_weights(b, 200'000, "0.8MB");
        bench_weights(b, 2'100'000, "8MB");
        bench_trajectories(b);
      }
    }
    if (dirs.size() > 1) std::filesystem::remove_all(dirs.back());
    return 0;
  };
  return command;
}

}  // namespace swarmrl::cli
