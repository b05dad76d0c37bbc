# DDS Security material for a trustfly domain (docs/security.md): the two certificate
# authorities, one identity per service and operator, the governance and per-identity
# permissions documents, all signed with the Debian `openssl` program; and the checks
# that a directory of it is complete, consistent and valid. No DDS: the participants
# load the files through libs/dds.
find_package(OpenSSL REQUIRED)
trustfly_library(NAME security
  SOURCES src/layout.cpp src/policy_xml.cpp src/openssl_cli.cpp src/pki_init.cpp src/pki_check.cpp src/preflight.cpp
  PRIVATE_DEPS OpenSSL::Crypto)
