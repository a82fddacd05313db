add_library(ergopark_scenario input_error.cpp yaml_reader.cpp scenario.cpp rewrite.cpp)
target_include_directories(ergopark_scenario PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(ergopark_scenario PUBLIC ergopark_loop ergopark_choice ergopark_control ergopark_sumo_settings yaml-cpp fmt::fmt
                      PRIVATE ergopark_options)
