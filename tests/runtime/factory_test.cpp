// make_transport()'s checks that need no DDS traffic.
#include <gtest/gtest.h>

#include <algorithm>

#include "runtime/transport/transport.h"

namespace swarmrl {
namespace {

using transport::TransportError;
using transport::TransportOptions;

TEST(FactoryTest, ListsTheVendorsBuiltIn) {
  const auto vendors = transport::available_vendors();
#ifdef SWARMRL_HAVE_FASTDDS
  EXPECT_NE(std::find(vendors.begin(), vendors.end(), "fastdds"), vendors.end());
#endif
  for (const auto& v : vendors) EXPECT_FALSE(v.empty());
}

TEST(FactoryTest, UnknownVendorNamesTheBuiltInOnes) {
  TransportOptions options;
  options.vendor = "opendds";
  options.partition = "run";
  try {
    transport::make_transport(options);
    FAIL() << "expected TransportError";
  } catch (const TransportError& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("'opendds'"), std::string::npos) << msg;
    for (const auto& v : transport::available_vendors()) EXPECT_NE(msg.find(v), std::string::npos) << msg;
  }
}

TEST(FactoryTest, EmptyPartitionIsRejected) {
  TransportOptions options;
  options.partition = "";
  EXPECT_THROW(transport::make_transport(options), TransportError);
}

TEST(FactoryTest, DomainOutOfRangeIsRejected) {
  TransportOptions options;
  options.partition = "run";
  options.domain = 300;
  EXPECT_THROW(transport::make_transport(options), TransportError);
}

}  // namespace
}  // namespace swarmrl
