#include "learner/checkpoint.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "idl/config_io.h"
#include "learner/trainer.h"
#include "tests/common/files.h"

namespace swarmrl::learner {
namespace {
namespace fs = std::filesystem;
using testing::slurp;
using testing::spit;

class CheckpointTest : public ::testing::Test {
 protected:
  void SetUp() override {
    config::resolve_defaults(config_);
    config_.mutable_model()->clear_hidden_sizes();
    config_.mutable_model()->add_hidden_sizes(8);
  }
  pb::Checkpoint make(Trainer& trainer) {
    pb::Checkpoint c;
    *c.mutable_config() = config_;
    c.set_config_hash(config::config_hash(config_));
    c.set_iteration(12);
    c.set_timesteps_total(34567);
    store_trainer_state(trainer, c);
    return c;
  }
  std::string path(const std::string& name) const { return scratch_.file(name); }
  static std::string error_of(const std::string& p) {
    try {
      read_checkpoint(p);
    } catch (const CheckpointError& e) {
      return e.what();
    }
    return "";
  }

  testing::ScratchDir scratch_{"ckpt"};
  pb::Config config_;
  ModelSpec spec_{10, 4, {8}, Activation::kTanh, {}};
};

TEST_F(CheckpointTest, RoundTripRestoresTheTrainer) {
  PpoParams p;
  Trainer a(spec_, p, 1);
  a.restore(std::vector<float>(a.weights().size(), 0.5f), std::vector<float>(a.weights().size(), 0.25f),
            std::vector<float>(a.weights().size(), 0.125f), 9, 0.45, env::Rng(77).state(), 3);
  write_checkpoint(path("a.ckpt"), make(a));
  EXPECT_FALSE(fs::exists(path("a.ckpt") + ".tmp." + std::to_string(::getpid())));
  const pb::Checkpoint c = read_checkpoint(path("a.ckpt"));
  EXPECT_EQ(c.iteration(), 12);
  EXPECT_EQ(c.timesteps_total(), 34567);
  check_compatible(c, config_, a.model().num_params(), "a.ckpt");
  Trainer b(spec_, p, 2);
  restore_trainer_state(c, b);
  EXPECT_EQ(b.weights(), a.weights());
  EXPECT_EQ(b.adam().m(), a.adam().m());
  EXPECT_EQ(b.adam().v(), a.adam().v());
  EXPECT_EQ(b.adam().steps(), 9);
  EXPECT_DOUBLE_EQ(b.kl_coeff(), 0.45);
  EXPECT_EQ(b.policy_version(), 3);
  EXPECT_EQ(b.rng().state(), env::Rng(77).state());
}

TEST_F(CheckpointTest, TruncatedFileIsRefused) {
  Trainer t(spec_, PpoParams{}, 1);
  write_checkpoint(path("t.ckpt"), make(t));
  const std::string bytes = slurp(path("t.ckpt"));
  for (std::size_t cut : {bytes.size() - 1, bytes.size() / 2, std::size_t{10}}) {
    spit(path("cut.ckpt"), bytes.substr(0, cut));
    const std::string err = error_of(path("cut.ckpt"));
    EXPECT_NE(err.find("cut.ckpt"), std::string::npos) << err;
    EXPECT_FALSE(err.empty()) << "truncated to " << cut << " bytes was accepted";
  }
  spit(path("empty.ckpt"), "");
  EXPECT_NE(error_of(path("empty.ckpt")).find("empty"), std::string::npos);
  EXPECT_NE(error_of(path("missing.ckpt")).find("cannot open"), std::string::npos);
}

TEST_F(CheckpointTest, FlippedByteIsRefused) {
  Trainer t(spec_, PpoParams{}, 1);
  write_checkpoint(path("f.ckpt"), make(t));
  const std::string bytes = slurp(path("f.ckpt"));
  int refused = 0, tried = 0;
  for (std::size_t i = 0; i < bytes.size(); i += 37) {
    std::string bad = bytes;
    bad[i] = static_cast<char>(bad[i] ^ 0x40);
    spit(path("bad.ckpt"), bad);
    ++tried;
    if (!error_of(path("bad.ckpt")).empty()) ++refused;
  }
  EXPECT_EQ(refused, tried);
  spit(path("text.ckpt"), "env { width: 5 }\n");
  EXPECT_NE(error_of(path("text.ckpt")).find("not a swarmrl checkpoint"), std::string::npos);
}

TEST_F(CheckpointTest, CheckpointOfAnotherConfigIsRefused) {
  Trainer t(spec_, PpoParams{}, 1);
  const pb::Checkpoint c = make(t);
  pb::Config other = config_;
  other.mutable_env()->set_width(7);
  try {
    check_compatible(c, other, t.model().num_params(), "x.ckpt");
    FAIL() << "a checkpoint of another env config was accepted";
  } catch (const CheckpointError& e) {
    EXPECT_NE(std::string(e.what()).find("another env/model config"), std::string::npos) << e.what();
  }
  // PPO hyperparameters may change between runs of one model (e.g. lr on resume).
  pb::Config retuned = config_;
  retuned.mutable_ppo()->set_lr(1e-3);
  EXPECT_NO_THROW(check_compatible(c, retuned, t.model().num_params(), "x.ckpt"));
  EXPECT_THROW(check_compatible(c, config_, t.model().num_params() + 1, "x.ckpt"), CheckpointError);
}

}  // namespace
}  // namespace swarmrl::learner
