// deploy/fastdds_profiles.xml: loads, and carries 8 MB weights reliably; a
// missing profile file is a clear TransportError.
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>

#include "dds_test_util.h"
#include "transport.h"

namespace swarmrl {
namespace {

using namespace std::chrono_literals;

bool have_fastdds() {
  const auto v = testing::vendors();
  return std::find(v.begin(), v.end(), "fastdds") != v.end();
}

TEST(FastddsProfileTest, DeployProfileCarriesEightMegabyteWeights) {
  if (!have_fastdds()) GTEST_SKIP() << "fastdds not built";
  auto options = testing::test_options("fastdds", 144, "profile");
  options.profile_file = std::string(SWARMRL_SOURCE_DIR) + "/deploy/fastdds_profiles.xml";
  auto learner = transport::make_transport(options);
  auto actor = transport::make_transport(options);
  auto reader = actor->make_weights_reader();
  auto writer = learner->make_weights_writer();
  ASSERT_TRUE(writer->wait_for_matched(1, 5s));
  transport::PolicyWeights w;
  w.run_id = options.partition;
  w.policy_version = 1;
  w.params.assign(2'100'000, 0.25f);
  w.params.back() = 7.f;
  ASSERT_TRUE(writer->write(w));
  transport::PolicyWeights got;
  ASSERT_TRUE(reader->take(got, 10s));
  EXPECT_EQ(got.params.size(), w.params.size());
  EXPECT_EQ(got.params.back(), 7.f);
}

TEST(FastddsProfileTest, MissingProfileFileIsAClearError) {
  if (!have_fastdds()) GTEST_SKIP() << "fastdds not built";
  auto options = testing::test_options("fastdds", 148, "bad_profile");
  options.profile_file = "/nonexistent/profiles.xml";
  try {
    transport::make_transport(options);
    FAIL() << "expected TransportError";
  } catch (const transport::TransportError& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/profiles.xml"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace swarmrl
