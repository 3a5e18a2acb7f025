# What `swarmrl monitor` draws: a training run's view and a fielded mission's.
add_library(swarmrl_monitor STATIC monitor_view.cpp mission_view.cpp)
target_link_libraries(swarmrl_monitor
  PUBLIC swarmrl_mission_codec swarmrl_transport
  PRIVATE swarmrl_warnings)
