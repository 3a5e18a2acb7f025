#include "runtime/training/fragment_codec.h"

#include <array>
#include <cmath>
#include <cstring>
#include <type_traits>
#include <utility>

#include "env/scenario.h"
#include "runtime/transport/enum_name.h"

namespace swarmrl::process {

namespace {

template <class T>
bool all_finite(const std::vector<T>& values) {
  for (const T v : values) {
    if (!std::isfinite(v)) return false;
  }
  return true;
}

// Calls each(fragment.X, message.Y) for every field the learner's fragment
// and the message share (Y names the same thing as X, maybe in another
// integer type). The episodes travel as four columns (below).
template <class Fragment, class Message, class Each>
void for_each_shared_field(Fragment& fragment, Message& message, Each each) {
  each(fragment.policy_version, message.policy_version);
  each(fragment.actor_id, message.actor_id);
  each(fragment.sequence, message.fragment_seq);
  each(fragment.obs_size, message.obs_size);
  each(fragment.num_actions, message.num_actions);
  each(fragment.env_steps, message.env_steps);
  each(fragment.obs, message.obs);
  each(fragment.actions, message.actions);
  each(fragment.rewards, message.rewards);
  each(fragment.logp, message.logp);
  each(fragment.logits, message.logits);
  each(fragment.values, message.values);
  each(fragment.terminated, message.terminated);
  each(fragment.truncated, message.truncated);
  each(fragment.bootstrap_values, message.bootstrap_values);
}

}  // namespace

transport::TrajectoryFragment to_message(const learner::TrajectoryFragment& f,
                                         const RunIdentity& identity) {
  transport::TrajectoryFragment m;
  m.run_id = identity.run_id;
  m.config_hash = identity.config_hash;
  for_each_shared_field(f, m, [](const auto& from, auto& to) {
    to = static_cast<std::remove_cvref_t<decltype(to)>>(from);
  });
  for (const auto& e : f.episodes) {
    m.episode_returns.push_back(e.episode_return);
    m.episode_lengths.push_back(e.length);
    m.episode_complete.push_back(e.complete ? 1 : 0);
    m.episode_coverage.push_back(e.coverage);
    m.episode_crashed_uavs.push_back(static_cast<std::uint8_t>(e.crashed_uavs));
    m.episode_moves_bad.push_back(e.moves_bad);
    m.episode_cross_bad.push_back(e.cross_bad);
    m.episode_moves_good.push_back(e.moves_good);
    m.episode_cross_good.push_back(e.cross_good);
  }
  return m;
}

learner::TrajectoryFragment to_learner(transport::TrajectoryFragment&& m) {
  learner::TrajectoryFragment f;
  // Moves the arrays (static_cast of an rvalue vector is a move).
  for_each_shared_field(f, m, [](auto& to, auto& from) {
    to = static_cast<std::remove_cvref_t<decltype(to)>>(std::move(from));
  });
  f.episodes.resize(m.episode_returns.size());
  for (std::size_t i = 0; i < f.episodes.size(); ++i) {
    f.episodes[i].episode_return = m.episode_returns[i];
    f.episodes[i].length = m.episode_lengths[i];
    f.episodes[i].complete = m.episode_complete[i] != 0;
    f.episodes[i].coverage = m.episode_coverage[i];
    f.episodes[i].crashed_uavs = m.episode_crashed_uavs[i];
    f.episodes[i].moves_bad = m.episode_moves_bad[i];
    f.episodes[i].cross_bad = m.episode_cross_bad[i];
    f.episodes[i].moves_good = m.episode_moves_good[i];
    f.episodes[i].cross_good = m.episode_cross_good[i];
  }
  return f;
}

// Indexed by FragmentFault, in its order.
constexpr std::array<const char*, 6> kFaultNames{"none",          "foreign_run", "config_hash",
                                                 "other_learner", "bad_shape",   "non_finite"};

const char* fault_name(FragmentFault fault) { return transport::name_in(kFaultNames, fault); }

void DropCounts::count(FragmentFault fault) {
  // Indexed by FragmentFault like kFaultNames; none counts nowhere.
  using D = learner::DroppedFragments;
  constexpr std::array<std::uint64_t D::*, 6> kCounter{
      nullptr, &D::foreign_run, &D::config_hash, &D::other_learner, &D::bad_shape, &D::non_finite};
  const auto i = static_cast<std::size_t>(fault);
  if (i < kCounter.size() && kCounter[i] != nullptr) ++(this->*kCounter[i]);
}

FragmentValidator::FragmentValidator(RunIdentity identity, std::uint64_t learner_id, int obs_size,
                                     int num_actions)
    : identity_(std::move(identity)),
      learner_id_(learner_id),
      obs_size_(obs_size),
      num_actions_(num_actions) {}

FragmentFault FragmentValidator::check(const transport::TrajectoryFragment& m) const {
  if (m.run_id != identity_.run_id) return FragmentFault::foreign_run;
  if (m.config_hash != identity_.config_hash) return FragmentFault::config_hash;
  const std::size_t n = m.actions.size();
  if (m.obs_size != obs_size_ || m.num_actions != num_actions_ || n == 0 ||
      m.obs.size() != n * static_cast<std::size_t>(obs_size_) ||
      m.logits.size() != n * static_cast<std::size_t>(num_actions_) || m.rewards.size() != n ||
      m.logp.size() != n || m.values.size() != n || m.terminated.size() != n ||
      m.truncated.size() != n || m.bootstrap_values.size() != n ||
      m.episode_lengths.size() != m.episode_returns.size() ||
      m.episode_complete.size() != m.episode_returns.size() ||
      m.episode_coverage.size() != m.episode_returns.size() ||
      m.episode_crashed_uavs.size() != m.episode_returns.size() ||
      m.episode_moves_bad.size() != m.episode_returns.size() ||
      m.episode_cross_bad.size() != m.episode_returns.size() ||
      m.episode_moves_good.size() != m.episode_returns.size() ||
      m.episode_cross_good.size() != m.episode_returns.size()) {
    return FragmentFault::bad_shape;
  }
  // Crosswind moves are some of the moves: 0 <= cross <= moves.
  for (std::size_t i = 0; i < m.episode_returns.size(); ++i) {
    if (m.episode_cross_bad[i] < 0 || m.episode_cross_bad[i] > m.episode_moves_bad[i] ||
        m.episode_cross_good[i] < 0 || m.episode_cross_good[i] > m.episode_moves_good[i]) {
      return FragmentFault::bad_shape;
    }
  }
  for (const auto a : m.actions) {
    if (a < 0 || a >= num_actions_) return FragmentFault::bad_shape;
  }
  for (const auto crashed : m.episode_crashed_uavs) {
    if (crashed > env::kMaxUavs) return FragmentFault::bad_shape;  // more UAVs than a mission has
  }
  // Every trajectory segment must be closed: the last transition ends one.
  if (!m.terminated.back() && !m.truncated.back()) return FragmentFault::bad_shape;
  if (!all_finite(m.obs) || !all_finite(m.rewards) || !all_finite(m.logp) ||
      !all_finite(m.logits) || !all_finite(m.values) || !all_finite(m.bootstrap_values) ||
      !all_finite(m.episode_returns) || !all_finite(m.episode_coverage)) {
    return FragmentFault::non_finite;
  }
  // Last: a malformed fragment is counted as such whoever it was sampled for.
  if (m.learner_id != learner_id_) return FragmentFault::other_learner;
  return FragmentFault::none;
}

}  // namespace swarmrl::process
