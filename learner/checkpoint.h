// Checkpoints of the training state (idl/swarmrl.proto `Checkpoint`) on disk:
// a `CheckpointFile` envelope with magic, format version and an FNV-1a
// checksum of the payload, written atomically (temporary file, fsync,
// rename), so a crash mid-write never leaves a half checkpoint and a
// truncated, flipped or foreign file is refused with a clear message.
#pragma once

#include <cstdint>
#include <stdexcept>
#include <string>

#include "idl/swarmrl.pb.h"

namespace swarmrl::learner {

class Trainer;

class CheckpointError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

inline constexpr const char* kCheckpointMagic = "swarmrl-checkpoint";
inline constexpr int kCheckpointFormatVersion = 1;

std::uint64_t fnv1a64(const std::string& bytes);

// Serializes into the envelope and writes `path` atomically.
void write_checkpoint(const std::string& path, const pb::Checkpoint& checkpoint);

// Reads and verifies `path`; throws CheckpointError naming the file and the fault.
pb::Checkpoint read_checkpoint(const std::string& path);

// Throws CheckpointError unless the checkpoint was made with the same env and
// model config (config::config_hash) and fits `num_params` parameters.
void check_compatible(const pb::Checkpoint& checkpoint, const pb::Config& config,
                      std::int64_t num_params, const std::string& path);

// The trainer's part of a checkpoint (weights, Adam, KL coefficient, RNG,
// policy version); the caller adds counters and config.
void store_trainer_state(const Trainer& trainer, pb::Checkpoint& checkpoint);
void restore_trainer_state(const pb::Checkpoint& checkpoint, Trainer& trainer);

// A checkpoint of `resolved`'s policy as training starts (weights drawn with
// `seed`, nothing trained): what a benchmark that needs a policy of the right
// size, not a good one, flies.
pb::Checkpoint untrained_checkpoint(const pb::Config& resolved, std::uint64_t seed);

}  // namespace swarmrl::learner
