# The only module that sees SUMO's headers. Both transports live in one library: libsumo and libtraci
# coexist in one process (checked), and the CLI picks one per run.
add_library(ergopark_sumo settings.cpp traffic_libsumo.cpp traffic_libtraci.cpp sumo_plant.cpp)
target_include_directories(ergopark_sumo PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(ergopark_sumo
  PUBLIC ergopark_loop ergopark_choice
  PRIVATE ergopark_options SUMO::libsumo SUMO::libtraci nlohmann_json::nlohmann_json fmt::fmt)
