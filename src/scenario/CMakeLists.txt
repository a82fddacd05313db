# The scenario file and every block's reader: the YAML reader (every problem at once, with positions),
# the control blocks (controllers, filters, limits: read the same way wherever they appear), the
# policies' entries, the scenario's sections (sections.hpp) and the scenario that assembles them.
add_library(ergopark_scenario OBJECT input_error.cpp yaml_reader.cpp blocks.cpp policies.cpp city_and_suburbs.cpp classes.cpp sumo_plant.cpp events.cpp scenario.cpp rewrite.cpp)
target_include_directories(ergopark_scenario PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(ergopark_scenario PUBLIC ergopark_io ergopark_policy ergopark_loop ergopark_design ergopark_choice ergopark_control ergopark_sumo_settings yaml-cpp fmt::fmt
                      PRIVATE ergopark_options)
