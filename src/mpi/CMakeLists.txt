# Ensembles over MPI ranks (OpenMPI from Debian), built when ERGOPARK_MPI is on.
add_library(ergopark_mpi mpi_ensemble.cpp)
target_include_directories(ergopark_mpi PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(ergopark_mpi PUBLIC ergopark_loop PRIVATE MPI::MPI_CXX ergopark_options)
