#include "fragment_codec.h"

#include <cmath>
#include <cstring>

namespace swarmrl::process {

namespace {

template <class T>
bool all_finite(const std::vector<T>& values) {
  for (const T v : values) {
    if (!std::isfinite(v)) return false;
  }
  return true;
}

}  // namespace

transport::TrajectoryFragment to_message(const learner::TrajectoryFragment& f, const RunIdentity& identity) {
  transport::TrajectoryFragment m;
  m.run_id = identity.run_id;
  m.config_hash = identity.config_hash;
  m.policy_version = static_cast<std::uint64_t>(f.policy_version);
  m.actor_id = f.actor_id;
  m.fragment_seq = static_cast<std::uint64_t>(f.sequence);
  m.obs_size = f.obs_size;
  m.num_actions = f.num_actions;
  m.env_steps = static_cast<std::uint64_t>(f.env_steps);
  m.obs = f.obs;
  m.actions = f.actions;
  m.rewards = f.rewards;
  m.logp = f.logp;
  m.logits = f.logits;
  m.values = f.values;
  m.terminated = f.terminated;
  m.truncated = f.truncated;
  m.bootstrap_values = f.bootstrap_values;
  for (const auto& e : f.episodes) {
    m.episode_returns.push_back(e.episode_return);
    m.episode_lengths.push_back(e.length);
    m.episode_complete.push_back(e.complete ? 1 : 0);
    m.episode_coverage.push_back(e.coverage);
  }
  return m;
}

learner::TrajectoryFragment to_learner(transport::TrajectoryFragment&& m) {
  learner::TrajectoryFragment f;
  f.policy_version = static_cast<std::int64_t>(m.policy_version);
  f.actor_id = m.actor_id;
  f.sequence = static_cast<std::int64_t>(m.fragment_seq);
  f.obs_size = m.obs_size;
  f.num_actions = m.num_actions;
  f.env_steps = static_cast<std::int64_t>(m.env_steps);
  f.obs = std::move(m.obs);
  f.actions = std::move(m.actions);
  f.rewards = std::move(m.rewards);
  f.logp = std::move(m.logp);
  f.logits = std::move(m.logits);
  f.values = std::move(m.values);
  f.terminated = std::move(m.terminated);
  f.truncated = std::move(m.truncated);
  f.bootstrap_values = std::move(m.bootstrap_values);
  f.episodes.resize(m.episode_returns.size());
  for (std::size_t i = 0; i < f.episodes.size(); ++i) {
    f.episodes[i].episode_return = m.episode_returns[i];
    f.episodes[i].length = m.episode_lengths[i];
    f.episodes[i].complete = m.episode_complete[i] != 0;
    f.episodes[i].coverage = m.episode_coverage[i];
  }
  return f;
}

const char* fault_name(FragmentFault fault) {
  switch (fault) {
    case FragmentFault::none: return "none";
    case FragmentFault::foreign_run: return "foreign_run";
    case FragmentFault::config_hash: return "config_hash";
    case FragmentFault::bad_shape: return "bad_shape";
    case FragmentFault::non_finite: return "non_finite";
  }
  return "?";
}

void DropCounts::count(FragmentFault fault) {
  switch (fault) {
    case FragmentFault::foreign_run: ++foreign_run; break;
    case FragmentFault::config_hash: ++config_hash; break;
    case FragmentFault::bad_shape: ++bad_shape; break;
    case FragmentFault::non_finite: ++non_finite; break;
    case FragmentFault::none: break;
  }
}

FragmentValidator::FragmentValidator(RunIdentity identity, int obs_size, int num_actions)
    : identity_(std::move(identity)), obs_size_(obs_size), num_actions_(num_actions) {}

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
      m.episode_coverage.size() != m.episode_returns.size()) {
    return FragmentFault::bad_shape;
  }
  for (const auto a : m.actions) {
    if (a < 0 || a >= num_actions_) return FragmentFault::bad_shape;
  }
  // Every trajectory segment must be closed: the last transition ends one.
  if (!m.terminated.back() && !m.truncated.back()) return FragmentFault::bad_shape;
  if (!all_finite(m.obs) || !all_finite(m.rewards) || !all_finite(m.logp) || !all_finite(m.logits) ||
      !all_finite(m.values) || !all_finite(m.bootstrap_values) || !all_finite(m.episode_returns) ||
      !all_finite(m.episode_coverage)) {
    return FragmentFault::non_finite;
  }
  return FragmentFault::none;
}

std::uint64_t weights_checksum(const std::vector<float>& params) {
  std::uint64_t h = 1469598103934665603ULL;
  const auto* bytes = reinterpret_cast<const unsigned char*>(params.data());
  const std::size_t size = params.size() * sizeof(float);
  for (std::size_t i = 0; i < size; ++i) {
    h ^= bytes[i];
    h *= 1099511628211ULL;
  }
  return h;
}

}  // namespace swarmrl::process
