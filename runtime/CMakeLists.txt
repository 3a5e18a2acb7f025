# The transport interface, its two DDS backends and the processes over it:
# lifecycle (process/), distributed training (training/), fielded missions
# (mission/) and the monitor's views (monitor/). No command-line code (app/).

# Transport interface, one folder per DDS backend, then the factory over the
# backends that were added (runtime/transport/CMakeLists.txt).
add_subdirectory(transport)
# DDS-Security files (no DDS): both backends and the processes use them.
add_subdirectory(security)
if(SWARMRL_WITH_FASTDDS AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/fastdds/CMakeLists.txt)
  add_subdirectory(fastdds)
endif()
if(SWARMRL_WITH_CYCLONEDDS AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/cyclonedds/CMakeLists.txt)
  add_subdirectory(cyclonedds)
endif()
swarmrl_add_transport_factory()
add_subdirectory(process)
add_subdirectory(training)
add_subdirectory(mission)
add_subdirectory(monitor)
add_subdirectory(chaos)
