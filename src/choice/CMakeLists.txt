add_library(ergopark_choice OBJECT learning.cpp logit.cpp population.cpp response.cpp)
target_include_directories(ergopark_choice PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(ergopark_choice PUBLIC Eigen3::Eigen ergopark_random PRIVATE ergopark_options Boost::headers)
