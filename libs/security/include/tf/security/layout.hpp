#pragma once
// Where the files of a security directory live (`trustfly security init DIR`):
//   DIR/ca/identity_ca.pem, identity_ca_key.pem      signs the identity certificates
//   DIR/ca/permissions_ca.pem, permissions_ca_key.pem signs governance and permissions
//   DIR/governance.xml, governance.p7s               the domain's rules (S/MIME signed)
//   DIR/identities/NAME/cert.pem, key.pem            one identity per service/operator
//   DIR/identities/NAME/permissions.xml, .p7s        what NAME may publish and subscribe
//   DIR/identities/NAME/role                         its role (a word from the topic table)
// A participant needs identity_ca.pem, permissions_ca.pem, governance.p7s and its own
// identity directory; the CA keys stay with whoever signs (they are never read by a
// participant).
#include <filesystem>
#include <string>
#include <vector>

namespace tf::security {

/// The files one participant is configured with (DDS Security builtin plugins).
struct ParticipantFiles {
  std::filesystem::path identity_ca;
  std::filesystem::path identity_certificate;
  std::filesystem::path private_key;
  std::filesystem::path permissions_ca;
  std::filesystem::path governance;   ///< signed (.p7s)
  std::filesystem::path permissions;  ///< signed (.p7s)
};

class Layout {
 public:
  explicit Layout(std::filesystem::path dir) : dir_(std::move(dir)) {}
  const std::filesystem::path& dir() const { return dir_; }
  std::filesystem::path ca_dir() const { return dir_ / "ca"; }
  std::filesystem::path identity_ca() const { return ca_dir() / "identity_ca.pem"; }
  std::filesystem::path identity_ca_key() const { return ca_dir() / "identity_ca_key.pem"; }
  std::filesystem::path permissions_ca() const { return ca_dir() / "permissions_ca.pem"; }
  std::filesystem::path permissions_ca_key() const { return ca_dir() / "permissions_ca_key.pem"; }
  std::filesystem::path governance_xml() const { return dir_ / "governance.xml"; }
  std::filesystem::path governance() const { return dir_ / "governance.p7s"; }
  std::filesystem::path identities_dir() const { return dir_ / "identities"; }
  std::filesystem::path identity_dir(const std::string& name) const { return identities_dir() / name; }
  std::filesystem::path certificate(const std::string& name) const { return identity_dir(name) / "cert.pem"; }
  std::filesystem::path private_key(const std::string& name) const { return identity_dir(name) / "key.pem"; }
  std::filesystem::path permissions_xml(const std::string& name) const { return identity_dir(name) / "permissions.xml"; }
  std::filesystem::path permissions(const std::string& name) const { return identity_dir(name) / "permissions.p7s"; }
  std::filesystem::path role_file(const std::string& name) const { return identity_dir(name) / "role"; }

  /// Names of the identity directories present, sorted.
  std::vector<std::string> identity_names() const;

  /// The files identity `name` starts a participant with. Throws std::runtime_error
  /// naming the first missing file (and suggesting `trustfly security init`).
  ParticipantFiles participant_files(const std::string& name) const;

 private:
  std::filesystem::path dir_;
};

/// An identity name is used as a directory name and in the certificate subject:
/// lower-case letters, digits, '-' and '_'. Throws std::invalid_argument otherwise.
void check_identity_name(const std::string& name);

/// The certificate subject of an identity, OpenSSL's `-subj` form: /O=trustfly/CN=NAME.
std::string subject_for(const std::string& name);
/// The same as the permissions document's subject_name: CN=NAME,O=trustfly.
std::string permissions_subject_for(const std::string& name);

}  // namespace tf::security
