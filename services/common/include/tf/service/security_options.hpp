#pragma once
// `--security DIR` and `--identity NAME`, shared by the services, the logger, the
// launcher and the tools: with DIR set, the participant starts with identity NAME of a
// security directory made by `trustfly security init` (docs/security.md).
#include <string>

#include <CLI/CLI.hpp>

#include "tf/dds/participant.hpp"

namespace tf::service {

struct SecurityOptions {
  std::string dir;       ///< empty: unsecured
  std::string identity;  ///< identity directory name under DIR/identities
};

/// Adds --security and --identity (defaulting to `default_identity`).
void add_security_options(CLI::App& app, SecurityOptions& options, const std::string& default_identity);

/// The participant's security files for DDS domain `domain_id`; empty (unsecured) when
/// no directory is set. Checks them first (tf/security/pki.hpp check_identity, and that
/// the governance grants the domain) and throws std::runtime_error saying which file is
/// wrong and why.
dds::SecurityFiles security_files(const SecurityOptions& options, std::uint32_t domain_id);

}  // namespace tf::service
