#pragma once
// deploy/*.yaml -> Manifest, checked: unknown keys (with a suggestion), unknown
// executables, CPU ids beyond the machine's, bad restart policies, missing files,
// unknown `after` names and start-order cycles are config::ConfigError with file:line:col.
#include <string>
#include <vector>

#include "tf/config/yaml_node.hpp"
#include "tf/deploy/manifest.hpp"

namespace tf::deploy {

/// What the loader checks against that is not in the file.
struct LoadOptions {
  /// CPUs of the machine: `cpu:` ids must be in [0, cpu_count).
  unsigned cpu_count = 1;
  /// DDS topic names `foreign_roles:` may name (the topic table); empty: not checked.
  std::vector<std::string> known_topics;
};

/// Loads a manifest file; relative paths in it are resolved against its directory.
Manifest load_manifest(const std::string& path, const LoadOptions& options);

/// Same from text (tests); `name` stands in for the file name in messages and
/// `base_dir` for its directory.
Manifest load_manifest_text(const std::string& text, const std::string& name, const std::string& base_dir,
                            const LoadOptions& options);

/// The top-level keys and the keys of a service entry (for documentation and tests).
const std::vector<std::string>& manifest_keys();
const std::vector<std::string>& service_keys();

}  // namespace tf::deploy
