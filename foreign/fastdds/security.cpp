#include "security.hpp"

#include <filesystem>
#include <fstream>
#include <stdexcept>

namespace tf::foreign {
namespace {

namespace fs = std::filesystem;

std::string file_uri(const fs::path& path, const std::string& what) {
  std::error_code ec;
  if (!fs::is_regular_file(path, ec))
    throw std::invalid_argument(what + ": " + path.string() +
                                " is missing (make the directory with `trustfly security init DIR --manifest M "
                                "--operators NAME`)");
  if (!std::ifstream(path).good()) throw std::invalid_argument(what + ": " + path.string() + " is not readable");
  // Fast DDS reads only "file://" URIs (PKIDH.cpp: "Unsupported URI format" otherwise).
  return "file://" + fs::absolute(path).lexically_normal().string();
}

}  // namespace

std::vector<Property> security_properties(const PeerSecurity& s) {
  if (s.identity.empty()) throw std::invalid_argument("--security needs --identity NAME (an operator identity of the directory)");
  if (s.identity.find_first_of("/\\") != std::string::npos || s.identity == "." || s.identity == "..")
    throw std::invalid_argument("--identity: '" + s.identity + "' is not an identity name");
  const fs::path dir(s.dir);
  if (!fs::is_directory(dir)) throw std::invalid_argument("--security: " + s.dir + " is not a directory");
  const fs::path own = dir / "identities" / s.identity;
  if (!fs::is_directory(own))
    throw std::invalid_argument("--identity: no identity '" + s.identity + "' in " + (dir / "identities").string() +
                                " (add it with `trustfly security init ... --operators " + s.identity + " --force`)");
  const std::string auth = "dds.sec.auth.builtin.PKI-DH.";
  const std::string access = "dds.sec.access.builtin.Access-Permissions.";
  return {
      {"dds.sec.auth.plugin", "builtin.PKI-DH"},
      {auth + "identity_ca", file_uri(dir / "ca" / "identity_ca.pem", "identity CA")},
      {auth + "identity_certificate", file_uri(own / "cert.pem", "certificate")},
      {auth + "private_key", file_uri(own / "key.pem", "private key")},
      {"dds.sec.access.plugin", "builtin.Access-Permissions"},
      {access + "permissions_ca", file_uri(dir / "ca" / "permissions_ca.pem", "permissions CA")},
      {access + "governance", file_uri(dir / "governance.p7s", "signed governance")},
      {access + "permissions", file_uri(own / "permissions.p7s", "signed permissions")},
      {"dds.sec.crypto.plugin", "builtin.AES-GCM-GMAC"},
  };
}

}  // namespace tf::foreign
