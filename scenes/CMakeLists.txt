add_library(gwscenegen STATIC
  generator/clutter.cpp
  generator/detection_noise.cpp
  generator/map_builder.cpp
  generator/path.cpp
  generator/recorder.cpp
  generator/scenario_common.cpp
  generator/scenario_highway_cut_in.cpp
  generator/scenario_highway_merge.cpp
  generator/scenario_overtake_slow_vehicle.cpp
  generator/scenario_pedestrian_crossing.cpp
  generator/scenario_unprotected_left_turn.cpp
  generator/scenario_urban_stop_and_go.cpp
  generator/scenarios.cpp
  generator/traffic.cpp
)
target_include_directories(gwscenegen PUBLIC generator)
gw_unity(gwscenegen 0)
target_link_libraries(gwscenegen PUBLIC gwcore)
