// libFuzzer target for the two YAML loaders a user feeds by hand: scenarios
// (tf::scenario::load_scenario, docs/scenarios.md) and deploy manifests
// (tf::deploy::load_manifest_text, deploy/README.md). The first input byte picks the
// loader, the rest is the file. Expected outcome for bad input: config::ConfigError (it
// names file:line and the key). Anything else that escapes (another exception, a
// sanitizer report, a hang past -timeout) is a bug. Scenario seeds name their vehicle
// by absolute path (run-fuzz.sh), so mutations get past the vehicle file.
// Built by tests/fuzz/run-fuzz.sh with clang -fsanitize=fuzzer,address,undefined.
#include <cstdio>
#include <cstdlib>
#include <string>

#include "memory_file.hpp"
#include "tf/config/yaml_node.hpp"
#include "tf/deploy/manifest_loader.hpp"
#include "tf/scenario/scenario_loader.hpp"

using tf::fuzz::MemoryFile;  // the scenario loader takes a path (the vehicle file is relative to it)

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size < 1) return 0;
  const bool manifest = (data[0] & 1) != 0;
  try {
    if (manifest) {
      tf::deploy::LoadOptions options;
      options.cpu_count = 2;
      options.known_topics = {"trustfly/reference/setpoint"};
      (void)tf::deploy::load_manifest_text(std::string(reinterpret_cast<const char*>(data + 1), size - 1),
                                           "fuzz.yaml", "/nonexistent", options);
    } else {
      static MemoryFile file("scenario-fuzz-input.yaml");
      file.assign(data + 1, size - 1);
      (void)tf::scenario::load_scenario(file.path());
    }
  } catch (const tf::config::ConfigError&) {
  }
  return 0;
}
