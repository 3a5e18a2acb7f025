# Vendor-level interop on loopback: every topic type from a writer of one
# vendor to a reader of the other (and Cyclone to Cyclone), through the
# vendor-free transport interface. Domain ids 200..222, one per test.
if(SWARMRL_WITH_FASTDDS AND SWARMRL_WITH_CYCLONEDDS)
  swarmrl_add_test(vendor_interop_test SOURCES vendor_interop_test.cpp
    LIBS swarmrl_transport LABELS integration TIMEOUT 90)
endif()
if(SWARMRL_WITH_CYCLONEDDS)
  swarmrl_add_test(cyclonedds_profile_test SOURCES cyclonedds_profile_test.cpp
    LIBS swarmrl_transport LABELS integration TIMEOUT 60)
endif()
