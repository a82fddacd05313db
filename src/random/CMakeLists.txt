add_library(ergopark_random INTERFACE)
target_include_directories(ergopark_random INTERFACE ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(ergopark_random INTERFACE PCG::pcg)
