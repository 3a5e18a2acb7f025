// TensorBoard event files of a run: RUN/events.out.tfevents.<time>.<host>,
// one record per training iteration holding every progress.csv column as a
// scalar (tag = column name, step = training_iteration), as RLlib, Sample
// Factory and CleanRL write them, so `tensorboard --logdir runs/` shows the
// curves. Records are TFRecord framed (tensorflow/core/lib/io/record_writer.cc):
//   uint64 length, uint32 masked CRC32C of those 8 bytes, the serialized
//   Event, uint32 masked CRC32C of it (all little-endian);
// masked(c) = ((c >> 15) | (c << 17)) + 0xa282ead8 (tensorflow/core/lib/hash/crc32c.h).
#pragma once

#include <cstdint>
#include <fstream>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace swarmrl::learner {

// CRC-32C (Castagnoli, reflected polynomial 0x82F63B78), table-driven.
std::uint32_t crc32c(const void* data, std::size_t size);
std::uint32_t masked_crc32c(const void* data, std::size_t size);

// One TFRecord: the framing above around `payload`.
std::string tfrecord(std::string_view payload);

class TensorBoardWriter {
 public:
  // Opens a new events file in `dir` (its name: the current time and this
  // host) and writes the file_version record. Throws std::runtime_error.
  explicit TensorBoardWriter(const std::string& dir);

  const std::string& path() const { return path_; }
  // One Event of scalars at `step`, flushed so a live TensorBoard sees it.
  void write_scalars(std::int64_t step, double wall_time,
                     const std::vector<std::pair<std::string, double>>& scalars);

 private:
  void write_event(const std::string& serialized_event);

  std::string path_;
  std::ofstream out_;
};

}  // namespace swarmrl::learner
