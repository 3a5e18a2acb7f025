// The TensorBoard events of a run read back record by record: TFRecord
// framing, both masked CRC32Cs (computed here from the definition, bit by
// bit, independently of learner/tensorboard_writer.cpp's table), and the
// Event protos holding every progress.csv column.
#include "learner/tensorboard_writer.h"

#include <gtest/gtest.h>

#include <unistd.h>

#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "idl/tensorboard.pb.h"
#include "learner/run_dir.h"

namespace swarmrl::learner {
namespace {
namespace fs = std::filesystem;

// CRC-32C by its definition: reflected polynomial 0x82F63B78, initial value
// and final xor 0xFFFFFFFF, one bit at a time.
std::uint32_t reference_crc32c(const std::string& bytes) {
  std::uint32_t c = 0xFFFFFFFFu;
  for (unsigned char b : bytes) {
    c ^= b;
    for (int k = 0; k < 8; ++k) c = (c >> 1) ^ (0x82F63B78u & (0u - (c & 1u)));
  }
  return ~c;
}
std::uint32_t reference_masked(const std::string& bytes) {
  const std::uint32_t c = reference_crc32c(bytes);
  return ((c >> 15) | (c << 17)) + 0xa282ead8u;
}

std::uint64_t read_le(const std::string& s, std::size_t at, int bytes) {
  std::uint64_t v = 0;
  for (int i = 0; i < bytes; ++i)
    v |= static_cast<std::uint64_t>(static_cast<unsigned char>(s[at + i])) << (8 * i);
  return v;
}

// Splits a file into its records, checking the framing and both checksums.
std::vector<std::string> read_records(const std::string& file) {
  std::vector<std::string> records;
  std::size_t at = 0;
  while (at < file.size()) {
    EXPECT_GE(file.size() - at, 16u) << "truncated record at " << at;
    if (file.size() - at < 16) break;
    const std::uint64_t length = read_le(file, at, 8);
    EXPECT_EQ(read_le(file, at + 8, 4), reference_masked(file.substr(at, 8)))
        << "length CRC at " << at;
    EXPECT_LE(at + 16 + length, file.size());
    if (at + 16 + length > file.size()) break;
    const std::string data = file.substr(at + 12, length);
    EXPECT_EQ(read_le(file, at + 12 + length, 4), reference_masked(data)) << "data CRC at " << at;
    records.push_back(data);
    at += 16 + length;
  }
  return records;
}

TEST(TensorBoard, Crc32cKnownVectors) {
  EXPECT_EQ(reference_crc32c("123456789"), 0xE3069283u);
  EXPECT_EQ(crc32c("123456789", 9), 0xE3069283u);
  EXPECT_EQ(crc32c("", 0), 0u);
  // 32 zero bytes: the iSCSI test vector of RFC 3720, B.4.
  EXPECT_EQ(crc32c(std::string(32, '\0').data(), 32), 0x8A9136AAu);
  std::string bytes;
  for (int i = 0; i < 1000; ++i) bytes.push_back(static_cast<char>((i * 131) ^ (i >> 3)));
  EXPECT_EQ(crc32c(bytes.data(), bytes.size()), reference_crc32c(bytes));
  EXPECT_EQ(masked_crc32c(bytes.data(), bytes.size()), reference_masked(bytes));
}

TEST(TensorBoard, FramingOfOneRecord) {
  const std::string r = tfrecord("abc");
  ASSERT_EQ(r.size(), 3u + 16u);
  EXPECT_EQ(read_le(r, 0, 8), 3u);
  EXPECT_EQ(r.substr(12, 3), "abc");
  EXPECT_EQ(read_records(r), std::vector<std::string>{"abc"});
}

TEST(TensorBoard, RunDirectoryWritesEveryColumnPerIteration) {
  const fs::path dir = fs::temp_directory_path() / ("swarmrl_tb_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  {
    RunDirectory run(dir.string(), false);
    for (int it = 1; it <= 2; ++it) {
      MetricsRow row;
      row.training.training_iteration = it;
      row.training.update.entropy = 1.25 / it;
      row.training.update.vf_explained_var = 0.5;
      row.training.policy_lag_max = it;
      run.append_metrics(row);
    }
  }
  std::vector<fs::path> files;
  for (const auto& e : fs::directory_iterator(dir)) {
    if (e.path().filename().string().rfind("events.out.tfevents.", 0) == 0)
      files.push_back(e.path());
  }
  ASSERT_EQ(files.size(), 1u);
  char host[256] = {};
  ::gethostname(host, sizeof host - 1);
  const std::string name = files[0].filename().string();
  EXPECT_EQ(name.substr(name.size() - std::strlen(host)), host) << name;

  std::ifstream in(files[0], std::ios::binary);
  std::stringstream bytes;
  bytes << in.rdbuf();
  const auto records = read_records(bytes.str());
  ASSERT_EQ(records.size(), 3u);  // file_version, then one per iteration
  tb::Event first;
  ASSERT_TRUE(first.ParseFromString(records[0]));
  EXPECT_EQ(first.file_version(), "brain.Event:2");

  std::vector<std::string> columns;
  MetricsRow{}.visit([&columns](const char* c, double) { columns.push_back(c); });
  for (int it = 1; it <= 2; ++it) {
    tb::Event e;
    ASSERT_TRUE(e.ParseFromString(records[it]));
    EXPECT_EQ(e.step(), it);
    EXPECT_GT(e.wall_time(), 1.6e9);
    ASSERT_EQ(e.summary().value_size(), static_cast<int>(columns.size()));
    for (int i = 0; i < e.summary().value_size(); ++i) {
      const auto& v = e.summary().value(i);
      EXPECT_EQ(v.tag(), columns[i]);
      if (v.tag() == "entropy") {
        EXPECT_FLOAT_EQ(v.simple_value(), 1.25f / it);
      }
      if (v.tag() == "policy_lag_max") {
        EXPECT_EQ(v.simple_value(), it);
      }
      if (v.tag() == "training_iteration") {
        EXPECT_EQ(v.simple_value(), it);
      }
    }
  }
  fs::remove_all(dir);
}

}  // namespace
}  // namespace swarmrl::learner
