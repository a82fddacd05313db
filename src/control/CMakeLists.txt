add_library(ergopark_control OBJECT state_space.cpp controller.cpp)
target_include_directories(ergopark_control PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(ergopark_control PUBLIC Eigen3::Eigen PRIVATE ergopark_options)
