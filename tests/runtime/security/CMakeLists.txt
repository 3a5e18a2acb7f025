# runtime/security: the files of `swarmrl security init` and their check
# (OpenSSL only: no process, no DDS).
swarmrl_add_test(security_test SOURCES security_dir_test.cpp documents_test.cpp identity_check_test.cpp
  LIBS swarmrl_security OpenSSL::Crypto LABELS unit)
