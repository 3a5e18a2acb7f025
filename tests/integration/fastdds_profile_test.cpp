// deploy/fastdds_profiles.xml: loads, and carries 8 MB weights reliably; a
// missing profile file is a clear TransportError.
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>

#include "runtime/transport/transport.h"
#include "tests/integration/dds_test_util.h"
#include "tests/integration/wire_samples.h"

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
  testing::WeightsLink link(options);
  ASSERT_TRUE(link.writer->wait_for_matched(1, 5s));
  const auto w = testing::sample_weights(2'100'000, 1, options.partition);
  ASSERT_TRUE(link.writer->write(w));
  transport::PolicyWeights got;
  ASSERT_TRUE(link.reader->take(got, 10s));
  testing::expect_same(w, got);
}

TEST(FastddsProfileTest, MissingProfileFileIsAClearError) {
  if (!have_fastdds()) GTEST_SKIP() << "fastdds not built";
  auto options = testing::test_options("fastdds", 148, "bad_profile");
  options.profile_file = "/nonexistent/profiles.xml";
  try {
    transport::make_transport(options);
    FAIL() << "expected TransportError";
  } catch (const transport::TransportError& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/profiles.xml"), std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace swarmrl
