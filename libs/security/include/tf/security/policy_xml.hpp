#pragma once
// The DDS Security governance and permissions documents of a trustfly domain, as XML
// text (OMG DDS Security 1.1, 9.4.1.2 and 9.4.1.3), generated from who writes and who
// reads each topic. Signing them is pki_init's job.
#include <cstdint>
#include <ctime>
#include <string>
#include <string_view>
#include <vector>

namespace tf::security {

/// Protection of a topic's serialized data on the wire.
enum class Protection { kNone, kSign, kEncrypt };
const char* governance_word(Protection p);  ///< NONE, SIGN, ENCRYPT

struct TopicAccess {
  std::string id;    ///< short id, e.g. "esn_weights" (for the protection choice)
  std::string name;  ///< DDS topic name, e.g. "trustfly/learner/esn_weights"
  std::vector<std::string> writer_roles;
  std::vector<std::string> reader_roles;
};

/// How the samples of a topic are protected (docs/security.md says why per topic).
Protection data_protection(std::string_view topic_id);

/// How the topic's submessages (heartbeats, acknacks, gaps) are protected: signed for
/// the topics operators write (the ones foreign programs write), not otherwise.
Protection metadata_protection(const TopicAccess& topic);

/// Governance: only authenticated participants with valid permissions join `domain_id`;
/// discovery and liveliness encrypted; read and write access control on every topic;
/// each trustfly topic's data and submessages protected as data_protection() and
/// metadata_protection() say, every other topic's data encrypted.
std::string governance_xml(std::uint32_t domain_id, const std::vector<TopicAccess>& topics);

/// The permissions of identity `name` with role `role` on `domain_id`: publish exactly
/// the topics whose writer roles include `role`, subscribe exactly those whose reader
/// roles do, deny everything else; valid from `not_before` to `not_after` (UTC).
/// Throws std::invalid_argument when the role appears in no row (a typo would otherwise
/// make an identity that can do nothing).
std::string permissions_xml(const std::string& name, const std::string& role, std::uint32_t domain_id,
                            const std::vector<TopicAccess>& topics, std::time_t not_before, std::time_t not_after);

/// Splits a space-separated role list.
std::vector<std::string> split_roles(std::string_view text);

}  // namespace tf::security
