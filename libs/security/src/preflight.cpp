// The fast check a participant makes of its own identity before it starts (in-process
// libcrypto, a few milliseconds: a service must not spend its start-up running openssl
// a dozen times). check_pki does the complete job with signatures.
#include <openssl/pem.h>
#include <openssl/x509.h>
#include <openssl/x509_vfy.h>

#include <algorithm>
#include <cstdio>
#include <memory>
#include <regex>

#include "file_io.hpp"
#include "tf/security/layout.hpp"
#include "tf/security/pki.hpp"

namespace tf::security {
namespace {

namespace fs = std::filesystem;

struct FileCloser {
  void operator()(std::FILE* f) const { std::fclose(f); }
};
using X509Ptr = std::unique_ptr<X509, decltype(&X509_free)>;

X509Ptr read_certificate(const fs::path& path) {
  std::unique_ptr<std::FILE, FileCloser> f(std::fopen(path.c_str(), "r"));
  if (!f) return {nullptr, X509_free};
  return {PEM_read_X509(f.get(), nullptr, nullptr, nullptr), X509_free};
}

std::string oneline(const X509_NAME* name) {
  char text[512];
  X509_NAME_oneline(name, text, sizeof text);
  return text;
}

std::string time_text(const ASN1_TIME* t) {
  std::unique_ptr<BIO, decltype(&BIO_free)> bio(BIO_new(BIO_s_mem()), BIO_free);
  ASN1_TIME_print(bio.get(), t);
  char* data = nullptr;
  const long n = BIO_get_mem_data(bio.get(), &data);
  return std::string(data, static_cast<std::size_t>(n));
}

}  // namespace

CheckResult preflight_identity(const fs::path& dir, const std::string& name, std::time_t now) {
  check_identity_name(name);
  const Layout layout(dir);
  CheckResult r;
  auto problem = [&](const fs::path& file, const std::string& what) { r.problems.push_back(file.string() + ": " + what); };

  const X509Ptr ca = read_certificate(layout.identity_ca());
  const X509Ptr cert = read_certificate(layout.certificate(name));
  if (!ca) problem(layout.identity_ca(), "missing or not a PEM certificate");
  if (!cert) problem(layout.certificate(name), "missing or not a PEM certificate");
  if (ca && cert) {
    std::unique_ptr<X509_STORE, decltype(&X509_STORE_free)> store(X509_STORE_new(), X509_STORE_free);
    X509_STORE_add_cert(store.get(), ca.get());
    std::unique_ptr<X509_STORE_CTX, decltype(&X509_STORE_CTX_free)> ctx(X509_STORE_CTX_new(), X509_STORE_CTX_free);
    X509_STORE_CTX_init(ctx.get(), store.get(), cert.get(), nullptr);
    X509_STORE_CTX_set_time(ctx.get(), 0, now);
    if (X509_verify_cert(ctx.get()) != 1) {
      const int err = X509_STORE_CTX_get_error(ctx.get());
      const bool leaf = X509_STORE_CTX_get_error_depth(ctx.get()) == 0;
      if (err == X509_V_ERR_CERT_HAS_EXPIRED) {
        problem(leaf ? layout.certificate(name) : layout.identity_ca(),
                std::string(leaf ? "certificate of '" + name + "'" : "identity CA") + " has expired (valid until " +
                    time_text(X509_get0_notAfter(leaf ? cert.get() : ca.get())) + ")");
      } else if (err == X509_V_ERR_CERT_NOT_YET_VALID) {
        problem(layout.certificate(name), "certificate of '" + name + "' is not valid yet (valid from " +
                                              time_text(X509_get0_notBefore(cert.get())) + ")");
      } else if (err == X509_V_ERR_UNABLE_TO_GET_ISSUER_CERT_LOCALLY || err == X509_V_ERR_CERT_SIGNATURE_FAILURE ||
                 err == X509_V_ERR_UNABLE_TO_GET_ISSUER_CERT) {
        problem(layout.certificate(name), "not issued by the identity CA " + layout.identity_ca().string() +
                                              " (issuer " + oneline(X509_get_issuer_name(cert.get())) + ")");
      } else {
        problem(layout.certificate(name), X509_verify_cert_error_string(err));
      }
    }
  }

  std::error_code ec;
  const auto key_path = layout.private_key(name);
  if (!fs::is_regular_file(key_path, ec)) {
    problem(key_path, "missing");
  } else if ((fs::status(key_path).permissions() & (fs::perms::group_all | fs::perms::others_all)) != fs::perms::none) {
    problem(key_path, "private key is readable by others; expected mode 0600");
  } else if (cert) {
    std::unique_ptr<std::FILE, FileCloser> f(std::fopen(key_path.c_str(), "r"));
    std::unique_ptr<EVP_PKEY, decltype(&EVP_PKEY_free)> key(
        f ? PEM_read_PrivateKey(f.get(), nullptr, nullptr, nullptr) : nullptr, EVP_PKEY_free);
    if (!key) problem(key_path, "not a readable (unencrypted PEM) private key");
    else if (X509_check_private_key(cert.get(), key.get()) != 1)
      problem(key_path, "does not belong to " + layout.certificate(name).string());
  }

  // The XML beside the signed documents: what was signed (check_pki verifies that).
  if (cert) {
    try {
      const std::string perm = detail::read_text(layout.permissions_xml(name));
      std::smatch m;
      const std::string subject = oneline(X509_get_subject_name(cert.get()));
      if (!std::regex_search(perm, m, std::regex("<subject_name>([^<]*)</subject_name>")) ||
          !subjects_equal(m[1].str(), subject))
        problem(layout.permissions_xml(name), "subject_name '" + (m.empty() ? std::string() : m[1].str()) +
                                                  "' does not match the certificate's subject '" + subject + "'");
    } catch (const std::exception& e) {
      problem(layout.permissions_xml(name), e.what());
    }
  }
  try {
    r.domains = governance_domains(detail::read_text(layout.governance_xml()));
  } catch (const std::exception& e) {
    problem(layout.governance_xml(), e.what());
  }
  return r;
}

}  // namespace tf::security
