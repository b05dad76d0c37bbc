#pragma once
// Making and checking a security directory (layout.hpp) for one DDS domain.
#include <cstdint>
#include <ctime>
#include <filesystem>
#include <string>
#include <vector>

#include "tf/security/policy_xml.hpp"

namespace tf::security {

struct IdentitySpec {
  std::string name;  ///< certificate CN and directory name
  std::string role;  ///< a role of the topic table (what it may publish/subscribe)
};

struct InitOptions {
  std::filesystem::path dir;
  std::uint32_t domain_id = 0;
  std::vector<IdentitySpec> identities;
  std::vector<TopicAccess> topics;
  int days = 365;       ///< validity of the CAs, certificates and permissions, [1, 36500]
  bool force = false;   ///< replace an existing PKI in `dir`
};

/// Creates the identity CA, the permissions CA, a key and certificate per identity (EC
/// prime256v1, signed by the identity CA), the governance document and a permissions
/// document per identity, both S/MIME-signed by the permissions CA. Private keys are
/// written with mode 0600. Throws std::runtime_error if `dir` already holds a PKI and
/// `force` is false, or when an identity name is repeated or invalid, or openssl fails.
void init_pki(const InitOptions& options);

struct CheckResult {
  std::vector<std::string> notes;     ///< what was verified, one line each
  std::vector<std::string> problems;  ///< "file: what is wrong", one each
  std::vector<std::uint32_t> domains; ///< the domain ids the (verified) governance grants
  bool ok() const { return problems.empty(); }
};

/// Verifies every signature (certificates by the identity CA, governance and
/// permissions by the permissions CA), that nothing has expired or is not yet valid at
/// `now`, that each identity's private key belongs to its certificate and is not
/// readable by others, and that each permissions subject_name names exactly its
/// certificate's subject.
CheckResult check_pki(const std::filesystem::path& dir, std::time_t now);

/// The same for the CAs, the governance and one identity: what a participant starting
/// with identity `name` needs to be true.
CheckResult check_identity(const std::filesystem::path& dir, const std::string& name, std::time_t now);

/// What a participant starting with identity `name` checks first, in-process and in a
/// few milliseconds: the certificate is issued by the identity CA and valid at `now`,
/// the key belongs to it and is 0600, the permissions' subject_name names it, and the
/// domains the governance grants (`domains`). Signatures are left to the plugins (and
/// to check_pki, which runs openssl).
CheckResult preflight_identity(const std::filesystem::path& dir, const std::string& name, std::time_t now);

/// Whether a permissions subject_name ("CN=a,O=b") and an OpenSSL one-line subject
/// ("/O=b/CN=a") name the same components, as the access control plugin compares them.
bool subjects_equal(const std::string& permissions_subject, const std::string& certificate_subject);

/// The domain ids a governance document grants (its <id> elements), from the XML text.
std::vector<std::uint32_t> governance_domains(const std::string& governance_text);

}  // namespace tf::security
