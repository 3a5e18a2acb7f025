// model.action_mask read off real observations of the env: the observation
// layout, which moves each mode masks in hand-made states, the fallbacks, and
// that a policy sampling only SHIELD-allowed moves never crashes or ends a
// mission INEFFICIENT.
#include "learner/action_mask.h"

#include <gtest/gtest.h>

#include <random>
#include <vector>

#include "env/coverage_env.h"
#include "idl/swarmrl.pb.h"
#include "learner/actor_critic.h"
#include "learner/categorical.h"
#include "learner/trainer.h"

namespace swarmrl::learner {
namespace {

constexpr unsigned kN = 1, kE = 2, kS = 4, kW = 8;

env::Scenario scenario(int width, int height, int uavs, int obstacles) {
  env::Scenario s;
  s.width = width;
  s.height = height;
  s.num_uavs = uavs;
  s.num_obstacles = obstacles;
  s.max_steps = 2 * width * height;
  return s;
}

// Allowed moves of UAV `uav` in a hand-made state.
unsigned allowed_in(const env::Scenario& s, const env::EpisodeSetup& setup, int uav,
                    MaskMode mode) {
  env::CoverageEnv e(s);
  std::vector<float> obs(static_cast<std::size_t>(s.num_uavs * s.obs_size()));
  e.reset(setup, obs.data());
  const ActionMask mask(mode, env::ObsLayout::of(s));
  return mask.allowed(obs.data() + uav * s.obs_size());
}

env::EpisodeSetup setup(std::vector<std::pair<int, int>> starts,
                        std::vector<std::pair<int, int>> obstacles = {}) {
  env::EpisodeSetup st;
  st.starts = std::move(starts);
  st.obstacles = std::move(obstacles);
  st.conditions.assign(st.starts.size(), 0.8);
  return st;
}

TEST(ObsLayout, PartsAddUpToTheObservationSize) {
  for (int uavs = 1; uavs <= 4; ++uavs) {
    for (const auto& [w, h] : {std::pair{10, 10}, {2, 2}, {7, 3}, {1, 5}}) {
      const env::Scenario s = scenario(w, h, uavs, 0);
      EXPECT_EQ(env::ObsLayout::of(s).size(), s.obs_size())
          << w << "x" << h << " " << uavs << " UAVs";
    }
  }
}

TEST(ObsLayout, PartsAreWhereTheEnvWritesThem) {
  const env::Scenario s = scenario(8, 6, 3, 4);
  env::CoverageEnv e(s);
  std::vector<float> obs(static_cast<std::size_t>(s.num_uavs * s.obs_size()));
  e.reset(42, obs.data());
  const env::ObsLayout l = env::ObsLayout::of(s);
  for (int i = 0; i < s.num_uavs; ++i) {
    const float* o = obs.data() + i * s.obs_size();
    const auto [x, y] = e.position(i);
    EXPECT_FLOAT_EQ(o[l.own_position()], static_cast<float>(x) / 7);
    EXPECT_FLOAT_EQ(o[l.own_position() + 1], static_cast<float>(y) / 5);
    int j_slot = 0;
    for (int j = 0; j < s.num_uavs; ++j) {
      if (j == i) continue;
      const auto [xj, yj] = e.position(j);
      EXPECT_FLOAT_EQ(o[l.other_offsets() + 2 * j_slot], static_cast<float>(xj - x) / 7);
      EXPECT_FLOAT_EQ(o[l.other_offsets() + 2 * j_slot + 1], static_cast<float>(yj - y) / 5);
      EXPECT_EQ(o[l.other_active() + j_slot], 1.0f);
      EXPECT_FLOAT_EQ(o[l.other_conditions() + j_slot], static_cast<float>(e.condition(j)));
      ++j_slot;
    }
    EXPECT_FLOAT_EQ(o[l.own_condition()], static_cast<float>(e.condition(i)));
    EXPECT_FLOAT_EQ(o[l.wind()], static_cast<float>(e.wind()[0]));
    EXPECT_FLOAT_EQ(o[l.wind() + 1], static_cast<float>(e.wind()[1]));
    for (int a = 0; a < env::kNumActions; ++a) {
      const int nx = x + env::kActionDx[a], ny = y + env::kActionDy[a];
      const bool outside = nx < 0 || ny < 0 || nx >= s.width || ny >= s.height;
      if (outside || e.obstacle(ny * s.width + nx)) {
        EXPECT_EQ(o[l.surroundings() + a], 1.0f) << "move " << a;
      }
    }
    for (int k = 0; k < env::kNumActions * env::kHistoryLength; ++k)
      EXPECT_EQ(o[l.history() + k], 0.0f);
  }
}

TEST(ActionMask, NoMaskAllowsEveryMove) {
  const env::Scenario s = scenario(5, 5, 2, 0);
  EXPECT_EQ(allowed_in(s, setup({{0, 0}, {4, 4}}), 0, MaskMode::kNone), kN | kE | kS | kW);
}

TEST(ActionMask, BlockedCellsMasksTheBorderObstaclesAndOtherUavs) {
  const env::Scenario s = scenario(5, 5, 2, 1);
  // UAV 0 in the south-west corner, an obstacle to its north.
  EXPECT_EQ(allowed_in(s, setup({{0, 0}, {4, 4}}, {{0, 1}}), 0, MaskMode::kBlockedCells), kE);
  // UAV 1 right next to UAV 0, east of it: UAV 0 may not move onto it.
  EXPECT_EQ(allowed_in(s, setup({{2, 0}, {3, 0}}, {{4, 4}}), 0, MaskMode::kBlockedCells), kN | kW);
}

TEST(ActionMask, BlockedCellsMasksACellAtMaxVisits) {
  env::Scenario s = scenario(3, 3, 1, 0);
  s.max_visits = 2;
  env::CoverageEnv e(s);
  std::vector<float> obs(static_cast<std::size_t>(s.obs_size()));
  e.reset(setup({{0, 0}}), obs.data());
  // (0,0) -> (1,0) -> (0,0): the start now has 2 visits = max_visits.
  std::int32_t east = 1, west = 3;
  e.step(&east, obs.data(), nullptr);
  e.step(&west, obs.data(), nullptr);
  e.step(&east, obs.data(), nullptr);  // at (1,0); going west would be visit 3 > max_visits
  const ActionMask mask(MaskMode::kBlockedCells, env::ObsLayout::of(s));
  EXPECT_EQ(mask.allowed(obs.data()), kN | kE);
}

TEST(ActionMask, ShieldKeepsTwoUavsFromTheSameCell) {
  const env::Scenario s = scenario(7, 7, 2, 0);
  // Two apart on a row: neither may move into the cell between them.
  EXPECT_EQ(allowed_in(s, setup({{1, 3}, {3, 3}}), 0, MaskMode::kShield), kN | kS | kW);
  EXPECT_EQ(allowed_in(s, setup({{1, 3}, {3, 3}}), 1, MaskMode::kShield), kN | kE | kS);
  // Diagonal neighbours: only the two moves away from the other are safe.
  EXPECT_EQ(allowed_in(s, setup({{3, 3}, {4, 4}}), 0, MaskMode::kShield), kS | kW);
  EXPECT_EQ(allowed_in(s, setup({{3, 3}, {4, 4}}), 1, MaskMode::kShield), kN | kE);
  // Far apart: nothing masked.
  EXPECT_EQ(allowed_in(s, setup({{0, 3}, {6, 3}}), 0, MaskMode::kShield), kN | kE | kS);
}

TEST(ActionMask, ShieldIgnoresACrashedUav) {
  const env::Scenario s = scenario(7, 7, 2, 0);
  env::CoverageEnv e(s);
  std::vector<float> obs(static_cast<std::size_t>(2 * s.obs_size()));
  e.reset(setup({{1, 3}, {6, 3}}), obs.data());
  std::int32_t actions[2] = {1, 1};  // UAV 0 to (2,3); UAV 1 off the east border: crashed
  e.step(actions, obs.data(), nullptr);
  ASSERT_FALSE(e.active(1));
  const ActionMask mask(MaskMode::kShield, env::ObsLayout::of(s));
  EXPECT_EQ(mask.allowed(obs.data()), kN | kE | kS | kW);
}

TEST(ActionMask, ShieldFallsBackWhenNoMoveIsSafe) {
  // UAV 0 at (0,0) of a 2x2 grid with UAV 1 diagonal at (1,1): both open
  // moves lead next to UAV 1, so BLOCKED_CELLS applies.
  const env::Scenario s = scenario(2, 2, 2, 0);
  EXPECT_EQ(allowed_in(s, setup({{0, 0}, {1, 1}}), 0, MaskMode::kShield), kN | kE);
  // Every neighbour blocked (a 2x1 grid, UAV 1 on the other cell): nothing
  // is masked.
  const env::Scenario t = scenario(2, 1, 2, 0);
  EXPECT_EQ(allowed_in(t, setup({{0, 0}, {1, 0}}), 0, MaskMode::kBlockedCells), kN | kE | kS | kW);
}

TEST(ActionMask, ApplySetsMaskedLogitsOnly) {
  const env::Scenario s = scenario(5, 5, 2, 0);
  env::CoverageEnv e(s);
  std::vector<float> obs(static_cast<std::size_t>(2 * s.obs_size()));
  e.reset(setup({{0, 0}, {4, 4}}), obs.data());
  std::vector<float> logits{0.1f, 0.2f, 0.3f, 0.4f, 1.1f, 1.2f, 1.3f, 1.4f};
  ActionMask(MaskMode::kBlockedCells, env::ObsLayout::of(s)).apply(obs.data(), 2, logits.data());
  const float m = ActionMask::kMaskedLogit;
  EXPECT_EQ(logits, (std::vector<float>{0.1f, 0.2f, m, m, m, m, 1.3f, 1.4f}));
}

// The learner's two halves (allowed moves once per train batch, masking by
// them every epoch) mask exactly as apply() does, in every mode.
TEST(ActionMask, AllowedMovesThenApplyAllowedEqualsApply) {
  const env::Scenario s = scenario(5, 5, 3, 0);
  env::CoverageEnv e(s);
  std::vector<float> obs(static_cast<std::size_t>(3 * s.obs_size()));
  e.reset(setup({{0, 0}, {1, 1}, {4, 2}}), obs.data());
  for (const MaskMode mode : {MaskMode::kNone, MaskMode::kBlockedCells, MaskMode::kShield}) {
    const ActionMask mask(mode, env::ObsLayout::of(s));
    std::vector<float> direct(3 * env::kNumActions), halves;
    for (std::size_t i = 0; i < direct.size(); ++i) direct[i] = 0.1f * static_cast<float>(i);
    halves = direct;
    mask.apply(obs.data(), 3, direct.data());
    std::vector<std::uint8_t> allowed(3);
    mask.allowed_moves(obs.data(), 3, allowed.data());
    mask.apply_allowed(allowed.data(), 3, halves.data());
    EXPECT_EQ(halves, direct) << mask_mode_name(mode);
    if (mode == MaskMode::kShield) {
      // UAVs 0 and 1 are diagonal neighbours: the shield masks a move of each.
      EXPECT_NE(allowed[0], 0xF);
      EXPECT_NE(allowed[1], 0xF);
    }
  }
}

// A random policy over the SHIELD-allowed moves, on many missions of 2 to 4
// UAVs with obstacles: no crash of any kind and no INEFFICIENT end unless a
// fallback left an unsafe move (counted and checked to be rare).
struct ShieldCase {
  int width, height, uavs, obstacles;
  env::ObservationKind kind;
  int neighbours;
};

// A random policy over the SHIELD-allowed moves. A UAV whose allowed moves
// were all safe (not outside, not into an obstacle or a full cell, not next
// to another active UAV) cannot crash: no other UAV can enter its target. A
// fallback (no safe move left, the weaker rule applied) excuses that UAV.
struct ShieldCounts {
  long decisions = 0, fallbacks = 0, crashes_without_fallback = 0, inefficient_without_fallback = 0;
};

ShieldCounts shielded_random_missions(const ShieldCase& k, int episodes) {
  std::mt19937 rng(7);
  ShieldCounts n;
  env::Scenario s = scenario(k.width, k.height, k.uavs, k.obstacles);
  s.observation = k.kind;
  s.neighbours = k.neighbours;
  const ActionMask shield(MaskMode::kShield, env::ObsLayout::of(s));
  env::CoverageEnv e(s);
  std::vector<float> obs(static_cast<std::size_t>(k.uavs * s.obs_size()));
  std::vector<std::int32_t> actions(k.uavs);
  std::vector<bool> fell_back(k.uavs);
  for (int episode = 0; episode < episodes; ++episode) {
    e.reset(1000 + static_cast<std::uint64_t>(episode), obs.data());
    while (!e.done()) {
      bool any_fell_back = false;
      for (int i = 0; i < k.uavs; ++i) {
        fell_back[i] = false;
        if (!e.active(i)) continue;
        const unsigned ok = shield.allowed(obs.data() + i * s.obs_size());
        const auto [x, y] = e.position(i);
        std::vector<int> choices;
        for (int a = 0; a < env::kNumActions; ++a) {
          if (!(ok >> a & 1u)) continue;
          choices.push_back(a);
          const int tx = x + env::kActionDx[a], ty = y + env::kActionDy[a];
          if (tx < 0 || ty < 0 || tx >= s.width || ty >= s.height)
            fell_back[i] = true;
          else if (e.obstacle(ty * s.width + tx) || e.visits(ty * s.width + tx) >= s.max_visits)
            fell_back[i] = true;
          for (int j = 0; j < k.uavs; ++j) {
            if (j == i || !e.active(j)) continue;
            const auto [xj, yj] = e.position(j);
            if (std::abs(tx - xj) + std::abs(ty - yj) <= 1) fell_back[i] = true;
          }
        }
        actions[i] =
            choices[std::uniform_int_distribution<std::size_t>(0, choices.size() - 1)(rng)];
        ++n.decisions;
        n.fallbacks += fell_back[i];
        any_fell_back = any_fell_back || fell_back[i];
      }
      e.step(actions.data(), obs.data(), nullptr);
      for (int i = 0; i < k.uavs; ++i) {
        if (e.crashed_last_step(i) && !fell_back[i]) ++n.crashes_without_fallback;
      }
      if (!any_fell_back)
        n.inefficient_without_fallback += e.end_reason() == env::EndReason::Inefficient;
    }
  }
  EXPECT_EQ(n.crashes_without_fallback, 0);
  EXPECT_EQ(n.inefficient_without_fallback, 0);
  EXPECT_GT(n.decisions, 1000);
  return n;
}

TEST(ActionMask, RandomShieldedPolicyNeverCrashes) {
  for (const env::ObservationKind kind :
       {env::ObservationKind::Paper, env::ObservationKind::Local}) {
    SCOPED_TRACE(env::observation_kind_name(kind));
    long decisions = 0, fallbacks = 0;
    for (int uavs = 2; uavs <= 4; ++uavs) {
      const ShieldCounts n = shielded_random_missions({10, 10, uavs, 3, kind, 3}, 100);
      decisions += n.decisions;
      fallbacks += n.fallbacks;
    }
    EXPECT_LT(fallbacks, decisions / 200) << fallbacks << " fallbacks in " << decisions;
  }
}

// LOCAL with swarms: the slots (3 by default, or none) do not always hold
// every UAV within distance 2; the view's 1.0 cells then count as UAVs.
TEST(ActionMask, RandomShieldedPolicyNeverCrashesLocalSwarms) {
  for (const int neighbours : {0, 1, 3}) {
    SCOPED_TRACE(std::to_string(neighbours) + " neighbour slots");
    const ShieldCounts n =
        shielded_random_missions({20, 20, 16, 10, env::ObservationKind::Local, neighbours}, 30);
    EXPECT_LT(n.fallbacks, n.decisions / 20) << n.fallbacks << " fallbacks in " << n.decisions;
  }
  const ShieldCounts n =
      shielded_random_missions({32, 32, 64, 20, env::ObservationKind::Local, 3}, 10);
  EXPECT_LT(n.fallbacks, n.decisions / 20) << n.fallbacks << " fallbacks in " << n.decisions;
}

// Where LOCAL's slots hold every UAV within distance 2, LOCAL's SHIELD
// masks exactly as PAPER's; with no slot it also masks moves next to an
// obstacle at distance 2 (it cannot tell it from a UAV).
TEST(ActionMask, LocalShieldMatchesPaperWhenTheSlotsSeeEveryNearUav) {
  env::Scenario paper = scenario(6, 6, 3, 1);
  env::Scenario local = paper;
  local.observation = env::ObservationKind::Local;
  // UAV 0 at (2,2); UAV 1 at (4,2) (distance 2, east); UAV 2 at (2,5) (far);
  // obstacle at (2,0) (distance 2, south).
  const env::EpisodeSetup st = setup({{2, 2}, {4, 2}, {2, 5}}, {{2, 0}});
  const unsigned p = allowed_in(paper, st, 0, MaskMode::kShield);
  EXPECT_EQ(p, kN | kS | kW);                                 // E's target (3,2) is next to UAV 1
  EXPECT_EQ(allowed_in(local, st, 0, MaskMode::kShield), p);  // slot 2 (UAV 2) is farther
  EXPECT_EQ(allowed_in(local, st, 0, MaskMode::kBlockedCells),
            allowed_in(paper, st, 0, MaskMode::kBlockedCells));
  for (const int slots : {0, 1}) {  // every slot near: UAV 2 could be unseen
    local.neighbours = slots;
    EXPECT_EQ(allowed_in(local, st, 0, MaskMode::kShield), kN | kW)
        << slots << " slots: the obstacle at (2,0) counts as a UAV";
  }
}

TEST(ActionMask, ModelSpecFromConfigAndInferenceModelApplyIt) {
  pb::Config config;
  config.mutable_env()->set_width(5);
  config.mutable_env()->set_height(5);
  config.mutable_env()->set_num_obstacles(0);
  config.mutable_model()->add_hidden_sizes(8);
  config.mutable_model()->set_action_mask(pb::ModelConfig::SHIELD);
  const ModelSpec spec = ModelSpec::from_config(config);
  EXPECT_EQ(spec.mask.mode(), MaskMode::kShield);
  const env::Scenario s = env::Scenario::from_config(config.env());
  env::CoverageEnv e(s);
  std::vector<float> obs(static_cast<std::size_t>(2 * s.obs_size()));
  e.reset(setup({{0, 0}, {2, 0}}), obs.data());
  InferenceModel model(spec, 2);
  model.set_weights(ActorCritic(spec).initial_params(3), 1);
  model.evaluate(obs.data(), 2);
  // UAV 0 at (0,0), UAV 1 two east: UAV 0 may only go north.
  EXPECT_NE(model.logits()[0], ActionMask::kMaskedLogit);
  EXPECT_EQ(model.logits()[1], ActionMask::kMaskedLogit);
  EXPECT_EQ(model.logits()[2], ActionMask::kMaskedLogit);
  EXPECT_EQ(model.logits()[3], ActionMask::kMaskedLogit);
  config.mutable_model()->clear_action_mask();
  EXPECT_EQ(ModelSpec::from_config(config).mask.mode(), MaskMode::kNone);
}

// The PPO loss sees the same masked distribution the actors sampled from:
// with the weights left unchanged (lr 0), the KL between behaviour and new
// logits is 0. Were the loss unmasked, moves with behaviour probability 0
// would take mass (KL about log 2 where half the moves are masked).
TEST(ActionMask, TrainerLossUsesTheMaskedDistribution) {
  pb::Config config;
  config.mutable_env()->set_width(6);
  config.mutable_env()->set_height(6);
  config.mutable_model()->add_hidden_sizes(16);
  config.mutable_model()->set_action_mask(pb::ModelConfig::SHIELD);
  const ModelSpec spec = ModelSpec::from_config(config);
  const env::Scenario s = env::Scenario::from_config(config.env());
  PpoParams params;
  params.lr = 0;
  params.minibatch_size = 16;
  params.num_epochs = 2;
  Trainer trainer(spec, params, 5);
  InferenceModel model(spec, s.num_uavs);
  model.set_weights(trainer.weights(), trainer.policy_version());

  TrajectoryFragment f;
  f.obs_size = s.obs_size();
  f.num_actions = env::kNumActions;
  env::CoverageEnv e(s);
  std::vector<float> obs(static_cast<std::size_t>(s.num_uavs * s.obs_size()));
  env::Rng rng(11);
  for (std::uint64_t episode = 0; episode < 4; ++episode) {
    e.reset(episode, obs.data());
    int t = 0;
    while (!e.done() && e.active(0) && t < 30) {
      model.evaluate(obs.data(), s.num_uavs);
      std::int32_t actions[2];
      float logp0 = 0;
      for (int i = 0; i < s.num_uavs; ++i) {
        float log_probs[env::kNumActions];
        log_softmax(model.logits() + i * env::kNumActions, env::kNumActions, log_probs);
        actions[i] = sample_action(log_probs, env::kNumActions, rng);
        if (i == 0) logp0 = log_probs[actions[0]];
      }
      f.obs.insert(f.obs.end(), obs.begin(), obs.begin() + s.obs_size());
      f.logits.insert(f.logits.end(), model.logits(), model.logits() + env::kNumActions);
      f.values.push_back(model.values()[0]);
      f.actions.push_back(actions[0]);
      f.logp.push_back(logp0);
      float rewards[2];
      e.step(actions, obs.data(), rewards);
      f.rewards.push_back(rewards[0]);
      ++t;
      ++f.env_steps;
      const bool end = e.crashed_last_step(0) || e.done();
      const bool cut = !end && (t == 30);
      f.terminated.push_back(end ? 1 : 0);
      f.truncated.push_back(cut ? 1 : 0);
      f.bootstrap_values.push_back(0);
    }
    if (!f.actions.empty() && !f.terminated.back() && !f.truncated.back()) f.truncated.back() = 1;
  }
  ASSERT_GT(f.size(), 16u);
  const TrainStats stats = trainer.train({f});
  EXPECT_LT(stats.kl, 1e-5);
  EXPECT_GT(stats.entropy, 0.1);
}

}  // namespace
}  // namespace swarmrl::learner
