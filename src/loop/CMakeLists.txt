add_library(ergopark_loop OBJECT signals.cpp feedback_loop.cpp step_statistics.cpp run_window.cpp ensemble.cpp worker_processes.cpp interrupt.cpp)
target_include_directories(ergopark_loop PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(ergopark_loop PUBLIC ergopark_control ergopark_policy ergopark_random Threads::Threads PRIVATE ergopark_io ergopark_options)
