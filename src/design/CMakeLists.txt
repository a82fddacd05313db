add_library(ergopark_design OBJECT operating_point.cpp closed_loop.cpp mean_field.cpp tuner.cpp)
target_include_directories(ergopark_design PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(ergopark_design PUBLIC ergopark_choice ergopark_control ergopark_loop Eigen3::Eigen
                      PRIVATE ergopark_options fmt::fmt)
