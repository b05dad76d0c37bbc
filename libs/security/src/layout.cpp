#include "tf/security/layout.hpp"

#include <algorithm>
#include <stdexcept>

namespace tf::security {

namespace fs = std::filesystem;

std::vector<std::string> Layout::identity_names() const {
  std::vector<std::string> names;
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator(identities_dir(), ec)) {
    if (entry.is_directory()) names.push_back(entry.path().filename().string());
  }
  std::sort(names.begin(), names.end());
  return names;
}

ParticipantFiles Layout::participant_files(const std::string& name) const {
  check_identity_name(name);
  ParticipantFiles f{identity_ca(), certificate(name), private_key(name), permissions_ca(), governance(),
                     permissions(name)};
  for (const fs::path* p : {&f.identity_ca, &f.identity_certificate, &f.private_key, &f.permissions_ca,
                            &f.governance, &f.permissions}) {
    std::error_code ec;
    if (!fs::is_regular_file(*p, ec)) {
      std::string hint = fs::is_directory(identity_dir(name), ec)
                             ? ""
                             : " (no identity '" + name + "' in " + dir_.string() + "; known: " + [&] {
                                 std::string known;
                                 for (const auto& n : identity_names()) known += (known.empty() ? "" : ", ") + n;
                                 return known.empty() ? std::string("none") : known;
                               }() + ")";
      throw std::runtime_error("security directory " + dir_.string() + ": missing " + p->string() + hint +
                               "; make one with `trustfly security init`");
    }
  }
  return f;
}

void check_identity_name(const std::string& name) {
  const bool ok = !name.empty() && name.size() <= 64 && std::all_of(name.begin(), name.end(), [](char c) {
    return (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '-' || c == '_';
  });
  if (!ok)
    throw std::invalid_argument("identity name '" + name +
                                "': expected 1-64 lower-case letters, digits, '-' or '_'");
}

std::string subject_for(const std::string& name) { return "/O=trustfly/CN=" + name; }
std::string permissions_subject_for(const std::string& name) { return "CN=" + name + ",O=trustfly"; }

}  // namespace tf::security
