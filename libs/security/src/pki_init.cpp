#include <sys/stat.h>

#include <random>
#include <set>
#include <stdexcept>

#include "file_io.hpp"
#include "openssl_cli.hpp"
#include "tf/security/layout.hpp"
#include "tf/security/pki.hpp"

namespace tf::security {
namespace {

namespace fs = std::filesystem;
using detail::openssl_or_throw;

// EC P-256: the DDS Security builtin authentication accepts it, and its handshake is
// much cheaper than RSA-2048's (start-up time of a set of many participants).
const std::vector<std::string> kNewKey{"-newkey", "ec", "-pkeyopt", "ec_paramgen_curve:prime256v1", "-noenc"};

// Restores the process umask on scope exit; keys are created 0600 from the start.
class PrivateUmask {
 public:
  PrivateUmask() : old_(::umask(077)) {}
  ~PrivateUmask() { ::umask(old_); }
  PrivateUmask(const PrivateUmask&) = delete;
  PrivateUmask& operator=(const PrivateUmask&) = delete;

 private:
  mode_t old_;
};

void make_public(const fs::path& p) {
  fs::permissions(p, fs::perms::owner_read | fs::perms::owner_write | fs::perms::group_read | fs::perms::others_read);
}

void make_ca(const fs::path& cert, const fs::path& key, const std::string& common_name, int days) {
  std::vector<std::string> args{"req", "-x509"};
  args.insert(args.end(), kNewKey.begin(), kNewKey.end());
  args.insert(args.end(), {"-keyout", key.string(), "-out", cert.string(), "-days", std::to_string(days), "-subj",
                           "/O=trustfly/CN=" + common_name, "-addext", "basicConstraints=critical,CA:TRUE",
                           "-addext", "keyUsage=critical,keyCertSign,cRLSign,digitalSignature"});
  openssl_or_throw(args, "creating " + common_name);
  make_public(cert);
}

std::string random_serial() {
  std::random_device rd;
  const unsigned long long high = rd(), low = rd();
  return std::to_string(((high << 32) | low) & 0x7fffffffffffffffULL);
}

void make_identity(const Layout& layout, const std::string& name, int days) {
  const fs::path dir = layout.identity_dir(name);
  fs::create_directories(dir);
  const fs::path csr = dir / "cert.csr", ext = dir / "cert.ext";
  std::vector<std::string> req{"req", "-new"};
  req.insert(req.end(), kNewKey.begin(), kNewKey.end());
  req.insert(req.end(), {"-keyout", layout.private_key(name).string(), "-out", csr.string(), "-subj", subject_for(name)});
  openssl_or_throw(req, "creating the key of identity '" + name + "'");
  detail::write_text(ext,
                     "basicConstraints=critical,CA:FALSE\nkeyUsage=critical,digitalSignature,keyAgreement\n"
                     "subjectKeyIdentifier=hash\nauthorityKeyIdentifier=keyid\n");
  openssl_or_throw({"x509", "-req", "-in", csr.string(), "-CA", layout.identity_ca().string(), "-CAkey",
                    layout.identity_ca_key().string(), "-set_serial", random_serial(), "-days", std::to_string(days),
                    "-extfile", ext.string(), "-out", layout.certificate(name).string()},
                   "signing the certificate of identity '" + name + "'");
  fs::remove(csr);
  fs::remove(ext);
  make_public(layout.certificate(name));
}

void sign(const Layout& layout, const fs::path& xml, const fs::path& p7s, const std::string& what) {
  openssl_or_throw({"smime", "-sign", "-text", "-in", xml.string(), "-out", p7s.string(), "-signer",
                    layout.permissions_ca().string(), "-inkey", layout.permissions_ca_key().string()},
                   "signing " + what);
  make_public(xml);
  make_public(p7s);
}

bool holds_pki(const Layout& layout) {
  std::error_code ec;
  return fs::exists(layout.ca_dir(), ec) || fs::exists(layout.identities_dir(), ec) ||
         fs::exists(layout.governance(), ec);
}

}  // namespace

void init_pki(const InitOptions& o) {
  if (o.days < 1 || o.days > 36500)
    throw std::invalid_argument("--days: expected a whole number of days in [1, 36500], got " + std::to_string(o.days));
  if (o.identities.empty()) throw std::invalid_argument("no identities to create");
  // Cyclone DDS 0.10's governance parser refuses larger ids ("Can not parse governance
  // file (code 137)").
  if (o.domain_id > 230)
    throw std::invalid_argument("DDS domain " + std::to_string(o.domain_id) +
                                ": the DDS Security governance takes domain ids 0..230");
  std::set<std::string> names;
  for (const auto& id : o.identities) {
    check_identity_name(id.name);
    if (!names.insert(id.name).second) throw std::invalid_argument("identity '" + id.name + "' named twice");
  }
  const Layout layout(o.dir);
  if (holds_pki(layout)) {
    if (!o.force)
      throw std::runtime_error(o.dir.string() + " already holds a PKI (" + layout.ca_dir().string() +
                               "); refusing to overwrite it (pass --force to replace it)");
    fs::remove_all(layout.ca_dir());
    fs::remove_all(layout.identities_dir());
    fs::remove(layout.governance());
    fs::remove(layout.governance_xml());
  }
  const PrivateUmask umask_guard;
  fs::create_directories(layout.ca_dir());
  make_ca(layout.identity_ca(), layout.identity_ca_key(), "trustfly identity CA", o.days);
  make_ca(layout.permissions_ca(), layout.permissions_ca_key(), "trustfly permissions CA", o.days);

  detail::write_text(layout.governance_xml(), governance_xml(o.domain_id, o.topics));
  sign(layout, layout.governance_xml(), layout.governance(), "the governance document");

  const std::time_t now = std::time(nullptr);
  const std::time_t until = now + static_cast<std::time_t>(o.days) * 86400;
  for (const auto& id : o.identities) {
    const std::string xml = permissions_xml(id.name, id.role, o.domain_id, o.topics, now, until);
    make_identity(layout, id.name, o.days);
    detail::write_text(layout.permissions_xml(id.name), xml);
    sign(layout, layout.permissions_xml(id.name), layout.permissions(id.name),
         "the permissions of identity '" + id.name + "'");
    detail::write_text(layout.role_file(id.name), id.role + "\n");
    make_public(layout.role_file(id.name));
  }
  for (const fs::path& d : {layout.dir(), layout.identities_dir()})
    fs::permissions(d, fs::perms::owner_all | fs::perms::group_read | fs::perms::group_exec |
                           fs::perms::others_read | fs::perms::others_exec);
  for (const auto& id : o.identities)
    fs::permissions(layout.identity_dir(id.name), fs::perms::owner_all | fs::perms::group_read |
                                                      fs::perms::group_exec | fs::perms::others_read |
                                                      fs::perms::others_exec);
}

}  // namespace tf::security
