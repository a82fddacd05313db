# Ensembles over MPI ranks (OpenMPI from Debian), built when ERGOPARK_MPI is on: a module the CLI loads
# (io/module.hpp) only when a launcher started it, so OpenMPI's libraries are never mapped otherwise.
add_library(ergopark_mpi MODULE mpi_ensemble.cpp)
target_include_directories(ergopark_mpi PRIVATE ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(ergopark_mpi PRIVATE ergopark_core MPI::MPI_CXX ergopark_options)
