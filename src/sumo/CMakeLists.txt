# The only module that sees SUMO's headers. Both transports live in one library: libsumo and libtraci
# coexist in one process (checked), and the CLI picks one per run. The scenario loader needs only the
# settings (no SUMO), so they are a library of their own.
add_library(ergopark_sumo_settings settings.cpp)
target_include_directories(ergopark_sumo_settings PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(ergopark_sumo_settings PRIVATE ergopark_options nlohmann_json::nlohmann_json)

add_library(ergopark_sumo traffic_libsumo.cpp traffic_libtraci.cpp sumo_plant.cpp)
target_include_directories(ergopark_sumo PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(ergopark_sumo
  PUBLIC ergopark_loop ergopark_choice ergopark_sumo_settings
  PRIVATE ergopark_options SUMO::libsumo SUMO::libtraci fmt::fmt)
