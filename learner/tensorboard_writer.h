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

// The records of a run's events files. RunDirectory appends them, each whole
// or not at all (learner/append_file.h), so a full disk never leaves half a
// record.
// The name of a new events file in `dir`: the current time and this host.
std::string events_file_name(const std::string& dir);
// The first record of every events file (file_version "brain.Event:2").
std::string file_version_record();
// One Event of scalars at `step`.
std::string scalars_record(std::int64_t step, double wall_time,
                           const std::vector<std::pair<std::string, double>>& scalars);
// `file` (the bytes of an events file) without the scalar Events of steps
// after `last_step`; the file_version record and earlier steps stay as they
// are. A record cut short at the end (a writer killed mid-record) is dropped.
std::string events_up_to(const std::string& file, std::int64_t last_step);

}  // namespace swarmrl::learner
