#pragma once
// Checks of command-line values that CLI11 2.1 gets wrong or words badly: an unsigned
// option takes "-3" and wraps it to 2^64 - 3 (a silent, different seed), CLI::PositiveNumber
// prints DBL_MAX in full as its upper bound, and a DDS domain id above Cyclone's limit only
// fails inside Cyclone with "Error (-1)". CLI11 only (no DDS), for `trustfly`, trustfly-pinn
// and the services alike.
#include <cmath>
#include <cstdint>
#include <string>

#include <CLI/CLI.hpp>

namespace tf::service {

/// Largest DDS domain id: Cyclone's port formula (7400 + 250 domain + ...) must stay
/// below 65536. The manifests' `domain` range (libs/deploy manifest.hpp) is the same.
inline constexpr std::uint32_t max_dds_domain_id = 232;

/// An unsigned integer written without a sign (refuses "-3", which CLI11 would wrap).
inline CLI::Validator unsigned_integer() {
  return CLI::Validator(
      [](std::string& text) -> std::string {
        if (text.empty() || text.find_first_not_of("0123456789") != std::string::npos)
          return "expected a non-negative integer, got '" + text + "'";
        return {};
      },
      "");  // the option's type already reads UINT
}

/// A DDS domain id, 0..max_dds_domain_id.
inline CLI::Validator dds_domain_id() {
  return CLI::Validator(
      [](std::string& text) -> std::string {
        const std::string expected = "expected a DDS domain id in [0, " + std::to_string(max_dds_domain_id) + "]";
        if (text.empty() || text.size() > 9 || text.find_first_not_of("0123456789") != std::string::npos ||
            std::stoul(text) > max_dds_domain_id)
          return expected + ", got '" + text + "'";
        return {};
      },
      "0.." + std::to_string(max_dds_domain_id));
}

/// A finite number > 0.
inline CLI::Validator positive_number() {
  return CLI::Validator(
      [](std::string& text) -> std::string {
        double value = 0;
        if (!CLI::detail::lexical_cast(text, value) || !std::isfinite(value) || !(value > 0))
          return "expected a positive number, got '" + text + "'";
        return {};
      },
      "POSITIVE");
}

}  // namespace tf::service
