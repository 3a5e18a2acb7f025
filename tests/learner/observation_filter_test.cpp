#include "learner/observation_filter.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <vector>

#include "learner/actor_critic.h"
#include "learner/checkpoint.h"
#include "learner/trainer.h"

namespace swarmrl::learner {
namespace {

// Two features: the first 1, 2 | 3, 4, 10 over two batches, the second
// 0.5 throughout.
ObservationStats two_batches() {
  ObservationStats s(2);
  const float a[] = {1, 0.5f, 2, 0.5f};
  const float b[] = {3, 0.5f, 4, 0.5f, 10, 0.5f};
  s.push(a, 2);
  s.push(b, 3);
  return s;
}

TEST(ObservationStats, MeanAndUnbiasedVarianceOverBatches) {
  // First feature: mean 20 / 5 = 4; squared deviations 9 + 4 + 1 + 0 + 36 =
  // 50, over n - 1 = 4: 12.5. The constant one: 0.5, variance 0.
  const ObservationStats s = two_batches();
  EXPECT_EQ(s.count(), 5);
  EXPECT_DOUBLE_EQ(s.mean()[0], 4.0);
  EXPECT_DOUBLE_EQ(s.m2()[0], 50.0);
  EXPECT_DOUBLE_EQ(s.variance(0), 12.5);
  EXPECT_DOUBLE_EQ(s.mean()[1], 0.5);
  EXPECT_DOUBLE_EQ(s.variance(1), 0.0);
  ObservationStats one(1);
  const float x = 7;
  one.push(&x, 1);
  EXPECT_DOUBLE_EQ(one.variance(0), 0.0);  // one observation: no spread yet
  one.push(nullptr, 0);                    // an empty batch changes nothing
  EXPECT_EQ(one.count(), 1);
}

TEST(ObservationStats, FilterStandardisesAndClipsToTen) {
  const ObservationStats s = two_batches();
  float shift[2], scale[2];
  s.write_filter(shift, scale);
  EXPECT_FLOAT_EQ(shift[0], 4.0f);
  EXPECT_FLOAT_EQ(scale[0], static_cast<float>(1.0 / (std::sqrt(12.5) + 1e-8)));
  EXPECT_FLOAT_EQ(scale[1], 1e8f);  // std 0: RLlib's 1 / (0 + 1e-8)
  // Rows: the mean (0, 0), one std above (1), far below (clip -10), and the
  // constant feature off its value (clip 10).
  const float sd = static_cast<float>(std::sqrt(12.5));
  const float in[] = {4, 0.5f, 4 + sd, 0.5f, -100, 0.5f, 4, 0.6f};
  float out[8];
  apply_observation_filter(shift, scale, 2, 4, in, out);
  EXPECT_FLOAT_EQ(out[0], 0.0f);
  EXPECT_FLOAT_EQ(out[1], 0.0f);
  EXPECT_NEAR(out[2], 1.0f, 1e-6);
  EXPECT_FLOAT_EQ(out[4], -10.0f);
  EXPECT_FLOAT_EQ(out[7], 10.0f);
}

TEST(ObservationStats, ASavedStateOfTheWrongWidthIsRefused) {
  EXPECT_NO_THROW(ObservationStats(2, 5, {4, 0.5}, {50, 0}));
  EXPECT_THROW(ObservationStats(2, 5, {4}, {50, 0}), std::invalid_argument);
  EXPECT_THROW(ObservationStats(2, -1, {4, 0.5}, {50, 0}), std::invalid_argument);
}

ModelSpec filtered_spec(bool filter) {
  ModelSpec spec{3, 2, {4}, Activation::kTanh, {}};
  spec.observation_filter = filter;
  return spec;
}

TEST(ObservationFilter, ItsBlockEndsTheWeightsAndStartsAsTheIdentity) {
  const ActorCritic plain(filtered_spec(false)), filtered(filtered_spec(true));
  EXPECT_EQ(filtered.num_params(), plain.num_params() + 2 * 3);
  EXPECT_EQ(filtered.filter_offset(), plain.num_params());
  const std::vector<float> a = plain.initial_params(5), b = filtered.initial_params(5);
  EXPECT_TRUE(std::equal(a.begin(), a.end(), b.begin()));  // the same nets
  EXPECT_EQ(std::vector<float>(b.end() - 6, b.end()), (std::vector<float>{0, 0, 0, 1, 1, 1}));
}

TEST(ObservationFilter, TheModelFeedsItsNetsTheFilteredObservation) {
  // A filtered model, and a plain one with the same nets fed the filtered
  // observation by hand, give the same logits and values.
  const ModelSpec spec = filtered_spec(true);
  std::vector<float> w = ActorCritic(spec).initial_params(9);
  const float shift[] = {0.5f, -1.0f, 2.0f}, scale[] = {2.0f, 0.5f, 100.0f};
  std::copy(shift, shift + 3, w.end() - 6);
  std::copy(scale, scale + 3, w.end() - 3);
  InferenceModel filtered(spec, 2);
  filtered.set_weights(w, 1);
  InferenceModel plain(filtered_spec(false), 2);
  plain.set_weights(std::span<const float>(w.data(), w.size() - 6), 1);
  const float obs[] = {0.1f, 0.2f, 0.3f, 0.9f, -0.4f, 2.5f};
  float by_hand[6];
  apply_observation_filter(shift, scale, 3, 2, obs, by_hand);
  EXPECT_FLOAT_EQ(by_hand[2], -10.0f);  // (0.3 - 2) * 100 clipped
  filtered.evaluate(obs, 2);
  plain.evaluate(by_hand, 2);
  for (int i = 0; i < 4; ++i) EXPECT_FLOAT_EQ(filtered.logits()[i], plain.logits()[i]);
  for (int i = 0; i < 2; ++i) EXPECT_FLOAT_EQ(filtered.values()[i], plain.values()[i]);
  plain.evaluate(obs, 2);  // and the raw observation gives other values
  EXPECT_NE(filtered.values()[0], plain.values()[0]);
}

// Two one-step episodes on a 3-d observation.
TrajectoryFragment pulls(float a, float b) {
  TrajectoryFragment f;
  f.obs_size = 3;
  f.num_actions = 2;
  const float zero[2] = {0, 0};
  const float x1[3] = {a, 1.0f, 0.0f}, x2[3] = {b, 1.0f, 0.5f};
  f.push(x1, 0, 1.0f, std::log(0.5f), zero, 0.0f, true, false, 0.0f);
  f.push(x2, 1, -1.0f, std::log(0.5f), zero, 0.0f, true, false, 0.0f);
  return f;
}

// Both samples in one minibatch, two epochs.
PpoParams two_sample_params() {
  PpoParams p;
  p.lr = 0.01;
  p.train_batch_size = p.minibatch_size = p.num_epochs = 2;
  return p;
}

TEST(ObservationFilter, EachBatchIsTrainedWithTheFilterItsActorsUsed) {
  // Version 0's filter is the identity, so the first iteration trains the
  // nets exactly as without a filter; then the batch's statistics become
  // version 1's filter, and the second iteration trains on other inputs.
  Trainer filtered(filtered_spec(true), two_sample_params(), 4);
  Trainer plain(filtered_spec(false), two_sample_params(), 4);
  filtered.train({pulls(0.2f, 0.6f)});
  plain.train({pulls(0.2f, 0.6f)});
  const std::int64_t nets = plain.model().num_params();
  const AlignedFloats& w = filtered.weights();
  EXPECT_TRUE(std::equal(w.begin(), w.begin() + nets, plain.weights().begin()));
  // Version 1's filter: means (0.4, 1, 0.25); stds sqrt(0.08), 0, sqrt(0.125).
  const ObservationStats& s = filtered.observation_stats();
  EXPECT_EQ(s.count(), 2);
  EXPECT_FLOAT_EQ(w[nets + 0], 0.4f);
  EXPECT_FLOAT_EQ(w[nets + 1], 1.0f);
  EXPECT_FLOAT_EQ(w[nets + 2], 0.25f);
  EXPECT_NEAR(w[nets + 3], 1.0 / std::sqrt(0.08), 1e-4);
  EXPECT_FLOAT_EQ(w[nets + 4], 1e8f);
  EXPECT_NEAR(w[nets + 5], 1.0 / std::sqrt(0.125), 1e-4);
  filtered.train({pulls(0.2f, 0.6f)});
  plain.train({pulls(0.2f, 0.6f)});
  EXPECT_FALSE(std::equal(w.begin(), w.begin() + nets, plain.weights().begin()));
  EXPECT_EQ(filtered.observation_stats().count(), 4);
  EXPECT_EQ(plain.observation_stats().width(), 0);  // no filter, no statistics
}

TEST(ObservationFilter, ACheckpointCarriesTheStatisticsOnAResume) {
  Trainer a(filtered_spec(true), two_sample_params(), 4);
  a.train({pulls(0.2f, 0.6f)});
  a.train({pulls(0.1f, 0.9f)});
  pb::Checkpoint c;
  store_trainer_state(a, c);
  EXPECT_EQ(c.obs_filter_count(), 4);
  Trainer b(filtered_spec(true), two_sample_params(), 5);
  restore_trainer_state(c, b);
  EXPECT_EQ(b.observation_stats().count(), 4);
  EXPECT_EQ(b.observation_stats().mean(), a.observation_stats().mean());
  EXPECT_EQ(b.observation_stats().m2(), a.observation_stats().m2());
  EXPECT_EQ(b.weights(), a.weights());
  // One training more on each: still the same.
  a.train({pulls(0.3f, 0.4f)});
  b.train({pulls(0.3f, 0.4f)});
  EXPECT_EQ(b.weights(), a.weights());
  // A checkpoint whose statistics lack a feature is refused by name.
  c.mutable_obs_filter_m2()->RemoveLast();
  try {
    restore_trainer_state(c, b);
    FAIL() << "restored statistics of the wrong width";
  } catch (const CheckpointError& e) {
    EXPECT_NE(std::string(e.what()).find("observation filter statistics"), std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace swarmrl::learner
