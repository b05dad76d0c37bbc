#pragma once
// DDS Security for trustfly-fastdds-peer: the Fast DDS participant properties
// (dds.sec.*) that give it an identity of a directory made by `trustfly security init`
// (docs/security.md). Plain C++ (no Fast DDS): the program still links nothing of
// trustfly, so the directory layout is read here as docs/security.md publishes it:
//   DIR/ca/identity_ca.pem, DIR/ca/permissions_ca.pem, DIR/governance.p7s,
//   DIR/identities/NAME/{cert.pem,key.pem,permissions.p7s}
#include <string>
#include <utility>
#include <vector>

namespace tf::foreign {

struct PeerSecurity {
  std::string dir;       ///< empty: unsecured
  std::string identity;  ///< identity name under DIR/identities (an operator's)
  bool enabled() const noexcept { return !dir.empty(); }
};

using Property = std::pair<std::string, std::string>;

/// The properties of Fast DDS's builtin plugins (builtin.PKI-DH, builtin.Access-Permissions,
/// builtin.AES-GCM-GMAC) for identity `s.identity` of `s.dir`, with absolute file:// URIs.
/// Throws std::invalid_argument naming the missing or unreadable file (Fast DDS itself
/// only logs that the participant could not be created).
std::vector<Property> security_properties(const PeerSecurity& s);

}  // namespace tf::foreign
