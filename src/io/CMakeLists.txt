add_library(ergopark_io OBJECT atomic_write.cpp module.cpp)
target_include_directories(ergopark_io PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(ergopark_io PRIVATE ergopark_options ${CMAKE_DL_LIBS})
