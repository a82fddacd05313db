add_library(ergopark_app OBJECT arguments.cpp inputs.cpp output_paths.cpp output.cpp progress.cpp experiment.cpp process.cpp results.cpp checkpoint.cpp
            commands.cpp tune.cpp diagnose_command.cpp network.cpp gate_command.cpp estimate.cpp)
target_include_directories(ergopark_app PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_compile_definitions(ergopark_app PRIVATE ERGOPARK_VERSION="${PROJECT_VERSION}")
# `ergopark network` runs tools/make_network.py from this source tree with the interpreter that has sumolib.
set_property(SOURCE network.cpp APPEND PROPERTY COMPILE_DEFINITIONS
             ERGOPARK_PYTHON="${Python3_EXECUTABLE}" ERGOPARK_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(ergopark_app
  PUBLIC ergopark_io ergopark_scenario ergopark_abstract ergopark_sumo_settings ergopark_loop ergopark_design ergopark_estimate ergopark_analysis nlohmann_json::nlohmann_json
  PRIVATE ergopark_options CLI11::CLI11 spdlog::spdlog fmt::fmt)

if(ERGOPARK_MPI)
  # MPI ensembles are a module loaded under mpirun (src/mpi/); the CLI knows only its interface.
  target_compile_definitions(ergopark_app PUBLIC ERGOPARK_WITH_MPI=1)
  set_property(SOURCE process.cpp APPEND PROPERTY COMPILE_DEFINITIONS ERGOPARK_MPI_LIBRARY="$<TARGET_FILE:ergopark_mpi>")
endif()

add_executable(ergopark main.cpp)
add_dependencies(ergopark ergopark_sumo)  # loaded at run time by SUMO scenarios
if(ERGOPARK_MPI)
  add_dependencies(ergopark ergopark_mpi)  # loaded at run time under mpirun
endif()
target_link_libraries(ergopark PRIVATE ergopark_core ergopark_options)
