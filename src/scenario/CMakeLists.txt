# The YAML reader (every problem at once, with positions) is its own library: policies read their own
# entries with it, and the scenario depends on the policies.
add_library(ergopark_yaml OBJECT input_error.cpp yaml_reader.cpp)
target_include_directories(ergopark_yaml PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(ergopark_yaml PUBLIC yaml-cpp fmt::fmt PRIVATE ergopark_options)
# The control blocks a scenario names (controllers, filters, limits), read the same way wherever they
# appear: in a suburb, for the City, in a policy's entry.
add_library(ergopark_blocks OBJECT blocks.cpp)
target_include_directories(ergopark_blocks PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(ergopark_blocks PUBLIC ergopark_yaml ergopark_control PRIVATE ergopark_options fmt::fmt)

add_library(ergopark_scenario OBJECT scenario.cpp rewrite.cpp)
target_include_directories(ergopark_scenario PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(ergopark_scenario PUBLIC ergopark_yaml ergopark_blocks ergopark_loop ergopark_design ergopark_choice ergopark_control ergopark_sumo_settings yaml-cpp fmt::fmt
                      PRIVATE ergopark_options)
