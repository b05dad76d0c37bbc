// `trustfly topics`: the topic table (names, types, QoS), or the IDL contract itself, or
// (--discover) what is actually on a domain: participants with their vendor, topics and
// types, endpoints with their QoS, and the pairs that can never match.
#include <chrono>
#include <cstdio>
#include <map>
#include <memory>
#include <set>
#include <string>
#include <thread>

#include "commands.hpp"
#include "tf/dds/compatibility.hpp"
#include "tf/dds/discovery.hpp"
#include "tf/dds/error.hpp"
#include "tf/dds/participant.hpp"
#include "tf/dds/topic_table.hpp"
#include "tf/idl/idl_text.hpp"
#include "tf/service/security_options.hpp"
#include "tf/service/cli_checks.hpp"

namespace tf::cli {
namespace {

struct TopicsOptions {
  bool show_idl = false;
  bool discover = false;
  std::uint32_t domain_id = 0;
  double wait_s = 2.0;
  std::string dds_config;
  service::SecurityOptions security;
};

std::string participant_label(const dds::Guid& participant, const std::map<dds::Guid, std::string>& names) {
  dds::Guid key = participant;
  std::fill(key.bytes.begin() + 12, key.bytes.end(), std::uint8_t{0});
  const auto it = names.find(key);
  std::string label = participant.str().substr(0, 26);  // the 12-byte prefix
  if (it != names.end() && !it->second.empty()) label += " '" + it->second + "'";
  return label + " (" + dds::vendor_name(participant.vendor_id()) + ")";
}

int discover(const TopicsOptions& o) {
  dds::ParticipantOptions options{o.domain_id, o.dds_config};
  options.watch_compatibility = false;  // this command reports mismatches itself
  options.security = service::security_files(o.security, o.domain_id);
  dds::Participant participant(options);
  dds::BuiltinTopics builtin(participant);
  dds_guid_t own{};
  dds::check(dds_get_guid(participant.handle(), &own), "reading own GUID");
  const dds::Guid self = dds::Guid::from(own);

  // Discovery is asynchronous: listen for a while, then report what was seen.
  const auto until = std::chrono::steady_clock::now() + std::chrono::duration<double>(o.wait_s);
  while (std::chrono::steady_clock::now() < until) std::this_thread::sleep_for(std::chrono::milliseconds(50));

  std::map<dds::Guid, std::string> names;  // participant prefix (entity id zeroed) -> name
  std::vector<dds::DiscoveredParticipant> participants;
  for (auto& p : builtin.participants()) {
    if (p.guid.same_participant(self)) continue;
    dds::Guid key = p.guid;
    std::fill(key.bytes.begin() + 12, key.bytes.end(), std::uint8_t{0});
    names[key] = p.name;
    participants.push_back(std::move(p));
  }
  std::vector<dds::DiscoveredEndpoint> endpoints = builtin.publications();
  for (auto& s : builtin.subscriptions()) endpoints.push_back(std::move(s));
  std::erase_if(endpoints, [&](const dds::DiscoveredEndpoint& e) { return e.participant.same_participant(self); });

  std::printf("DDS domain %u (%s), listened %.1f s\n\n", o.domain_id,
              dds::describe_config_choice(options).c_str(), o.wait_s);
  std::printf("PARTICIPANTS (%zu)\n", participants.size());
  std::printf("  %-35s %-6s %-22s %s\n", "GUID", "VENDOR", "VENDOR NAME", "NAME");
  for (const auto& p : participants) {
    char vendor[8];
    std::snprintf(vendor, sizeof vendor, "0x%04x", p.guid.vendor_id());
    std::printf("  %-35s %-6s %-22s %s\n", p.guid.str().c_str(), vendor, dds::vendor_name(p.guid.vendor_id()).c_str(),
                p.name.empty() ? "-" : p.name.c_str());
  }

  struct TopicRow {
    std::set<std::string> types;
    int writers = 0, readers = 0;
    std::set<std::string> vendors;
  };
  std::map<std::string, TopicRow> topics;
  for (const auto& e : endpoints) {
    auto& row = topics[e.topic_name];
    row.types.insert(e.type_name);
    (e.writer ? row.writers : row.readers) += 1;
    row.vendors.insert(dds::vendor_name(e.guid.vendor_id()));
  }
  std::printf("\nTOPICS (%zu)\n", topics.size());
  std::printf("  %-46s %-32s %-7s %-7s %s\n", "TOPIC", "TYPE", "WRITERS", "READERS", "VENDORS");
  for (const auto& [name, row] : topics) {
    std::string types, vendors;
    for (const auto& t : row.types) types += (types.empty() ? "" : ", ") + t;
    for (const auto& v : row.vendors) vendors += (vendors.empty() ? "" : ", ") + v;
    std::printf("  %-46s %-32s %-7d %-7d %s%s\n", name.c_str(), types.c_str(), row.writers, row.readers, vendors.c_str(),
                dds::find_topic_by_name(name) == nullptr ? "  [not a trustfly topic]" : "");
  }

  std::printf("\nENDPOINTS (%zu)\n", endpoints.size());
  for (const auto& e : endpoints) {
    std::printf("  %s %s [%s] of %s\n      %s\n", e.writer ? "writer" : "reader", e.topic_name.c_str(), e.type_name.c_str(),
                participant_label(e.participant, names).c_str(), e.qos.str().c_str());
  }

  // Mismatches on trustfly topics: a type other than the contract's, or a writer/reader
  // pair whose QoS can never match.
  std::vector<std::string> warnings;
  for (const auto& e : endpoints) {
    const auto* spec = dds::find_topic_by_name(e.topic_name);
    if (spec != nullptr && e.type_name != spec->type_name)
      warnings.push_back("topic '" + e.topic_name + "': " + participant_label(e.participant, names) + " " +
                         (e.writer ? "writes" : "reads") + " type '" + e.type_name + "', the contract says '" +
                         std::string(spec->type_name) + "'");
  }
  for (const auto& w : endpoints) {
    if (!w.writer || dds::find_topic_by_name(w.topic_name) == nullptr) continue;
    for (const auto& r : endpoints) {
      if (r.writer || r.topic_name != w.topic_name || r.type_name != w.type_name) continue;
      const auto mismatches = dds::qos_mismatches(w.qos, r.qos);
      if (mismatches.empty()) continue;
      std::string text;
      for (const auto& m : mismatches) text += (text.empty() ? "" : "; ") + m;
      warnings.push_back("topic '" + w.topic_name + "': writer of " + participant_label(w.participant, names) +
                         " and reader of " + participant_label(r.participant, names) + " can never match: " + text);
    }
  }
  std::printf("\nWARNINGS (%zu)\n", warnings.size());
  for (const auto& w : warnings) std::printf("  WARNING: %s\n", w.c_str());
  return 0;
}

}  // namespace

void register_topics(CLI::App& app, Action& action) {
  auto* cmd = app.add_subcommand("topics", "print every trustfly topic with its type and QoS");
  auto o = std::make_shared<TopicsOptions>();
  cmd->add_flag("--idl", o->show_idl, "print the IDL contract (idl/trustfly.idl) instead");
  cmd->add_flag("--discover", o->discover,
                "list the participants (with vendor), topics, types and endpoints present on a DDS domain, "
                "from the built-in topics; foreign DDS vendors included");
  cmd->add_option("--domain", o->domain_id, "with --discover: DDS domain id")
      ->check(service::dds_domain_id())
      ->capture_default_str();
  cmd->add_option("--wait", o->wait_s, "with --discover: seconds to listen before reporting")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  cmd->add_option("--dds-config", o->dds_config,
                  "with --discover: Cyclone DDS configuration (XML or file:// URI); default: $CYCLONEDDS_URI or "
                  "built-in loopback");
  service::add_security_options(*cmd, o->security, "tools");
  cmd->callback([&action, o] {
    action = [o] {
      if (o->discover) return discover(*o);
      if (o->show_idl) {
        const auto text = tf::idl::trustfly_idl_text();
        std::fwrite(text.data(), 1, text.size(), stdout);
        return 0;
      }
      std::fputs(tf::dds::format_topic_table().c_str(), stdout);
      std::puts("\nDeadlines are the 500 Hz real-time defaults; lockstep runs drop them. "
                "'-' means none/infinite.");
      return 0;
    };
  });
}

}  // namespace tf::cli
