#include "learner/tensorboard_writer.h"

#include <unistd.h>

#include <array>
#include <chrono>
#include <stdexcept>

#include "idl/tensorboard.pb.h"

namespace swarmrl::learner {
namespace {

constexpr std::array<std::uint32_t, 256> make_crc32c_table() {
  std::array<std::uint32_t, 256> table{};
  for (std::uint32_t i = 0; i < 256; ++i) {
    std::uint32_t c = i;
    for (int k = 0; k < 8; ++k) c = (c & 1) ? (c >> 1) ^ 0x82F63B78u : c >> 1;
    table[i] = c;
  }
  return table;
}
constexpr auto kCrc32cTable = make_crc32c_table();

void put_le(std::string& out, std::uint64_t v, int bytes) {
  for (int i = 0; i < bytes; ++i) out.push_back(static_cast<char>((v >> (8 * i)) & 0xFF));
}

double now_s() {
  return std::chrono::duration<double>(std::chrono::system_clock::now().time_since_epoch()).count();
}

}  // namespace

std::uint32_t crc32c(const void* data, std::size_t size) {
  const auto* p = static_cast<const unsigned char*>(data);
  std::uint32_t c = 0xFFFFFFFFu;
  for (std::size_t i = 0; i < size; ++i) c = kCrc32cTable[(c ^ p[i]) & 0xFF] ^ (c >> 8);
  return c ^ 0xFFFFFFFFu;
}

std::uint32_t masked_crc32c(const void* data, std::size_t size) {
  const std::uint32_t c = crc32c(data, size);
  return ((c >> 15) | (c << 17)) + 0xa282ead8u;
}

std::string tfrecord(std::string_view payload) {
  std::string out;
  out.reserve(payload.size() + 16);
  put_le(out, payload.size(), 8);
  put_le(out, masked_crc32c(out.data(), 8), 4);
  out.append(payload);
  put_le(out, masked_crc32c(payload.data(), payload.size()), 4);
  return out;
}

std::string events_file_name(const std::string& dir) {
  char host[256] = "localhost";
  if (::gethostname(host, sizeof host - 1) != 0) host[0] = '\0';
  const auto seconds = static_cast<long long>(now_s());
  return dir + "/events.out.tfevents." + std::to_string(seconds) + "." + host;
}

std::string file_version_record() {
  tb::Event version;
  version.set_wall_time(now_s());
  version.set_file_version("brain.Event:2");
  return tfrecord(version.SerializeAsString());
}

std::string scalars_record(std::int64_t step, double wall_time,
                           const std::vector<std::pair<std::string, double>>& scalars) {
  tb::Event event;
  event.set_wall_time(wall_time);
  event.set_step(step);
  tb::Summary* summary = event.mutable_summary();
  for (const auto& [tag, value] : scalars) {
    tb::SummaryValue* v = summary->add_value();
    v->set_tag(tag);
    v->set_simple_value(static_cast<float>(value));
  }
  return tfrecord(event.SerializeAsString());
}

std::string events_up_to(const std::string& file, std::int64_t last_step) {
  std::string kept;
  std::size_t at = 0;
  while (file.size() - at >= 16) {
    std::uint64_t length = 0;
    for (int i = 0; i < 8; ++i)
      length |= static_cast<std::uint64_t>(static_cast<unsigned char>(file[at + i])) << (8 * i);
    if (length > file.size() - at - 16) break;
    tb::Event event;
    const bool parsed = event.ParseFromArray(file.data() + at + 12, static_cast<int>(length));
    if (!parsed || !event.has_summary() || event.step() <= last_step)
      kept.append(file, at, 16 + length);
    at += 16 + length;
  }
  return kept;
}

}  // namespace swarmrl::learner
