// VendorLog: the vendors' DDS-Security messages summarised into one line of
// ours per remote participant and minute, nothing of the vendor's text.
#include "runtime/transport/vendor_log.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <string>
#include <vector>

namespace swarmrl::transport {
namespace {

using namespace std::chrono_literals;

struct Captured {
  std::vector<std::string> lines;
  std::chrono::steady_clock::time_point now{};
  VendorLog log(const std::string& vendor) {
    return VendorLog(
        "swarmrl learner", vendor, [this](const std::string& l) { lines.push_back(l); },
        [this] { return now; });
  }
};

constexpr const char* kCycloneHandshake =
    "fsm: Begin handshake reply failed: Certificate not valid: unable to get local issuer "
    "certificate (1102a7e3:5ab3e1d6:9f7c0a11:1c1)\n";
constexpr const char* kFastddsHandshake =
    "Error processing handshake request from 01.0f.c4.5e.2a.00.00.00.01.00.00.00 -> Function "
    "validate_remote_identity";

TEST(VendorLog, OneSummaryLinePerRemoteParticipantAndMinute) {
  Captured c;
  VendorLog log = c.log("cyclonedds");
  for (int i = 0; i < 5; ++i) log.report(kCycloneHandshake, false);
  ASSERT_EQ(c.lines.size(), 1u);
  const std::string& line = c.lines[0];
  EXPECT_EQ(line.rfind("swarmrl learner: DDS-Security: a participant failed authentication", 0), 0u)
      << line;
  EXPECT_NE(line.find("remote participant 1102a7e3:5ab3e1d6:9f7c0a11:1c1"), std::string::npos)
      << line;
  for (const char* raw : {"fsm:", "Begin handshake", "dds_", "[SECURITY"}) {
    EXPECT_EQ(line.find(raw), std::string::npos) << raw << " in " << line;
  }
  EXPECT_EQ(line.back(), '\n');
  EXPECT_EQ(std::count(line.begin(), line.end(), '\n'), 1);

  // Another remote participant gets its own line at once.
  log.report("fsm: Begin handshake reply failed (1102a7e3:5ab3e1d6:9f7c0a11:2c1)", false);
  ASSERT_EQ(c.lines.size(), 2u);
  // After the quiet period the first one shows again, with what was held back.
  c.now += VendorLog::kQuietPeriod - 1s;
  log.report(kCycloneHandshake, false);
  EXPECT_EQ(c.lines.size(), 2u);
  c.now += 2s;
  log.report(kCycloneHandshake, false);
  ASSERT_EQ(c.lines.size(), 3u);
  EXPECT_NE(c.lines[2].find("(5 more since the last line)"), std::string::npos) << c.lines[2];
}

TEST(VendorLog, FastDdsSecurityCategoryAndItsGuidPrefix) {
  Captured c;
  VendorLog log = c.log("fastdds");
  log.report(kFastddsHandshake, true);
  log.report(kFastddsHandshake, true);
  ASSERT_EQ(c.lines.size(), 1u);
  EXPECT_NE(c.lines[0].find("remote participant 01.0f.c4.5e.2a.00.00.00.01.00.00.00"),
            std::string::npos)
      << c.lines[0];
  EXPECT_NE(c.lines[0].find("[fastdds;"), std::string::npos) << c.lines[0];
  // Marked as security by the vendor even without a telling word.
  log.report("Something went wrong", true);
  ASSERT_EQ(c.lines.size(), 2u);
  EXPECT_NE(c.lines[1].find("DDS-Security: the DDS-Security plugins reported an error"),
            std::string::npos)
      << c.lines[1];
}

TEST(VendorLog, AccessControlRefusalsAreNamedSo) {
  Captured c;
  VendorLog log = c.log("cyclonedds");
  log.report("create_writer: Not Allowed By Security", false);
  ASSERT_EQ(c.lines.size(), 1u);
  EXPECT_NE(c.lines[0].find("refused by access control"), std::string::npos) << c.lines[0];
}

// Seen from a Cyclone actor while an outsider of another CA tried to join.
TEST(VendorLog, CycloneRefusedRemoteParticipantIsSecurity) {
  Captured c;
  VendorLog log = c.log("cyclonedds");
  log.report("Remote secure participant ab4b4df9:c25c125b:5399141b:1c1 not allowed\n", false);
  ASSERT_EQ(c.lines.size(), 1u);
  EXPECT_NE(c.lines[0].find("DDS-Security: a remote participant was not allowed to join"),
            std::string::npos)
      << c.lines[0];
  EXPECT_NE(c.lines[0].find("remote participant ab4b4df9:c25c125b:5399141b:1c1"), std::string::npos)
      << c.lines[0];
}

TEST(VendorLog, OtherMessagesPassOnceWithOurPrefix) {
  Captured c;
  VendorLog log = c.log("cyclonedds");
  log.report("ddsi_udp_conn_write to udp/10.0.0.9:7410 failed with retcode -1\n", false);
  log.report("ddsi_udp_conn_write to udp/10.0.0.9:7410 failed with retcode -1\n", false);
  ASSERT_EQ(c.lines.size(), 1u);
  EXPECT_EQ(c.lines[0],
            "swarmrl learner: cyclonedds: ddsi_udp_conn_write to udp/10.0.0.9:7410 failed with "
            "retcode -1\n");
}

// Found by `swarmrl flood` (issue 30): Cyclone logs every malformed packet
// with its address and bytes, so each line was new, printed, and kept.
TEST(VendorLog, AFloodOfMalformedPacketsIsOneLineAMinuteAndBoundedMemory) {
  Captured c;
  VendorLog log = c.log("cyclonedds");
  for (int i = 0; i < 2000; ++i) {
    char packet[160];
    std::snprintf(packet, sizeof packet,
                  "malformed packet received from vendor %d.%d state parse:DATA_FRAG <52545053 "
                  "0203eeee %08x @0x14 %08x>\n",
                  i % 250, i % 7, i * 7919, i * 104729);
    log.report(packet, false);
  }
  ASSERT_EQ(c.lines.size(), 1u);
  EXPECT_EQ(c.lines[0],
            "swarmrl learner: cyclonedds: malformed packet received from vendor 0.0 state "
            "parse:DATA_FRAG\n");
  c.now += VendorLog::kQuietPeriod;
  log.report("malformed packet received from vendor 1.1 state parse:UNKNOWN(8a) <00>\n", false);
  ASSERT_EQ(c.lines.size(), 2u);
  EXPECT_NE(c.lines[1].find("(1999 more since the last line)"), std::string::npos) << c.lines[1];
  // Distinct kinds beyond kMaxKinds share one key: at most kMaxKinds + 1 lines.
  for (std::size_t i = 0; i < 2 * VendorLog::kMaxKinds; ++i) {
    log.report("message kind " + std::string(1, static_cast<char>('a' + i % 26)) +
                   std::string(i / 26 + 1, 'x') + "\n",
               false);
  }
  EXPECT_LE(c.lines.size(), 2 + VendorLog::kMaxKinds + 1);
}

TEST(VendorLog, ProcessNameDropsTheRun) {
  EXPECT_EQ(process_of("swarmrl learner r1", "r1"), "swarmrl learner");
  EXPECT_EQ(process_of("swarmrl actor", "r1"), "swarmrl actor");
  EXPECT_EQ(process_of("r1", "r1"), "r1");
  EXPECT_EQ(remote_participant_of("no guid 12.34 here"), "");
}

// Nested routes: the first installs, the last one gone restores the default.
std::vector<VendorLog*> installs;
void record_install(VendorLog* log) { installs.push_back(log); }

TEST(VendorLog, NestedRoutesInstallOnceAndRestoreOnce) {
  installs.clear();
  SharedLogSink sink("fastdds", &record_install);
  {
    LogRoute first(sink, "swarmrl learner");
    {
      LogRoute second(sink, "swarmrl learner");
      ASSERT_EQ(installs.size(), 1u);
      EXPECT_NE(installs[0], nullptr);
    }
    EXPECT_EQ(installs.size(), 1u);
  }
  ASSERT_EQ(installs.size(), 2u);
  EXPECT_EQ(installs[1], nullptr);
}

}  // namespace
}  // namespace swarmrl::transport
