// bench_transport: weight broadcast latency and trajectory throughput of the
// transport interface between two processes on this host, for any pair of
// vendors (learner side --writer, actor side --reader). The reader runs in a
// forked child (forked before any DDS entity exists), reports through a pipe.
//
//   bench_transport latency    --writer V --reader V --bytes B [--samples N] [--rate HZ] [--udp-only]
//   bench_transport throughput --writer V --reader V --bytes B [--seconds S] [--udp-only]
//
// Latency: from just before Writer::write() to just after Reader::take()
// returned the sample (conversion included), one way, steady_clock (shared by
// all processes of a host). Prints NAME: VALUE lines.
#include <sys/wait.h>
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <iostream>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "runtime/transport/transport.h"

namespace {

using namespace std::chrono_literals;
using swarmrl::transport::TransportOptions;

struct Settings {
  std::string mode;
  std::string writer = "fastdds";
  std::string reader = "fastdds";
  long long bytes = 800'000;
  int samples = 50;
  double rate_hz = 10;
  double seconds = 5;
  bool udp_only = false;
  int domain = 230;
};

std::int64_t now_ns() {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::steady_clock::now().time_since_epoch())
      .count();
}

TransportOptions options(const Settings& s, const std::string& vendor, const char* role) {
  TransportOptions o;
  o.vendor = vendor;
  o.domain = s.domain;
  o.participant_name = std::string("bench_") + role;
  if (s.udp_only) o.shared_memory = false;
  o.max_blocking = 2000ms;
  return o;
}

double percentile(std::vector<double> v, double p) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  const auto i = static_cast<std::size_t>(p * double(v.size() - 1) + 0.5);
  return v[std::min(i, v.size() - 1)];
}

// Child: the actor side. Returns the report text.
std::string run_reader(const Settings& s, const std::string& partition) {
  auto o = options(s, s.reader, "reader");
  o.partition = partition;
  auto t = swarmrl::transport::make_transport(o);
  std::ostringstream out;
  if (s.mode == "latency") {
    auto reader = t->make_weights_reader();
    std::vector<double> ms;
    swarmrl::transport::PolicyWeights w;
    while (static_cast<int>(ms.size()) < s.samples && reader->take(w, 15s)) {
      const std::int64_t arrived = now_ns();
      if (w.policy_version == 0) continue;  // warm-up sample
      ms.push_back(double(arrived - static_cast<std::int64_t>(w.iteration)) / 1e6);
    }
    out << "received: " << ms.size() << "\n"
        << "latency_p50_ms: " << percentile(ms, 0.50) << "\n"
        << "latency_p99_ms: " << percentile(ms, 0.99) << "\n"
        << "latency_max_ms: " << percentile(ms, 1.0) << "\n";
  } else {
    auto reader = t->make_trajectory_reader();
    swarmrl::transport::TrajectoryFragment f;
    long long bytes = 0;
    long long count = 0;
    std::int64_t first = 0;
    std::int64_t last = 0;
    while (reader->take(f, count == 0 ? 15000ms : 1000ms)) {
      last = now_ns();
      if (count == 0) first = last;
      ++count;
      if (count > 1) bytes += static_cast<long long>(f.obs.size() * sizeof(float));
    }
    const double secs = double(last - first) / 1e9;
    out << "fragments: " << count << "\n"
        << "seconds: " << secs << "\n"
        << "throughput_MBps: " << (secs > 0 ? double(bytes) / 1e6 / secs : 0) << "\n";
  }
  return out.str();
}

void run_writer(const Settings& s, const std::string& partition) {
  auto o = options(s, s.writer, "writer");
  o.partition = partition;
  auto t = swarmrl::transport::make_transport(o);
  if (s.mode == "latency") {
    auto writer = t->make_weights_writer();
    if (!writer->wait_for_matched(1, 20s)) throw std::runtime_error("no reader matched");
    swarmrl::transport::PolicyWeights w;
    w.run_id = partition;
    w.params.assign(static_cast<std::size_t>(s.bytes / 4), 0.5f);
    w.policy_version = 0;  // warm-up: TRANSIENT_LOCAL, settles both ends
    w.iteration = static_cast<std::uint64_t>(now_ns());
    writer->write(w);
    std::this_thread::sleep_for(500ms);
    const auto period = std::chrono::duration<double>(1.0 / s.rate_hz);
    for (int i = 1; i <= s.samples; ++i) {
      w.policy_version = static_cast<std::uint64_t>(i);
      w.params[0] = float(i);
      w.iteration = static_cast<std::uint64_t>(now_ns());
      if (!writer->write(w)) std::cerr << "write " << i << " refused\n";
      std::this_thread::sleep_for(period);
    }
  } else {
    auto writer = t->make_trajectory_writer();
    if (!writer->wait_for_matched(1, 20s)) throw std::runtime_error("no reader matched");
    std::this_thread::sleep_for(500ms);
    swarmrl::transport::TrajectoryFragment f;
    f.run_id = partition;
    f.obs.assign(static_cast<std::size_t>(s.bytes / 4), 1.0f);
    const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(s.seconds);
    std::uint64_t seq = 0;
    while (std::chrono::steady_clock::now() < end) {
      f.fragment_seq = seq++;
      writer->write(f);  // blocks on back-pressure
    }
  }
  std::this_thread::sleep_for(300ms);
}

}  // namespace

int main(int argc, char** argv) {
  Settings s;
  CLI::App app{"swarmrl transport benchmark: two processes on this host"};
  app.add_option("mode", s.mode, "latency | throughput")->required()->check(CLI::IsMember({"latency", "throughput"}));
  app.add_option("--writer", s.writer, "vendor of the writing process (learner / actor side)");
  app.add_option("--reader", s.reader, "vendor of the reading process");
  app.add_option("--bytes", s.bytes, "payload bytes per sample (weights params / fragment obs)")
      ->check(CLI::Range(4LL, 64LL * 1024 * 1024));
  app.add_option("--samples", s.samples, "latency: samples measured")->check(CLI::Range(1, 100000));
  app.add_option("--rate", s.rate_hz, "latency: samples per second")->check(CLI::Range(0.1, 10000.0));
  app.add_option("--seconds", s.seconds, "throughput: seconds of writing")->check(CLI::Range(0.1, 600.0));
  app.add_flag("--udp-only", s.udp_only, "no shared memory (Fast DDS); Cyclone always uses UDP");
  app.add_option("--domain", s.domain, "DDS domain id")->check(CLI::Range(0, 232));
  CLI11_PARSE(app, argc, argv);

  const std::string partition = "bench_transport_" + std::to_string(::getpid());
  int fds[2];
  if (::pipe(fds) != 0) return 1;
  const pid_t child = ::fork();
  if (child == 0) {
    ::close(fds[0]);
    std::string report;
    try {
      report = run_reader(s, partition);
    } catch (const std::exception& e) {
      report = std::string("error: ") + e.what() + "\n";
    }
    (void)!::write(fds[1], report.data(), report.size());
    ::close(fds[1]);
    ::_exit(0);
  }
  ::close(fds[1]);
  try {
    run_writer(s, partition);
  } catch (const std::exception& e) {
    std::cerr << "bench_transport: error: " << e.what() << "\n";
  }
  std::string report;
  char buf[4096];
  for (ssize_t n; (n = ::read(fds[0], buf, sizeof buf)) > 0;) report.append(buf, static_cast<std::size_t>(n));
  int status = 0;
  ::waitpid(child, &status, 0);
  std::cout << "mode: " << s.mode << "\nwriter: " << s.writer << "\nreader: " << s.reader
            << "\ntransport: " << (s.udp_only ? "udp" : "default") << "\nbytes: " << s.bytes << "\n"
            << report;
  return report.rfind("error:", 0) == 0 ? 1 : 0;
}
