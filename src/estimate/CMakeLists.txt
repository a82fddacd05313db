# `ergopark estimate`: drivers' utilities estimated from survey data (logit and mixed logit).
# muParser compiles the model's expressions over the data's columns; Boost.Math gives the normal's
# quantile and the Gauss-Kronrod nodes.
add_library(ergopark_estimate OBJECT data_table.cpp model.cpp likelihood.cpp optimiser.cpp mixed_logit.cpp
            estimation.cpp report.cpp transfer.cpp)
target_include_directories(ergopark_estimate PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(ergopark_estimate
  PUBLIC Eigen3::Eigen ergopark_scenario
  PRIVATE ergopark_io ergopark_options ergopark_random muparser::muparser Boost::headers fmt::fmt nlohmann_json::nlohmann_json)
