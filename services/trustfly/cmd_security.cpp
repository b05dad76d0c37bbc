// `trustfly security init DIR --manifest M` and `trustfly security check DIR`: the DDS
// Security material of a service set (docs/security.md). The work is in libs/security;
// this file maps the command line, the manifests and the topic table onto it.
#include <cstdio>
#include <ctime>
#include <memory>
#include <set>
#include <sstream>
#include <thread>

#include "commands.hpp"
#include "tf/dds/topic_table.hpp"
#include "tf/deploy/manifest_loader.hpp"
#include "tf/security/layout.hpp"
#include "tf/security/pki.hpp"

namespace tf::cli {
namespace {

struct SecurityInitOptions {
  std::string dir;
  std::vector<std::string> manifests;
  std::vector<std::string> operators;
  std::optional<std::uint32_t> domain;
  int days = 365;
  bool replay = false;
  bool force = false;
};

std::vector<security::TopicAccess> topic_access() {
  std::vector<security::TopicAccess> topics;
  for (const auto& t : dds::topic_table()) {
    topics.push_back({std::string(t.id), std::string(t.name), security::split_roles(t.writer_roles),
                      security::split_roles(t.reader_roles)});
  }
  return topics;
}

std::string role_of_executable(const std::string& executable) {
  constexpr std::string_view prefix = "trustfly-";
  return executable.substr(prefix.size());  // trustfly-controller -> controller
}

int run_init(const SecurityInitOptions& o) {
  security::InitOptions init;
  init.dir = o.dir;
  init.days = o.days;
  init.force = o.force;
  init.topics = topic_access();
  std::set<std::string> taken;
  auto add = [&](const std::string& name, const std::string& role, const std::string& from) {
    if (!taken.insert(name).second) {
      // Two hosts' manifests may both name e.g. a logger: the same identity serves both.
      for (const auto& id : init.identities) {
        if (id.name == name && id.role != role)
          throw std::invalid_argument(from + ": identity '" + name + "' is both a " + id.role + " and a " + role);
      }
      return;
    }
    init.identities.push_back({name, role});
  };
  std::optional<std::uint32_t> domain = o.domain;
  deploy::LoadOptions lo;
  lo.cpu_count = std::max(1u, std::thread::hardware_concurrency());
  for (const auto& path : o.manifests) {
    const deploy::Manifest m = deploy::load_manifest(path, lo);
    if (!o.domain) {
      if (domain && *domain != m.domain_id)
        throw std::invalid_argument(path + ": domain " + std::to_string(m.domain_id) + ", but an earlier manifest has " +
                                    std::to_string(*domain) + " (one governance covers one domain; pass --domain)");
      domain = m.domain_id;
    }
    for (const auto& s : m.services) add(s.name, role_of_executable(s.executable), path);
  }
  add("launcher", "launcher", "the launcher (trustfly up)");
  add("tools", "tools", "the read-only tools (status, topics, log recorders of other people)");
  add("viewer", "viewer", "the live viewer");
  if (o.replay) add("replay", "replay", "--replay");
  for (const auto& op : o.operators) add(op, "operator", "--operators");
  init.domain_id = domain.value_or(0);
  security::init_pki(init);
  std::printf("%s: identity CA, permissions CA, governance for domain %u, %zu identities, valid %d day(s):\n",
              o.dir.c_str(), init.domain_id, init.identities.size(), o.days);
  for (const auto& id : init.identities) std::printf("  %-16s role %s\n", id.name.c_str(), id.role.c_str());
  std::printf("check it with: trustfly security check %s\n", o.dir.c_str());
  return 0;
}

int run_check(const std::string& dir, bool quiet) {
  const auto result = security::check_pki(dir, std::time(nullptr));
  if (!quiet) {
    for (const auto& n : result.notes) std::printf("ok: %s\n", n.c_str());
  }
  for (const auto& p : result.problems) std::fprintf(stderr, "error: %s\n", p.c_str());
  if (!result.ok()) {
    std::fprintf(stderr, "%s: %zu problem(s)\n", dir.c_str(), result.problems.size());
    return 1;
  }
  std::printf("%s: every signature, validity period, key and subject checked\n", dir.c_str());
  return 0;
}

}  // namespace

void register_security(CLI::App& app, Action& action) {
  auto* cmd = app.add_subcommand("security", "DDS Security material: identities, governance, permissions");
  cmd->require_subcommand(1);

  auto init = std::make_shared<SecurityInitOptions>();
  auto* init_cmd = cmd->add_subcommand(
      "init", "create the CAs, one identity per service of the manifest(s) and per operator, and the signed "
              "governance and permissions documents");
  init_cmd->add_option("dir", init->dir, "directory to create them in")->required();
  init_cmd->add_option("--manifest", init->manifests, "deploy manifest(s) whose services get identities (repeatable)")
      ->required()
      ->check(CLI::ExistingFile);
  init_cmd->add_option("--operators", init->operators, "operator identities (may publish setpoints and ground-effect "
                                                       "selections), comma separated")
      ->delimiter(',');
  init_cmd->add_option("--domain", init->domain, "DDS domain id of the governance (default: the manifests')");
  init_cmd->add_option("--days", init->days, "validity of CAs, certificates and permissions, days")
      ->check(CLI::Range(1, 36500))
      ->capture_default_str();
  init_cmd->add_flag("--replay", init->replay, "also an identity for `trustfly replay` (it may write the recorded topics)");
  init_cmd->add_flag("--force", init->force, "replace a PKI already in DIR");
  init_cmd->callback([&action, init] { action = [init] { return run_init(*init); }; });

  auto dir = std::make_shared<std::string>();
  auto quiet = std::make_shared<bool>(false);
  auto* check_cmd = cmd->add_subcommand(
      "check", "verify every signature, expiry, key and that each permissions subject matches its certificate");
  check_cmd->add_option("dir", *dir, "security directory")->required();
  check_cmd->add_flag("--quiet", *quiet, "print only problems");
  check_cmd->callback([&action, dir, quiet] { action = [dir, quiet] { return run_check(*dir, *quiet); }; });
}

}  // namespace tf::cli
