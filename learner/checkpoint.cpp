#include "learner/checkpoint.h"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <vector>

#include "idl/config_io.h"
#include "learner/trainer.h"

namespace swarmrl::learner {
namespace {

[[noreturn]] void fail(const std::string& path, const std::string& what) {
  throw CheckpointError("checkpoint '" + path + "': " + what);
}

void write_all(int fd, const std::string& bytes, const std::string& path) {
  std::size_t done = 0;
  while (done < bytes.size()) {
    const ssize_t n = ::write(fd, bytes.data() + done, bytes.size() - done);
    if (n < 0) {
      if (errno == EINTR) continue;
      fail(path, std::string("write failed: ") + std::strerror(errno));
    }
    done += static_cast<std::size_t>(n);
  }
}

}  // namespace

std::uint64_t fnv1a64(const std::string& bytes) {
  std::uint64_t h = 0xcbf29ce484222325ULL;
  for (unsigned char c : bytes) {
    h ^= c;
    h *= 0x100000001b3ULL;
  }
  return h;
}

void write_checkpoint(const std::string& path, const pb::Checkpoint& checkpoint) {
  pb::CheckpointFile file;
  file.set_magic(kCheckpointMagic);
  file.set_format_version(kCheckpointFormatVersion);
  std::string payload;
  if (!checkpoint.SerializeToString(&payload)) fail(path, "cannot serialize the training state");
  file.set_checksum(fnv1a64(payload));
  file.set_payload(std::move(payload));
  std::string bytes;
  if (!file.SerializeToString(&bytes)) fail(path, "cannot serialize the checkpoint envelope");

  const std::string tmp = path + ".tmp." + std::to_string(::getpid());
  const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) fail(path, "cannot create '" + tmp + "': " + std::strerror(errno));
  try {
    write_all(fd, bytes, path);
    if (::fsync(fd) != 0) fail(path, std::string("fsync failed: ") + std::strerror(errno));
  } catch (...) {
    ::close(fd);
    ::unlink(tmp.c_str());
    throw;
  }
  ::close(fd);
  if (std::rename(tmp.c_str(), path.c_str()) != 0) {
    const std::string err = std::strerror(errno);
    ::unlink(tmp.c_str());
    fail(path, "rename from '" + tmp + "' failed: " + err);
  }
  // Make the rename itself durable.
  const std::string dir = std::filesystem::path(path).parent_path().string();
  const int dfd = ::open(dir.empty() ? "." : dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (dfd >= 0) {
    ::fsync(dfd);
    ::close(dfd);
  }
}

pb::Checkpoint read_checkpoint(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) fail(path, "cannot open it (no such readable file)");
  std::ostringstream buffer;
  buffer << in.rdbuf();
  const std::string bytes = buffer.str();
  if (bytes.empty()) fail(path, "the file is empty; expected a swarmrl checkpoint");
  pb::CheckpointFile file;
  if (!file.ParseFromString(bytes) || !file.has_magic() || file.magic() != kCheckpointMagic) {
    fail(path, "not a swarmrl checkpoint (bad envelope or magic; truncated or another file?)");
  }
  if (file.format_version() != kCheckpointFormatVersion) {
    fail(path, "format version " + std::to_string(file.format_version()) +
                   ", this build reads version " + std::to_string(kCheckpointFormatVersion));
  }
  if (!file.has_payload() || !file.has_checksum())
    fail(path, "truncated: payload or checksum missing");
  if (fnv1a64(file.payload()) != file.checksum()) {
    fail(path, "checksum mismatch: the file is corrupt (truncated or modified)");
  }
  pb::Checkpoint checkpoint;
  if (!checkpoint.ParseFromString(file.payload())) fail(path, "the training state does not parse");
  if (!checkpoint.has_config() || checkpoint.weights_size() == 0) {
    fail(path, "the training state has no config or no weights");
  }
  return checkpoint;
}

void check_compatible(const pb::Checkpoint& checkpoint, const pb::Config& config,
                      std::int64_t num_params, const std::string& path) {
  const std::uint64_t expected = config::config_hash(config);
  if (checkpoint.config_hash() != expected) {
    fail(path, "it was trained with another env/model config (config hash " +
                   std::to_string(checkpoint.config_hash()) + ", this config has " +
                   std::to_string(expected) + "); use the config of its run directory");
  }
  if (checkpoint.weights_size() != num_params) {
    fail(path, "it holds " + std::to_string(checkpoint.weights_size()) +
                   " weights, the model has " + std::to_string(num_params));
  }
}

void store_trainer_state(const Trainer& trainer, pb::Checkpoint& checkpoint) {
  const auto& w = trainer.weights();
  checkpoint.mutable_weights()->Assign(w.begin(), w.end());
  checkpoint.mutable_adam_m()->Assign(trainer.adam().m().begin(), trainer.adam().m().end());
  checkpoint.mutable_adam_v()->Assign(trainer.adam().v().begin(), trainer.adam().v().end());
  checkpoint.set_adam_step(trainer.adam().steps());
  checkpoint.set_kl_coeff(trainer.kl_coeff());
  checkpoint.set_policy_version(trainer.policy_version());
  checkpoint.clear_rng_state();
  for (std::uint64_t word : trainer.rng().state()) checkpoint.add_rng_state(word);
  checkpoint.set_obs_size(trainer.model().spec().obs_size);
  checkpoint.set_num_actions(trainer.model().spec().num_actions);
  const ObservationStats& stats = trainer.observation_stats();
  if (stats.width() == 0) return;  // no filter
  checkpoint.set_obs_filter_count(stats.count());
  checkpoint.mutable_obs_filter_mean()->Assign(stats.mean().begin(), stats.mean().end());
  checkpoint.mutable_obs_filter_m2()->Assign(stats.m2().begin(), stats.m2().end());
}

void restore_trainer_state(const pb::Checkpoint& checkpoint, Trainer& trainer) {
  if (checkpoint.rng_state_size() < 4)
    throw CheckpointError("checkpoint: trainer RNG state missing");
  env::Rng::State rng{};
  for (int i = 0; i < 4; ++i) rng[i] = checkpoint.rng_state(i);
  trainer.restore({checkpoint.weights().begin(), checkpoint.weights().end()},
                  {checkpoint.adam_m().begin(), checkpoint.adam_m().end()},
                  {checkpoint.adam_v().begin(), checkpoint.adam_v().end()}, checkpoint.adam_step(),
                  checkpoint.kl_coeff(), rng, checkpoint.policy_version());
  const int width = trainer.observation_stats().width();
  if (width == 0) return;
  try {
    trainer.restore_observation_stats(
        ObservationStats(width, checkpoint.obs_filter_count(),
                         {checkpoint.obs_filter_mean().begin(), checkpoint.obs_filter_mean().end()},
                         {checkpoint.obs_filter_m2().begin(), checkpoint.obs_filter_m2().end()}));
  } catch (const std::invalid_argument& e) {
    throw CheckpointError(std::string("checkpoint: ") + e.what());
  }
}

pb::Checkpoint untrained_checkpoint(const pb::Config& resolved, std::uint64_t seed) {
  const Trainer trainer(ModelSpec::from_config(resolved), PpoParams::from_config(resolved.ppo()),
                        seed);
  pb::Checkpoint checkpoint;
  *checkpoint.mutable_config() = resolved;
  checkpoint.set_config_hash(config::config_hash(resolved));
  store_trainer_state(trainer, checkpoint);
  return checkpoint;
}

}  // namespace swarmrl::learner
