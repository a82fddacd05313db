add_library(ergopark_stats OBJECT output_analysis.cpp)
target_include_directories(ergopark_stats PUBLIC ${PROJECT_SOURCE_DIR}/src)
# Boost.Math's t distribution is header-only and used inside the .cpp alone.
target_link_libraries(ergopark_stats PRIVATE ergopark_options Boost::headers)
