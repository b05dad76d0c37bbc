#include "tf/service/security_options.hpp"

#include <filesystem>

#include <algorithm>
#include <ctime>
#include <stdexcept>

#include "tf/security/layout.hpp"
#include "tf/security/pki.hpp"

namespace tf::service {

void add_security_options(CLI::App& app, SecurityOptions& o, const std::string& default_identity) {
  o.identity = default_identity;
  app.add_option("--security", o.dir,
                 "DDS Security directory (`trustfly security init`); default: unsecured");
  app.add_option("--identity", o.identity, "identity in the --security directory")->capture_default_str();
}

dds::SecurityFiles security_files(const SecurityOptions& o, std::uint32_t domain_id) {
  if (o.dir.empty()) return {};
  const security::Layout layout(std::filesystem::absolute(o.dir).lexically_normal());
  const security::ParticipantFiles f = layout.participant_files(o.identity);
  // The plugins refuse an expired, foreign or mismatched credential with a code and a
  // terse line; check first and say which file is wrong and why.
  const auto checked = security::preflight_identity(layout.dir(), o.identity, std::time(nullptr));
  if (!checked.ok()) {
    std::string text = "identity '" + o.identity + "' of " + layout.dir().string() + " cannot be used:";
    for (const auto& p : checked.problems) text += "\n  " + p;
    throw std::runtime_error(text);
  }
  if (std::find(checked.domains.begin(), checked.domains.end(), domain_id) == checked.domains.end()) {
    std::string granted;
    for (auto d : checked.domains) granted += (granted.empty() ? "" : ", ") + std::to_string(d);
    throw std::runtime_error(layout.governance().string() + " grants DDS domain " + granted + ", not " +
                             std::to_string(domain_id) + " (make a PKI for it: trustfly security init DIR --manifest M "
                             "--domain " + std::to_string(domain_id) + ")");
  }
  return {f.identity_ca, f.identity_certificate, f.private_key, f.permissions_ca, f.governance, f.permissions};
}

}  // namespace tf::service
