// An attacker's access-control plugin for the security tests: Cyclone's builtin one
// (libdds_security_ac) with the checks of the participant's OWN entities removed, so a
// participant loading it creates any topic, reader and writer whatever its signed
// permissions say. Everything else (validating its permissions, the handshake, the
// checks of remote entities) is the builtin plugin's. It stands for a program whose
// local checks were patched out: what must stop it then is the far side, which checks
// the same signed permissions when it matches the endpoint (check_remote_datawriter).
//
// Loaded like any access-control plugin (Cyclone's Domain/Security/AccessControl/Library
// with initFunction init_local_checks_removed_access_control and finalizeFunction
// finalize_local_checks_removed_access_control).
// Only the access-control API: dds_security_api.h pulls in DDSI internals that do not
// compile as C++.
#include <dds/security/dds_security_api_access_control.h>

extern "C" {
struct ddsi_domaingv;
// The builtin plugin's entry points (libdds_security_ac, linked).
int init_access_control(const char* argument, void** context, struct ddsi_domaingv* gv);
int finalize_access_control(void* context);
}

namespace {

DDS_Security_boolean allow_writer(dds_security_access_control*, const DDS_Security_PermissionsHandle,
                                  const DDS_Security_DomainId, const DDS_Security_char*, const DDS_Security_Qos*,
                                  const DDS_Security_PartitionQosPolicy*, const DDS_Security_DataTags*,
                                  DDS_Security_SecurityException*) {
  return true;
}

DDS_Security_boolean allow_reader(dds_security_access_control*, const DDS_Security_PermissionsHandle,
                                  const DDS_Security_DomainId, const DDS_Security_char*, const DDS_Security_Qos*,
                                  const DDS_Security_PartitionQosPolicy*, const DDS_Security_DataTags*,
                                  DDS_Security_SecurityException*) {
  return true;
}

DDS_Security_boolean allow_topic(dds_security_access_control*, const DDS_Security_PermissionsHandle,
                                 const DDS_Security_DomainId, const DDS_Security_char*, const DDS_Security_Qos*,
                                 DDS_Security_SecurityException*) {
  return true;
}

}  // namespace

extern "C" __attribute__((visibility("default"))) int init_local_checks_removed_access_control(
    const char* argument, void** context, struct ddsi_domaingv* gv) {
  const int rc = init_access_control(argument, context, gv);
  if (rc != 0) return rc;
  auto* ac = static_cast<dds_security_access_control*>(*context);
  ac->check_create_datawriter = allow_writer;
  ac->check_create_datareader = allow_reader;
  ac->check_create_topic = allow_topic;
  return 0;
}

extern "C" __attribute__((visibility("default"))) int finalize_local_checks_removed_access_control(void* context) {
  return finalize_access_control(context);
}
