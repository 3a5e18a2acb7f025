// The governance and permissions documents: least privilege per role.
#include <gtest/gtest.h>

#include <array>
#include <sstream>
#include <string>

#include "runtime/security/documents.h"

namespace swarmrl::security {
namespace {

// The <metadata_protection_kind> of the governance rule for `topic`: the
// first one after its <topic_expression>, "" if there is none.
std::string metadata_protection_of(const std::string& xml, const std::string& topic) {
  const auto rule = xml.find("<topic_expression>" + topic + "</topic_expression>");
  if (rule == std::string::npos) return "";
  const std::string open = "<metadata_protection_kind>";
  const auto begin = xml.find(open, rule);
  if (begin == std::string::npos) return "";
  const auto end = xml.find('<', begin + open.size());
  return xml.substr(begin + open.size(), end - begin - open.size());
}

// The topics inside <publish> or <subscribe> of a permissions document.
std::string section(const std::string& xml, const std::string& element) {
  const auto begin = xml.find("<" + element + ">");
  if (begin == std::string::npos) return {};
  return xml.substr(begin, xml.find("</" + element + ">") - begin);
}

std::string permissions_of(const std::string& identity) {
  return permissions_xml(identity, {{identity, "CN=" + identity + ",O=test", "2026-01-01T00:00:00",
                                     "2027-01-01T00:00:00", "run1"}});
}

TEST(Documents, EachRoleGetsOnlyItsTopics) {
  const auto learner = permissions_of("learner");
  EXPECT_EQ(section(learner, "publish"),
            "<publish><topics><topic>swarmrl/weights</topic><topic>swarmrl/progress</topic>"
            "<topic>swarmrl/control</topic></topics><partitions><partition>run1</partition></"
            "partitions>");
  EXPECT_NE(section(learner, "subscribe").find("swarmrl/trajectories"), std::string::npos);
  EXPECT_NE(section(learner, "subscribe").find("swarmrl/actor_status"), std::string::npos);
  EXPECT_EQ(section(learner, "subscribe").find("swarmrl/weights"), std::string::npos);

  const auto actor = permissions_of("actor-7");
  EXPECT_EQ(
      section(actor, "publish"),
      "<publish><topics><topic>swarmrl/trajectories</topic><topic>swarmrl/actor_status</topic>"
      "</topics><partitions><partition>run1</partition></partitions>");
  EXPECT_EQ(section(actor, "subscribe").find("swarmrl/trajectories"), std::string::npos);
  EXPECT_NE(section(actor, "subscribe").find("swarmrl/weights"), std::string::npos);

  const auto monitor = permissions_of("monitor");
  EXPECT_EQ(section(monitor, "publish"), "");  // a monitor only reads
  EXPECT_NE(section(monitor, "subscribe").find("swarmrl/progress"), std::string::npos);
  for (const auto* doc : {&learner, &actor, &monitor}) {
    EXPECT_NE(doc->find("<default>DENY</default>"), std::string::npos);
  }
}

// uav-K may write commands and health only in its own partition (RUN/uav-K)
// and reads the state and the weights; the mission writes the state and reads
// every UAV's partition.
TEST(Documents, AUavWritesOnlyInItsOwnPartitionAndTheMissionReadsThemAll) {
  // identity, element, its topics, its partitions
  const std::vector<std::array<std::string, 4>> expected{
      {"uav-1", "publish", "swarmrl/uav_command swarmrl/uav_health", "run1/uav-1"},
      {"uav-1", "subscribe", "swarmrl/mission_state swarmrl/weights", "run1"},
      {"mission", "publish", "swarmrl/mission_state", "run1"},
      {"mission", "subscribe", "swarmrl/uav_command swarmrl/uav_health", "run1/uav-*"}};
  for (const auto& [identity, element, topics, partition] : expected) {
    std::string want = "<" + element + "><topics>";
    std::istringstream names(topics);
    for (std::string t; names >> t;) want += "<topic>" + t + "</topic>";
    want += "</topics><partitions><partition>" + partition + "</partition></partitions>";
    EXPECT_EQ(section(permissions_of(identity), element), want) << identity << " " << element;
  }
  EXPECT_NE(section(permissions_of("monitor"), "subscribe").find("swarmrl/mission_state"),
            std::string::npos);
  EXPECT_EQ(section(permissions_of("actor-0"), "subscribe").find("swarmrl/mission_state"),
            std::string::npos);
  // Every mission topic has a rule of its own; the state is encrypted.
  const auto governance = governance_xml(Protection::data);
  for (const char* topic : {"swarmrl/mission_state", "swarmrl/uav_command", "swarmrl/uav_health"})
    EXPECT_NE(governance.find(std::string("<topic_expression>") + topic), std::string::npos);
  const auto state = governance.find("<topic_expression>swarmrl/mission_state");
  EXPECT_EQ(governance.substr(governance.find("<metadata_protection_kind>", state), 33),
            "<metadata_protection_kind>ENCRYPT");
}

TEST(Documents, UnknownIdentitiesAreRefused) {
  EXPECT_THROW(role_of("actor-"), std::invalid_argument);
  EXPECT_THROW(role_of("actor-x"), std::invalid_argument);
  EXPECT_THROW(role_of("root"), std::invalid_argument);
  EXPECT_EQ(role_of("actor-12"), Role::actor);
  EXPECT_THROW(role_of("uav-"), std::invalid_argument);
  EXPECT_THROW(role_of("uav-1x"), std::invalid_argument);
  EXPECT_EQ(role_of("uav-3"), Role::uav);
  EXPECT_EQ(role_of("mission"), Role::mission);
}

TEST(Documents, GovernanceEncryptsWeightsAndTrajectoriesAndFullEncryptsEveryMessage) {
  const auto data = governance_xml(Protection::data);
  for (const char* topic : {"swarmrl/weights", "swarmrl/trajectories"}) {
    EXPECT_EQ(metadata_protection_of(data, topic), "ENCRYPT") << topic;
  }
  EXPECT_NE(data.find("<allow_unauthenticated_participants>false"), std::string::npos);
  EXPECT_NE(data.find("<discovery_protection_kind>ENCRYPT"), std::string::npos);
  EXPECT_NE(data.find("<rtps_protection_kind>NONE"), std::string::npos);
  EXPECT_NE(governance_xml(Protection::full).find("<rtps_protection_kind>ENCRYPT"),
            std::string::npos);
  EXPECT_THROW(parse_protection("some"), std::invalid_argument);
}

}  // namespace
}  // namespace swarmrl::security
