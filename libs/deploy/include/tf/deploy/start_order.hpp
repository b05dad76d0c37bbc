#pragma once
// The order services start in: every service after the ones its `after:` names, and
// otherwise in manifest order (a stable topological sort, so the same manifest always
// starts the same way). The launcher stops them in the reverse order.
#include <cstddef>
#include <vector>

#include "tf/deploy/manifest.hpp"

namespace tf::deploy {

/// Indices into manifest.services. Throws config::ConfigError at the `after:` of a
/// service that names an unknown service or itself, or that is on a cycle (the message
/// spells the cycle, e.g. "a -> b -> a").
std::vector<std::size_t> start_order(const Manifest& manifest);

}  // namespace tf::deploy
