#include "runtime/chaos/flood.h"

#include <chrono>
#include <memory>
#include <optional>
#include <thread>

#include "runtime/chaos/random_message.h"
#include "runtime/chaos/rtps_garbage.h"
#include "runtime/training/fragment_codec.h"

namespace swarmrl::chaos {

namespace {

using Clock = std::chrono::steady_clock;

// The run header of the run's own weights, once heard.
struct Heard {
  std::string run_id;
  std::uint64_t config_hash = 0;
  std::uint64_t policy_version = 0;
  std::uint64_t learner_id = 0;
};

class Flood {
 public:
  // The garbage sender first: a bad host is refused before any DDS entity exists.
  explicit Flood(const FloodSettings& s)
      : settings_(s),
        fill_(s.seed, s.max_elements),
        garbage_(s.garbage_hosts.empty()
                     ? nullptr
                     : std::make_unique<RtpsGarbage>(s.garbage_hosts, s.transport.domain,
                                                     s.seed ^ 0x6A5BA6EULL)),
        transport_(make(s)) {
    auto& t = *transport_;
    weights_ = t.make_weights_writer();
    fragments_ = t.make_trajectory_writer();
    statuses_ = t.make_actor_status_writer();
    progress_ = t.make_progress_writer();
    control_ = t.make_control_writer();
    run_weights_ = t.make_weights_reader();
    if (!s.mission.empty()) {
      states_ = t.make_mission_state_writer(s.mission);
      for (int i = 0; i < s.mission_uavs; ++i) {
        commands_.push_back(t.make_uav_command_writer(transport::uav_partition(s.mission, i)));
        health_.push_back(t.make_uav_health_writer(transport::uav_partition(s.mission, i)));
      }
    }
  }

  FloodCounts run(const std::atomic<bool>& stop) {
    const auto period = std::chrono::duration_cast<Clock::duration>(
        std::chrono::duration<double>(1.0 / settings_.rate_hz));
    const auto end = Clock::now() + std::chrono::duration_cast<Clock::duration>(
                                        std::chrono::duration<double>(settings_.seconds));
    auto next = Clock::now();
    while (!stop.load() && (settings_.seconds <= 0 || Clock::now() < end)) {
      listen();
      round();
      if (garbage_) counts_.datagrams += static_cast<std::uint64_t>(garbage_->send_round());
      next += period;
      const auto now = Clock::now();
      if (next > now) {
        std::this_thread::sleep_until(next);
      } else {
        next = now;  // behind: no burst to catch up
      }
    }
    return counts_;
  }

 private:
  static std::unique_ptr<transport::Transport> make(const FloodSettings& s) {
    transport::TransportOptions t = s.transport;
    t.max_blocking = std::chrono::milliseconds(5);  // a flooder does not wait for readers
    return transport::make_transport(t);
  }

  void listen() {
    transport::PolicyWeights w;
    while (run_weights_->take(w, std::chrono::milliseconds(0))) {
      // Its own samples come back too; theirs are the ones that check out.
      if (w.run_id != settings_.transport.partition ||
          w.checksum != process::weights_checksum(w.params)) {
        continue;
      }
      heard_ = Heard{w.run_id, w.config_hash, w.policy_version, w.learner_id};
      counts_.heard_run = true;
    }
  }

  // One sample on every topic.
  void round() {
    emit(*weights_, [](transport::PolicyWeights& w) {
      // A checksum that cannot match: never usable weights.
      w.checksum = process::weights_checksum(w.params) ^ 1u;
    });
    emit(*fragments_, [](transport::TrajectoryFragment& f) {
      // One reward more or less than actions: never a fragment of the right shape.
      if (f.rewards.size() == f.actions.size()) f.rewards.push_back(0.0f);
    });
    emit(*statuses_, [](transport::ActorStatus&) {});
    emit(*progress_, [](transport::TrainingProgress&) {});
    emit(*control_, [this](transport::Control& c) {
      // Never the run's learner: a forged stop of the leader is not "wrong"
      // but an impersonation, which only DDS-Security keeps out.
      if (heard_ && c.learner_id == heard_->learner_id) c.learner_id ^= 1u;
    });
    if (states_) emit(*states_, [](transport::MissionState&) {});
    for (auto& w : commands_) emit(*w, [](transport::UavCommand&) {});
    for (auto& w : health_) emit(*w, [](transport::UavHealth&) {});
  }

  template <class Message, class FixUp>
  void emit(transport::Writer<Message>& writer, FixUp fix_up) {
    Message m;
    fill_.fill(m);
    stamp(m);
    fix_up(m);
    if (writer.write(m)) {
      ++counts_.written;
    } else {
      ++counts_.write_failures;
    }
  }

  // Half the samples carry the run's own header (they pass the run and
  // config checks and meet the deeper ones); the rest this run's name.
  template <class Message>
  void stamp(Message& m) {
    if (heard_ && fill_.chance(0.5)) {
      m.run_id = heard_->run_id;
      m.config_hash = heard_->config_hash;
      m.policy_version = heard_->policy_version + fill_.rng().uniform_int(3) - 1;
      if (fill_.chance(0.5)) m.learner_id = heard_->learner_id;
      ++counts_.mimicked;
    } else if (fill_.chance(0.9)) {
      m.run_id = settings_.transport.partition;
    }
  }

  FloodSettings settings_;
  RandomFill fill_;
  std::unique_ptr<RtpsGarbage> garbage_;
  std::unique_ptr<transport::Transport> transport_;
  std::unique_ptr<transport::Writer<transport::PolicyWeights>> weights_;
  std::unique_ptr<transport::Writer<transport::TrajectoryFragment>> fragments_;
  std::unique_ptr<transport::Writer<transport::ActorStatus>> statuses_;
  std::unique_ptr<transport::Writer<transport::TrainingProgress>> progress_;
  std::unique_ptr<transport::Writer<transport::Control>> control_;
  std::unique_ptr<transport::Writer<transport::MissionState>> states_;
  std::vector<std::unique_ptr<transport::Writer<transport::UavCommand>>> commands_;
  std::vector<std::unique_ptr<transport::Writer<transport::UavHealth>>> health_;
  std::unique_ptr<transport::Reader<transport::PolicyWeights>> run_weights_;
  std::optional<Heard> heard_;
  FloodCounts counts_;
};

}  // namespace

FloodCounts run_flood(const FloodSettings& settings, const std::atomic<bool>& stop) {
  Flood flood(settings);
  return flood.run(stop);
}

}  // namespace swarmrl::chaos
