# What studies conclude from runs, apart from how the command line asks for them (app/): the tables
# and statistics of `compare`, the diagnosis of `diagnose` with its statistics, the loop analysis of `check` and `tune`,
# and the regression gate of `gate`.
add_library(ergopark_analysis OBJECT comparison.cpp diagnose.cpp diagnose_statistics.cpp loop_analysis.cpp gate.cpp)
target_include_directories(ergopark_analysis PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(ergopark_analysis
  PUBLIC ergopark_scenario ergopark_abstract ergopark_design ergopark_loop ergopark_stats nlohmann_json::nlohmann_json
  PRIVATE ergopark_options fmt::fmt)
