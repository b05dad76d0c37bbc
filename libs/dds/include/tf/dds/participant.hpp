#pragma once
// A DDS domain participant. Unless told otherwise, it runs on trustfly's built-in
// loopback-only configuration (configs/cyclonedds/loopback.xml), so that nothing we start
// reaches the machine's real network by accident.
#include <dds/dds.h>

#include <cstdint>
#include <memory>
#include <optional>
#include <string>

#include "tf/dds/entity.hpp"
#include "tf/dds/vehicle_scope.hpp"

namespace tf::dds {

/// DDS Security files of one participant (docs/security.md); all absolute paths. With
/// them set, the participant authenticates with its certificate, is access controlled
/// by its signed permissions and encrypts as the signed governance says (Cyclone's
/// builtin plugins, through the dds.sec.* participant QoS properties).
struct SecurityFiles {
  std::string identity_ca;
  std::string identity_certificate;
  std::string private_key;
  std::string permissions_ca;
  std::string governance;   ///< signed governance document (.p7s)
  std::string permissions;  ///< signed permissions document (.p7s)
  bool enabled() const { return !identity_certificate.empty(); }
};

struct ParticipantOptions {
  std::uint32_t domain_id = 0;
  /// Cyclone configuration (an XML fragment or file:// URI). Empty: $CYCLONEDDS_URI if
  /// set, else the built-in loopback configuration.
  std::string config;
  /// Warn (spdlog) about remote endpoints on our topics that can never match ours:
  /// another type name or incompatible QoS (tf/dds/compatibility.hpp).
  bool watch_compatibility = true;
  /// With `config` empty and $CYCLONEDDS_URI unset: the built-in configuration with data
  /// by unicast (builtin_loopback_unicast_data_config) instead of builtin_loopback_config.
  bool unicast_data = false;
  /// Empty: an unsecured participant (the default on loopback).
  SecurityFiles security = {};

  /// Cyclone's Internal/MaxSampleSize for this domain (0: Cyclone's default, 2 GiB): a
  /// sample whose serialised size exceeds it is dropped on receipt from the first
  /// fragment's header, before any reassembly buffer is allocated (and counted by
  /// tf/dds/wire_refusals.hpp). Applies to every topic and to discovery data.
  std::uint32_t max_sample_size_bytes = 0;

  /// The vehicle this participant serves (tf/dds/vehicle_scope.hpp): its readers of
  /// per-vehicle topics take only that vehicle's samples. Empty: every vehicle (a logger,
  /// the launcher, tools).
  std::optional<std::uint32_t> vehicle_scope = std::nullopt;
};

class CompatibilityWatch;

/// The loopback configuration built into this binary.
const std::string& builtin_loopback_config();
/// The same with data by unicast only (General/AllowMulticast spdp; discovery stays
/// multicast): each participant receives only the samples of the topics it reads. The
/// lockstep services use it (docs/topics.md, lockstep throughput).
const std::string& builtin_loopback_unicast_data_config();

/// Which configuration a participant with these options uses, and a word on why
/// (for the services' start-up log line).
std::string describe_config_choice(const ParticipantOptions& options);

class Participant {
 public:
  explicit Participant(const ParticipantOptions& options = {});
  ~Participant();
  Participant(Participant&&) noexcept = default;
  Participant& operator=(Participant&&) noexcept = default;

  dds_entity_t handle() const noexcept { return entity_.handle(); }
  std::uint32_t domain_id() const noexcept { return domain_id_; }
  /// The participant's compatibility watch (nullptr when switched off). Writers and
  /// Readers register with it.
  CompatibilityWatch* compatibility() const noexcept { return watch_.get(); }

  /// Scopes the readers created from now on to one vehicle (as ParticipantOptions::
  /// vehicle_scope); call it before creating any reader. Throws if already scoped to
  /// another vehicle.
  void serve_vehicle(std::uint32_t vehicle_id);
  /// The scope (nullptr: every vehicle), shared with the readers' filters.
  const std::shared_ptr<VehicleScope>& vehicle_scope() const noexcept { return scope_; }
  /// Samples of other vehicles its scoped readers refused so far (0 when unscoped).
  std::uint64_t foreign_vehicle_samples_dropped() const noexcept {
    return scope_ ? scope_->foreign_dropped.load(std::memory_order_relaxed) : 0;
  }

 private:
  std::uint32_t domain_id_;
  Entity entity_;
  std::unique_ptr<CompatibilityWatch> watch_;
  std::shared_ptr<VehicleScope> scope_;  // reset before entity_ (its readers are children)
};

}  // namespace tf::dds
