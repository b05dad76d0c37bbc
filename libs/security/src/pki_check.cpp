#include <sys/stat.h>

#include <algorithm>
#include <iomanip>
#include <map>
#include <regex>
#include <sstream>

#include "file_io.hpp"
#include "openssl_cli.hpp"
#include "tf/security/layout.hpp"
#include "tf/security/pki.hpp"

namespace tf::security {
namespace {

namespace fs = std::filesystem;
using detail::run_openssl;

std::string first_line(std::string text) {
  while (!text.empty() && (text.back() == '\n' || text.back() == '\r')) text.pop_back();
  const auto nl = text.find('\n');
  return nl == std::string::npos ? text : text.substr(0, nl);
}

std::string trimmed(std::string text) {
  const auto b = text.find_first_not_of(" \t\r\n");
  if (b == std::string::npos) return {};
  const auto e = text.find_last_not_of(" \t\r\n");
  return text.substr(b, e - b + 1);
}

// Name components as the access control plugin compares them: key=value pairs split at
// ',' (the permissions form) or '/' (OpenSSL's one-line form of the certificate).
std::map<std::string, std::string> name_components(const std::string& text, const std::string& separators) {
  std::map<std::string, std::string> parts;
  std::string token;
  auto flush = [&] {
    const auto eq = token.find('=');
    if (eq != std::string::npos) parts[trimmed(token.substr(0, eq))] = trimmed(token.substr(eq + 1));
    token.clear();
  };
  for (char c : text) {
    if (separators.find(c) != std::string::npos) flush();
    else token += c;
  }
  flush();
  return parts;
}

std::string xml_element(const std::string& text, const std::string& element) {
  const std::regex re("<" + element + ">([^<]*)</" + element + ">");
  std::smatch m;
  return std::regex_search(text, m, re) ? trimmed(m[1].str()) : std::string();
}

// "2026-12-21T12:00:00Z" (or without Z: GMT, as the specification says) -> time_t.
bool parse_utc(const std::string& text, std::time_t& out) {
  std::tm tm{};
  std::istringstream in(text);
  in >> std::get_time(&tm, "%Y-%m-%dT%H:%M:%S");
  if (in.fail()) return false;
  out = timegm(&tm);
  return true;
}

class Checker {
 public:
  Checker(const fs::path& dir, std::time_t now) : layout_(dir), now_(now) {}

  // The shared parts (CAs, governance) and identity `name` only.
  CheckResult run_one(const std::string& name) {
    const bool cas = exists(layout_.identity_ca()) & exists(layout_.permissions_ca());
    if (cas) {
      certificate_valid(layout_.identity_ca(), "identity CA");
      certificate_valid(layout_.permissions_ca(), "permissions CA");
      if (exists(layout_.governance())) governance();
      identity(name);
    }
    return result_;
  }

  CheckResult run() {
    if (!fs::is_directory(layout_.dir())) {
      problem(layout_.dir(), "not a directory (make one with `trustfly security init DIR --manifest M`)");
      return result_;
    }
    const bool cas = exists(layout_.identity_ca()) & exists(layout_.permissions_ca());
    if (cas) {
      certificate_valid(layout_.identity_ca(), "identity CA");
      certificate_valid(layout_.permissions_ca(), "permissions CA");
    }
    if (cas && exists(layout_.governance())) governance();
    const auto names = layout_.identity_names();
    if (names.empty()) problem(layout_.identities_dir(), "no identities");
    for (const auto& name : names) {
      if (cas) identity(name);
    }
    return result_;
  }

 private:
  void problem(const fs::path& file, const std::string& what) { result_.problems.push_back(file.string() + ": " + what); }
  void note(const std::string& what) { result_.notes.push_back(what); }

  bool exists(const fs::path& p) {
    std::error_code ec;
    if (fs::is_regular_file(p, ec)) return true;
    problem(p, "missing");
    return false;
  }

  // Not expired and already valid; returns false with a problem otherwise.
  bool certificate_valid(const fs::path& cert, const std::string& what) {
    const auto dates = run_openssl({"x509", "-in", cert.string(), "-noout", "-startdate", "-enddate"});
    if (dates.exit_code != 0) {
      problem(cert, what + " is not a readable PEM certificate: " + first_line(dates.output));
      return false;
    }
    const std::string not_after = xml_free_value(dates.output, "notAfter=");
    const std::string not_before = xml_free_value(dates.output, "notBefore=");
    // The certificate alone as its own trust anchor: openssl then judges only its
    // validity period at `now_`.
    const auto at = run_openssl({"verify", "-no-CAfile", "-no-CApath", "-partial_chain", "-attime",
                                 std::to_string(now_), "-trusted", cert.string(), cert.string()});
    if (at.output.find("has expired") != std::string::npos) {
      problem(cert, what + " has expired (valid until " + not_after + ")");
      return false;
    }
    if (at.output.find("not yet valid") != std::string::npos) {
      problem(cert, what + " is not valid yet (valid from " + not_before + ")");
      return false;
    }
    note(what + " " + cert.filename().string() + ": valid until " + not_after);
    return true;
  }

  static std::string xml_free_value(const std::string& text, const std::string& key) {
    const auto at = text.find(key);
    if (at == std::string::npos) return "?";
    return first_line(text.substr(at + key.size()));
  }

  // The signed content, or empty with a problem.
  std::string verified_content(const fs::path& p7s, const std::string& what) {
    // The signature is judged now, whatever `now_` is: the CA's own validity period is
    // reported by certificate_valid.
    const auto r = run_openssl({"smime", "-verify", "-in", p7s.string(), "-CAfile", layout_.permissions_ca().string()});
    if (r.exit_code != 0) {
      problem(p7s, what + " is not signed by the permissions CA " + layout_.permissions_ca().string() + ": " +
                       first_line(r.output.substr(r.output.find_first_not_of("\n") == std::string::npos
                                                      ? 0
                                                      : r.output.find_first_not_of("\n"))));
      return {};
    }
    const auto start = r.output.find("<?xml");
    return start == std::string::npos ? r.output : r.output.substr(start);
  }

  void governance() {
    const std::string content = verified_content(layout_.governance(), "the governance document");
    if (content.empty()) return;
    const auto domains = governance_domains(content);
    result_.domains = domains;
    if (domains.empty()) {
      problem(layout_.governance(), "grants no domain id (<domains><id>N</id></domains>)");
      return;
    }
    std::string list;
    for (auto d : domains) list += (list.empty() ? "" : ", ") + std::to_string(d);
    note("governance.p7s: signed by the permissions CA; domain " + list);
  }

  void identity(const std::string& name) {
    const fs::path cert = layout_.certificate(name), key = layout_.private_key(name), perm = layout_.permissions(name);
    if (!(exists(cert) & exists(key) & exists(perm))) return;
    bool ok = certificate_valid(cert, "certificate of '" + name + "'");
    const auto chain = run_openssl({"verify", "-CAfile", layout_.identity_ca().string(), cert.string()});
    if (chain.exit_code != 0 && chain.output.find("expired") == std::string::npos) {
      problem(cert, "not issued by the identity CA " + layout_.identity_ca().string() + ": " +
                        first_line(chain.output.substr(chain.output.find("error") == std::string::npos
                                                           ? 0
                                                           : chain.output.find("error"))));
      ok = false;
    }
    struct stat st {};
    if (::stat(key.c_str(), &st) == 0 && (st.st_mode & 077) != 0) {
      char mode[8];
      std::snprintf(mode, sizeof mode, "%04o", st.st_mode & 0777);
      problem(key, std::string("private key is readable by others (mode ") + mode + "); expected 0600");
      ok = false;
    }
    const auto cert_pub = run_openssl({"x509", "-in", cert.string(), "-noout", "-pubkey"});
    const auto key_pub = run_openssl({"pkey", "-in", key.string(), "-pubout"});
    if (key_pub.exit_code != 0) {
      problem(key, "not a readable private key: " + first_line(key_pub.output));
      ok = false;
    } else if (cert_pub.output != key_pub.output) {
      problem(key, "does not belong to " + cert.string());
      ok = false;
    }
    const auto subject_out = run_openssl({"x509", "-in", cert.string(), "-noout", "-subject", "-nameopt", "compat"});
    const std::string subject = trimmed(xml_free_value(subject_out.output, "subject="));
    const std::string content = verified_content(perm, "the permissions of '" + name + "'");
    if (content.empty()) return;
    const std::string subject_name = xml_element(content, "subject_name");
    if (!subjects_equal(subject_name, subject)) {
      problem(perm, "subject_name '" + subject_name + "' does not match the certificate's subject '" + subject +
                        "' (" + cert.string() + "); the access control plugin would refuse the participant");
      ok = false;
    }
    std::time_t not_before = 0, not_after = 0;
    const std::string nb = xml_element(content, "not_before"), na = xml_element(content, "not_after");
    if (!parse_utc(nb, not_before) || !parse_utc(na, not_after)) {
      problem(perm, "validity: expected not_before/not_after as CCYY-MM-DDThh:mm:ss, got '" + nb + "', '" + na + "'");
      ok = false;
    } else if (now_ > not_after) {
      problem(perm, "permissions expired at " + na);
      ok = false;
    } else if (now_ < not_before) {
      problem(perm, "permissions not valid before " + nb);
      ok = false;
    }
    if (ok) note("identity " + name + ": certificate by the identity CA, key 0600, permissions signed, subject " + subject);
  }

  Layout layout_;
  std::time_t now_;
  CheckResult result_;
};

}  // namespace

std::vector<std::uint32_t> governance_domains(const std::string& text) {
  std::vector<std::uint32_t> ids;
  const std::regex re("<id>\\s*([0-9]+)\\s*</id>");
  for (auto it = std::sregex_iterator(text.begin(), text.end(), re); it != std::sregex_iterator(); ++it)
    ids.push_back(static_cast<std::uint32_t>(std::stoul((*it)[1].str())));
  return ids;
}

bool subjects_equal(const std::string& permissions_subject, const std::string& certificate_subject) {
  const auto a = name_components(permissions_subject, ",");
  return !a.empty() && a == name_components(certificate_subject, "/,");
}

CheckResult check_pki(const fs::path& dir, std::time_t now) { return Checker(dir, now).run(); }

CheckResult check_identity(const fs::path& dir, const std::string& name, std::time_t now) {
  check_identity_name(name);
  return Checker(dir, now).run_one(name);
}

}  // namespace tf::security
