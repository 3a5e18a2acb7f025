// Fast DDS Discovery Server: a learner and two actors started with
// --discovery-server HOST:PORT (clients of a `fast-discovery-server` on
// loopback) find each other and train. With DDS-Security there is no
// Discovery Server in Fast DDS 2.9.1 (runtime/security/discovery_server.h):
// the combination is refused before anything starts, and the cause that is
// visible from outside (a secured server's GUID prefix is not the well-known
// one) is checked, so this test fails once a Fast DDS that can do it is
// installed.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>

#include "tests/common/files.h"
#include "tests/common/swarmrl_binary.h"
#include "tests/integration/dds_test_util.h"
#include "tests/integration/process_harness.h"

namespace swarmrl {
namespace {

using namespace std::chrono_literals;

TEST(DiscoveryServerTest, ClientsOfAServerTrainTogether) {
  const auto vendors = testing::vendors();
  if (std::find(vendors.begin(), vendors.end(), "fastdds") == vendors.end())
    GTEST_SKIP() << "no fastdds";
  if (!std::filesystem::exists("/usr/bin/fast-discovery-server"))
    GTEST_SKIP() << "fastdds-tools missing";
  const auto dir =
      std::filesystem::temp_directory_path() / ("swarmrl_ds_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const std::string port = std::to_string(12000 + ::getpid() % 2000);
  testing::ChildProcess server({"-i", "0", "-l", "127.0.0.1", "-p", port},
                               (dir / "server.log").string(), "/usr/bin/fast-discovery-server");
  std::this_thread::sleep_for(300ms);
  const std::string& config = testing::kTinyConfig;
  testing::ChildProcess train(
      {"train", "--config", config, "--actors", "2", "--run", "ds", "--runs-dir", dir.string(),
       "--transport", "fastdds", "--domain", "196", "--discovery-server", "127.0.0.1:" + port,
       "--set", "trainer.eval_episodes=0"},
      (dir / "train.log").string());
  ASSERT_EQ(train.wait(60s), 0) << train.log();
  const auto csv = testing::read_progress((dir / "ds" / "progress.csv").string());
  ASSERT_EQ(csv.rows.size(), 3u);
  EXPECT_EQ(csv.at(2, "alive_actors"), 2);
  EXPECT_EQ(train.log().find("restarted"), std::string::npos) << train.log();
  std::filesystem::remove_all(dir);
}

bool has_fastdds_server() {
  const auto vendors = testing::vendors();
  return std::find(vendors.begin(), vendors.end(), "fastdds") != vendors.end() &&
         std::filesystem::exists("/usr/bin/fast-discovery-server");
}

constexpr const char* kRefusal = "Fast DDS 2.9.1 has no secure Discovery Server";

// Flag, environment variable or a Fast DDS profile making the participant a
// Discovery Server client: with --security each ends the command with the
// one message, exit 1, before a run directory or a participant exists.
TEST(DiscoveryServerTest, WithSecurityEverySettingIsRefusedBeforeAnythingStarts) {
  if (!has_fastdds_server()) GTEST_SKIP() << "no fastdds or fastdds-tools";
  testing::ScratchDir scratch("ds_sec", /*keep_on_failure=*/true);
  const std::string keys = scratch.file("keys");
  const auto init = testing::run_swarmrl("security init --dir " + keys + " --actors 2");
  ASSERT_EQ(init.exit_code, 0) << init.output;
  const std::string common =
      " --config " + testing::kTinyConfig + " --run sds --domain 212 --security " + keys;

  auto r = testing::run_swarmrl("train --actors 2 --discovery-server 127.0.0.1:11811 --runs-dir " +
                                scratch.file("runs") + common);
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_NE(r.output.find("swarmrl train: error: --discovery-server '127.0.0.1:11811' with "
                          "DDS-Security (--security '" +
                          keys + "'): " + kRefusal),
            std::string::npos)
      << r.output;
  EXPECT_EQ(std::count(r.output.begin(), r.output.end(), '\n'), 1) << r.output;
  EXPECT_FALSE(std::filesystem::exists(scratch.file("runs"))) << "train made a run directory";

  r = testing::run_shell("ROS_DISCOVERY_SERVER=127.0.0.1:11811 " + std::string(SWARMRL_BINARY_DIR) +
                         "/bin/swarmrl actor --actor-id 0" + common + " 2>&1");
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_NE(r.output.find("ROS_DISCOVERY_SERVER '127.0.0.1:11811' with DDS-Security"),
            std::string::npos)
      << r.output;

  // A profile of its own asking for the CLIENT role: refused by the backend.
  const std::string profile = scratch.file("client.xml");
  testing::spit(
      profile,
      "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
      "<dds xmlns=\"http://www.eprosima.com/XMLSchemas/fastRTPS_Profiles\"><profiles>"
      "<participant profile_name=\"c\" is_default_profile=\"true\"><rtps><builtin>"
      "<discovery_config><discoveryProtocol>CLIENT</discoveryProtocol>"
      "<discoveryServersList><RemoteServer prefix=\"44.53.00.5f.45.50.52.4f.53.49.4d.41\">"
      "<metatrafficUnicastLocatorList><locator><udpv4><address>127.0.0.1</address>"
      "<port>11811</port></udpv4></locator></metatrafficUnicastLocatorList>"
      "</RemoteServer></discoveryServersList></discovery_config></builtin></rtps>"
      "</participant></profiles></dds>\n");
  r = testing::run_shell("FASTDDS_DEFAULT_PROFILES_FILE=" + profile + " " +
                         std::string(SWARMRL_BINARY_DIR) + "/bin/swarmrl actor --actor-id 0" +
                         common + " 2>&1");
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_NE(r.output.find("swarmrl actor: error: fastdds: the Fast DDS profile '" + profile +
                          "' (a Discovery Server discoveryProtocol) with DDS-Security"),
            std::string::npos)
      << r.output;
  EXPECT_NE(r.output.find(kRefusal), std::string::npos) << r.output;
}

// The cause seen from outside: `fast-discovery-server -i 0 -x PROFILE` with
// the dds.sec.* properties of a swarm identity runs, but under the GUID
// prefix PKI-DH derives from the certificate, not 44.53.00.5f.45.50.52.4f.
// 53.49.4d.41 that clients of ROS_DISCOVERY_SERVER / --discovery-server
// expect of server 0.
TEST(DiscoveryServerTest, ASecuredServerDoesNotKeepTheWellKnownPrefix) {
  if (!has_fastdds_server()) GTEST_SKIP() << "no fastdds or fastdds-tools";
  testing::ScratchDir scratch("ds_prefix", /*keep_on_failure=*/true);
  const std::filesystem::path keys = scratch.path() / "keys";
  const auto init = testing::run_swarmrl("security init --dir " + keys.string() + " --actors 0");
  ASSERT_EQ(init.exit_code, 0) << init.output;
  const auto property = [](const std::string& name, const std::string& value) {
    return "<property><name>dds.sec." + name + "</name><value>" + value + "</value></property>";
  };
  const std::string uri = "file://" + keys.string() + "/";
  const std::string profile = scratch.file("server.xml");
  testing::spit(
      profile,
      "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
      "<dds xmlns=\"http://www.eprosima.com/XMLSchemas/fastRTPS_Profiles\"><profiles>"
      "<participant profile_name=\"s\" is_default_profile=\"true\"><rtps><builtin>"
      "<discovery_config><discoveryProtocol>SERVER</discoveryProtocol></discovery_config>"
      "</builtin><propertiesPolicy><properties>" +
          property("auth.plugin", "builtin.PKI-DH") +
          property("auth.builtin.PKI-DH.identity_ca", uri + "identity_ca.pem") +
          property("auth.builtin.PKI-DH.identity_certificate", uri + "monitor/cert-fastdds.pem") +
          property("auth.builtin.PKI-DH.private_key", uri + "monitor/key.pem") +
          property("access.plugin", "builtin.Access-Permissions") +
          property("access.builtin.Access-Permissions.permissions_ca", uri + "permissions_ca.pem") +
          property("access.builtin.Access-Permissions.governance", uri + "governance.p7s") +
          property("access.builtin.Access-Permissions.permissions",
                   uri + "monitor/permissions-fastdds.p7s") +
          property("crypto.plugin", "builtin.AES-GCM-GMAC") +
          "</properties></propertiesPolicy></rtps></participant></profiles></dds>\n");
  const std::string port = std::to_string(14000 + ::getpid() % 2000);
  const auto prefix_of = [&](const std::vector<std::string>& extra, const std::string& log) {
    std::vector<std::string> args{"-i", "0", "-l", "127.0.0.1", "-p", port};
    args.insert(args.end(), extra.begin(), extra.end());
    testing::ChildProcess server(args, scratch.file(log), "/usr/bin/fast-discovery-server");
    const auto deadline = std::chrono::steady_clock::now() + 10s;
    std::string text;
    while (std::chrono::steady_clock::now() < deadline) {
      text = server.log();
      const auto at = text.find("Server GUID prefix: ");
      if (at != std::string::npos && text.find('\n', at) != std::string::npos) {
        return text.substr(at + 20, text.find('\n', at) - at - 20);
      }
      std::this_thread::sleep_for(100ms);
    }
    return "no prefix printed: " + text;
  };
  const std::string well_known = "44.53.00.5f.45.50.52.4f.53.49.4d.41";
  EXPECT_EQ(prefix_of({}, "plain.log"), well_known);  // control: the same server unsecured
  const std::string secured = prefix_of({"-x", profile}, "secured.log");
  EXPECT_EQ(secured.size(), well_known.size()) << secured;
  EXPECT_NE(secured, well_known) << "a secured server kept the well-known prefix: a Fast DDS with "
                                    "secure Discovery Server? revisit security/discovery_server.h";
}

}  // namespace
}  // namespace swarmrl
