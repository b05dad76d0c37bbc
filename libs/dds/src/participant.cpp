#include "tf/dds/participant.hpp"

#include <cstdlib>
#include <map>
#include <utility>
#include <mutex>
#include <stdexcept>
#include <string>

#include "tf/dds/compatibility.hpp"
#include "tf/dds/error.hpp"
#include "tf/dds/wire_refusals.hpp"
#include "tf/dds/xcdr2_guard.hpp"

namespace tf::dds {
namespace {

// A Cyclone domain can be created explicitly (with a configuration) only once per
// process. Participants on the same domain share it; the last one out deletes it.
class DomainRegistry {
 public:
  static DomainRegistry& instance() {
    static DomainRegistry registry;
    return registry;
  }

  void acquire(std::uint32_t domain_id, const std::string& config) {
    std::lock_guard lock(mutex_);
    auto& entry = domains_[domain_id];
    if (entry.users++ > 0) return;
    if (config.empty()) return;  // let Cyclone create it from $CYCLONEDDS_URI
    const dds_entity_t domain = dds_create_domain(domain_id, config.c_str());
    if (domain == DDS_RETCODE_PRECONDITION_NOT_MET) return;  // created by someone else
    check(domain, "creating DDS domain " + std::to_string(domain_id));
    entry.domain = domain;
  }

  void release(std::uint32_t domain_id) {
    std::lock_guard lock(mutex_);
    auto it = domains_.find(domain_id);
    if (it == domains_.end()) return;
    if (--it->second.users > 0) return;
    if (it->second.domain > 0) dds_delete(it->second.domain);
    domains_.erase(it);
  }

 private:
  struct Entry {
    int users = 0;
    dds_entity_t domain = 0;
  };
  std::mutex mutex_;
  std::map<std::uint32_t, Entry> domains_;
};

bool env_config_set() {
  const char* uri = std::getenv("CYCLONEDDS_URI");
  return uri != nullptr && uri[0] != '\0';
}

std::string base_config(const ParticipantOptions& options) {
  if (!options.config.empty()) return options.config;
  if (env_config_set()) return {};
  return options.unicast_data ? builtin_loopback_unicast_data_config() : builtin_loopback_config();
}

// The builtin plugins by their default library names (libddsc0debian ships them).
void set_security_properties(dds_qos_t* qos, const SecurityFiles& f) {
  const std::pair<const char*, std::string> props[] = {
      {"dds.sec.auth.library.path", "dds_security_auth"},
      {"dds.sec.auth.library.init", "init_authentication"},
      {"dds.sec.auth.library.finalize", "finalize_authentication"},
      {"dds.sec.crypto.library.path", "dds_security_crypto"},
      {"dds.sec.crypto.library.init", "init_crypto"},
      {"dds.sec.crypto.library.finalize", "finalize_crypto"},
      {"dds.sec.access.library.path", "dds_security_ac"},
      {"dds.sec.access.library.init", "init_access_control"},
      {"dds.sec.access.library.finalize", "finalize_access_control"},
      {"dds.sec.auth.identity_ca", "file:" + f.identity_ca},
      {"dds.sec.auth.identity_certificate", "file:" + f.identity_certificate},
      {"dds.sec.auth.private_key", "file:" + f.private_key},
      {"dds.sec.access.permissions_ca", "file:" + f.permissions_ca},
      {"dds.sec.access.governance", "file:" + f.governance},
      {"dds.sec.access.permissions", "file:" + f.permissions},
  };
  for (const auto& [name, value] : props) dds_qset_prop(qos, name, value.c_str());
}

// Cyclone reads a comma-separated list of files and XML fragments, later ones refining
// earlier ones, so the sample bound is one more fragment after the base configuration.
std::string effective_config(const ParticipantOptions& options) {
  std::string config = base_config(options);
  if (options.max_sample_size_bytes == 0) return config;
  if (config.empty()) config = std::getenv("CYCLONEDDS_URI");
  return config + ",<CycloneDDS><Domain id=\"any\"><Internal><MaxSampleSize>" +
         std::to_string(options.max_sample_size_bytes) + " B</MaxSampleSize></Internal></Domain></CycloneDDS>";
}

}  // namespace

namespace {
std::string describe_transport(const ParticipantOptions& options) {
  std::string base;
  if (!options.config.empty()) {
    base = "configuration given by the caller";
  } else if (env_config_set()) {
    base = std::string("CYCLONEDDS_URI=") + std::getenv("CYCLONEDDS_URI");
  } else {
    base = options.unicast_data ? "built-in loopback-only configuration, data by unicast"
                                : "built-in loopback-only configuration";
  }
  if (options.max_sample_size_bytes > 0)
    base += ", samples over " + std::to_string(options.max_sample_size_bytes) + " B dropped on receipt";
  return base;
}
}  // namespace

std::string describe_config_choice(const ParticipantOptions& options) {
  return describe_transport(options) +
         (options.security.enabled() ? ", DDS Security with " + options.security.identity_certificate : "");
}

Participant::Participant(const ParticipantOptions& options) : domain_id_(options.domain_id) {
  // Before the first participant: every reader of the process is guarded, and what Cyclone
  // refuses on receipt is counted and its log rate-limited (a flood of crafted samples
  // must not become a flood of log lines).
  xcdr2_guard::install();
  wire_refusals::install();
  DomainRegistry::instance().acquire(domain_id_, effective_config(options));
  dds_qos_t* qos = nullptr;
  if (options.security.enabled()) {
    qos = dds_create_qos();
    set_security_properties(qos, options.security);
  }
  const dds_entity_t handle = dds_create_participant(domain_id_, qos, nullptr);
  if (qos != nullptr) dds_delete_qos(qos);
  if (handle < 0) {
    DomainRegistry::instance().release(domain_id_);
    check(handle, "creating DDS participant on domain " + std::to_string(domain_id_) +
                      (options.security.enabled()
                           ? " with DDS Security (certificate " + options.security.identity_certificate +
                                 "; the plugins' reason is in the log above; `trustfly security check` explains "
                                 "most)"
                           : std::string()));
  }
  entity_ = Entity(handle);
  if (options.watch_compatibility) watch_ = std::make_unique<CompatibilityWatch>(handle);
  if (options.vehicle_scope) serve_vehicle(*options.vehicle_scope);
}

void Participant::serve_vehicle(std::uint32_t vehicle_id) {
  if (scope_) {
    if (scope_->vehicle_id == vehicle_id) return;
    throw std::logic_error("participant already serves vehicle " + std::to_string(scope_->vehicle_id) +
                           ", not " + std::to_string(vehicle_id));
  }
  scope_ = std::make_shared<VehicleScope>(vehicle_id);
}

Participant::~Participant() {
  watch_.reset();
  if (entity_) {
    entity_.reset();
    DomainRegistry::instance().release(domain_id_);
  }
}

}  // namespace tf::dds
