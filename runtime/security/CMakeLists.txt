# DDS-Security files of a swarm (no DDS here): the two CAs, identity
# certificates and keys, the signed governance and permissions documents
# (`swarmrl security init` / `add-actor`), and the check of one identity's
# files before any participant is created. OpenSSL (libcrypto), Debian's.
add_library(swarmrl_security STATIC
  discovery_server.cpp
  documents.cpp
  identity_files.cpp
  identity_check.cpp
  host_bundles.cpp
  key_files.cpp
  pki.cpp
  security_dir.cpp
)
target_link_libraries(swarmrl_security PUBLIC swarmrl_include PRIVATE OpenSSL::Crypto swarmrl_warnings)
