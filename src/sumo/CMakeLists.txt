# The only module that sees SUMO's headers. ergopark_sumo (both transports: libsumo and libtraci coexist
# in one process, checked) is a shared library that the CLI loads on first use (plant_factory.hpp), so
# abstract runs never load libsumo's dependencies. The scenario loader and the CLI need only the
# settings and the factory, which do not link SUMO.
add_library(ergopark_sumo_settings OBJECT settings.cpp option_policy.cpp plant_factory.cpp step_totals.cpp parking_search.cpp bus_service.cpp xml_tags.cpp loaded_files.cpp
            failure.cpp
            charger_queue.cpp)
target_include_directories(ergopark_sumo_settings PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(ergopark_sumo_settings PUBLIC ergopark_loop ergopark_choice
                      PRIVATE ergopark_io ergopark_options nlohmann_json::nlohmann_json fmt::fmt)

add_library(ergopark_sumo SHARED traffic_libsumo.cpp traffic_libtraci.cpp sumo_plant.cpp onward_trips.cpp charging.cpp)
target_include_directories(ergopark_sumo PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(ergopark_sumo
  PUBLIC ergopark_core
  PRIVATE ergopark_options SUMO::libsumo SUMO::libtraci fmt::fmt)
target_compile_definitions(ergopark_sumo_settings PRIVATE ERGOPARK_SUMO_LIBRARY="$<TARGET_FILE:ergopark_sumo>")
