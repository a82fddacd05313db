add_library(ergopark_random OBJECT random.cpp)
target_include_directories(ergopark_random PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(ergopark_random PUBLIC PCG::pcg PRIVATE ergopark_options)
