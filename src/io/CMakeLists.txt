add_library(ergopark_io OBJECT atomic_write.cpp count.cpp input_file.cpp module.cpp threads.cpp)
target_include_directories(ergopark_io PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(ergopark_io PUBLIC Threads::Threads PRIVATE ergopark_options spdlog::spdlog ${CMAKE_DL_LIBS})
