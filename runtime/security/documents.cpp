#include "runtime/security/documents.h"

#include <sstream>
#include <stdexcept>
#include <vector>

#include "runtime/transport/transport.h"

namespace swarmrl::security {

namespace {

constexpr const char* kXmlHead =
    "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
    "<dds xmlns:xsi=\"http://www.w3.org/2001/XMLSchema-instance\" "
    "xsi:noNamespaceSchemaLocation=\"";
// Domain ids 0..kMaxSecureDomain (Cyclone refuses a larger max as unparsable).
const std::string kDomains = "<domains><id_range><min>0</min><max>" +
                             std::to_string(kMaxSecureDomain) + "</max></id_range></domains>";

// Weights and trajectories (the model and the data) are encrypted at the
// submessage level (metadata_protection_kind ENCRYPT: AES-GCM over the whole
// DATA submessage, payload included). Measured on Debian 12's vendors:
// payload-level encryption (data_protection_kind ENCRYPT) does not cross
// vendors (a Fast DDS learner never received a Cyclone actor's fragments, a
// Cyclone learner's weights never reached Fast DDS actors), and a SIGN
// payload failed in Fast DDS 2.9 even between Fast DDS participants ("Error
// decoding encoded payload" on every control sample). The small topics are
// not protected on their own; their writers and readers are still
// access-controlled, and Protection::full encrypts every RTPS message.
struct TopicRule {
  const char* topic;
  const char* metadata_protection;
};
// The mission's state (where the vehicles are) is encrypted like the model;
// a command or a health sample is small and only uav-K may write it.
constexpr TopicRule kTopicRules[] = {
    {transport::kWeightsTopic, "ENCRYPT"},  {transport::kTrajectoriesTopic, "ENCRYPT"},
    {transport::kActorStatusTopic, "NONE"}, {transport::kProgressTopic, "NONE"},
    {transport::kControlTopic, "NONE"},     {transport::kMissionStateTopic, "ENCRYPT"},
    {transport::kUavCommandTopic, "NONE"},  {transport::kUavHealthTopic, "NONE"},
};

// One allow rule's publish or subscribe element: its topics in the
// partitions <runs><suffix> for each suffix ("": the swarm's runs themselves).
struct TopicGrant {
  const char* element;  // "publish" | "subscribe"
  std::vector<const char*> topics;
  std::vector<std::string> suffixes;
};

std::vector<TopicGrant> grants_of(const std::string& identity) {
  using namespace transport;
  switch (role_of(identity)) {
    case Role::learner:
      // progress: a learner watches for a second learner of its run.
      return {{"publish", {kWeightsTopic, kProgressTopic, kControlTopic}, {""}},
              {"subscribe",
               {kTrajectoriesTopic, kActorStatusTopic, kControlTopic, kProgressTopic},
               {""}}};
    case Role::actor:
      return {{"publish", {kTrajectoriesTopic, kActorStatusTopic}, {""}},
              {"subscribe", {kWeightsTopic, kControlTopic}, {""}}};
    case Role::monitor:
      return {{"subscribe", {kActorStatusTopic, kProgressTopic, kMissionStateTopic}, {""}}};
    case Role::mission:
      return {{"publish", {kMissionStateTopic}, {""}},
              {"subscribe", {kUavCommandTopic, kUavHealthTopic}, {"/uav-*"}}};
    case Role::uav:
      // Commands and health only in its own partition, RUN/uav-K
      // (transport::uav_partition); the learner's weights, to fly the policy
      // being trained.
      return {{"publish", {kUavCommandTopic, kUavHealthTopic}, {"/" + identity}},
              {"subscribe", {kMissionStateTopic, kWeightsTopic}, {""}}};
    case Role::bench: {  // `swarmrl bench transport`'s two ends: every training topic both ways
      const std::vector<const char*> all{kWeightsTopic, kTrajectoriesTopic, kActorStatusTopic,
                                         kProgressTopic, kControlTopic};
      return {{"publish", all, {""}}, {"subscribe", all, {""}}};
    }
  }
  return {};
}

void topic_list(std::ostringstream& xml, const TopicGrant& grant, const std::string& runs) {
  xml << "        <" << grant.element << "><topics>";
  for (const char* t : grant.topics) xml << "<topic>" << t << "</topic>";
  xml << "</topics><partitions>";
  for (const auto& suffix : grant.suffixes)
    xml << "<partition>" << runs << suffix << "</partition>";
  xml << "</partitions></" << grant.element << ">\n";
}

}  // namespace

Protection parse_protection(const std::string& text) {
  if (text == "data") return Protection::data;
  if (text == "full") return Protection::full;
  throw std::invalid_argument("protection '" + text + "': expected data or full");
}

const char* protection_name(Protection p) { return p == Protection::full ? "full" : "data"; }

Role role_of(const std::string& identity) {
  if (identity == "learner") return Role::learner;
  if (identity == "monitor") return Role::monitor;
  if (identity == "mission") return Role::mission;
  const auto numbered = [&identity](const std::string& prefix) {
    return identity.starts_with(prefix) && identity.size() > prefix.size() &&
           identity.find_first_not_of("0123456789", prefix.size()) == std::string::npos;
  };
  if (numbered("actor-")) return Role::actor;
  if (numbered("uav-")) return Role::uav;
  if (identity.starts_with("bench-")) return Role::bench;
  throw std::invalid_argument(
      "identity '" + identity +
      "': expected learner, monitor, actor-K, mission or uav-K (K = 0, 1, ...)");
}

std::string governance_xml(Protection protection) {
  const bool full = protection == Protection::full;
  std::ostringstream xml;
  xml << kXmlHead
      << "http://www.omg.org/spec/DDS-SECURITY/20170901/omg_shared_ca_governance.xsd\">\n"
      << "  <domain_access_rules>\n    <domain_rule>\n      " << kDomains << "\n"
      << "      <allow_unauthenticated_participants>false</allow_unauthenticated_participants>\n"
      << "      <enable_join_access_control>true</enable_join_access_control>\n"
      << "      <discovery_protection_kind>ENCRYPT</discovery_protection_kind>\n"
      << "      <liveliness_protection_kind>ENCRYPT</liveliness_protection_kind>\n"
      << "      <rtps_protection_kind>" << (full ? "ENCRYPT" : "NONE")
      << "</rtps_protection_kind>\n"
      << "      <topic_access_rules>\n";
  for (const auto& rule : kTopicRules) {
    xml << "        <topic_rule><topic_expression>" << rule.topic << "</topic_expression>"
        << "<enable_discovery_protection>true</enable_discovery_protection>"
        << "<enable_liveliness_protection>true</enable_liveliness_protection>"
        << "<enable_read_access_control>true</enable_read_access_control>"
        << "<enable_write_access_control>true</enable_write_access_control>"
        << "<metadata_protection_kind>" << rule.metadata_protection << "</metadata_protection_kind>"
        << "<data_protection_kind>NONE</data_protection_kind></topic_rule>\n";
  }
  xml << "      </topic_access_rules>\n    </domain_rule>\n  </domain_access_rules>\n</dds>\n";
  return xml.str();
}

std::string permissions_xml(const std::string& identity, const std::vector<Grant>& grants) {
  const std::vector<TopicGrant> topic_grants = grants_of(identity);
  std::ostringstream xml;
  xml << kXmlHead
      << "http://www.omg.org/spec/DDS-SECURITY/20170901/omg_shared_ca_permissions.xsd\">\n"
      << "  <permissions>\n";
  for (const auto& grant : grants) {
    xml << "    <grant name=\"" << grant.name << "\">\n"
        << "      <subject_name>" << grant.subject << "</subject_name>\n"
        << "      <validity><not_before>" << grant.not_before << "</not_before><not_after>"
        << grant.not_after << "</not_after></validity>\n"
        << "      <allow_rule>\n        " << kDomains << "\n";
    for (const auto& topics : topic_grants) topic_list(xml, topics, grant.partition);
    xml << "      </allow_rule>\n      <default>DENY</default>\n    </grant>\n";
  }
  xml << "  </permissions>\n</dds>\n";
  return xml.str();
}

}  // namespace swarmrl::security
