#include "runtime/training/weights_subscription.h"

#include <algorithm>
#include <cstdio>

namespace swarmrl::process {

namespace {

using Clock = std::chrono::steady_clock;
using namespace std::chrono_literals;

Clock::duration participant_lease(const transport::TransportOptions& options) {
  return std::chrono::duration_cast<Clock::duration>(
      std::chrono::duration<double>(2.0 * options.liveliness_lease_s));
}

}  // namespace

WeightsSubscription::WeightsSubscription(transport::Transport& transport,
                                         const RunIdentity& identity, std::int64_t num_params,
                                         std::string who)
    : who_(std::move(who)),
      run_(identity.run_id),
      reader_(transport.make_weights_reader(identity.run_id)),
      follower_(identity, num_params, participant_lease(transport.options())) {}

std::optional<transport::PolicyWeights> WeightsSubscription::poll(
    std::chrono::milliseconds timeout) {
  std::optional<transport::PolicyWeights> newest;
  auto wait = timeout;
  transport::PolicyWeights& w = scratch_;
  while (reader_->take(w, wait)) {
    wait = 0ms;
    const std::uint64_t sender = w.learner_id;
    const std::uint64_t was_following = follower_.followed();
    const WeightsVerdict verdict = follower_.offer(w, reader_->matched(), Clock::now());
    if (verdict == WeightsVerdict::use) {
      if (was_following != 0 && was_following != sender) {
        std::fprintf(stderr, "%s: learner %016llx is gone; following learner %016llx\n",
                     who_.c_str(), static_cast<unsigned long long>(was_following),
                     static_cast<unsigned long long>(sender));
      }
      latest_seen_ = std::max(latest_seen_, w.policy_version);
      newest = std::move(w);
    } else if (verdict == WeightsVerdict::other_learner) {
      const Say say = logged_other_learners_.say(sender);
      if (say == Say::first) {
        std::fprintf(stderr,
                     "%s: a second learner of run '%s' (id %016llx) publishes weights; "
                     "following learner %016llx, which is still alive\n",
                     who_.c_str(), run_.c_str(), static_cast<unsigned long long>(sender),
                     static_cast<unsigned long long>(follower_.followed()));
      } else if (say == Say::last) {
        std::fprintf(stderr,
                     "%s: more learners of run '%s' publish weights; counted, not printed\n",
                     who_.c_str(), run_.c_str());
      }
    } else {
      // Once per sender and reason: a flooding writer must not flood the log.
      const Say say = logged_drops_.say({sender, static_cast<int>(verdict)});
      if (say == Say::first) {
        std::fprintf(stderr,
                     "%s: dropped weights (run '%s', %zu params, version %llu: %s); more such "
                     "from learner %016llx are counted (dropped_weights), not printed\n",
                     who_.c_str(), w.run_id.c_str(), w.params.size(),
                     static_cast<unsigned long long>(w.policy_version), verdict_name(verdict),
                     static_cast<unsigned long long>(sender));
      } else if (say == Say::last) {
        std::fprintf(stderr,
                     "%s: more senders of dropped weights; counted (dropped_weights), not "
                     "printed\n",
                     who_.c_str());
      }
    }
  }
  if (!newest) {
    const std::uint64_t was_following = follower_.followed();
    newest = follower_.take_over(reader_->matched(), Clock::now());
    if (newest) {
      std::fprintf(stderr, "%s: learner %016llx is gone; following learner %016llx\n", who_.c_str(),
                   static_cast<unsigned long long>(was_following),
                   static_cast<unsigned long long>(newest->learner_id));
      latest_seen_ = std::max(latest_seen_, newest->policy_version);
    }
  }
  return newest;
}

void WeightsSubscription::report_drops() const {
  if (follower_.dropped() == 0 && follower_.other_learner() == 0) return;
  std::fprintf(stderr,
               "%s: dropped %llu invalid weights samples, ignored %llu of a second learner\n",
               who_.c_str(), static_cast<unsigned long long>(follower_.dropped()),
               static_cast<unsigned long long>(follower_.other_learner()));
}

}  // namespace swarmrl::process
