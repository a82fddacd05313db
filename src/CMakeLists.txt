# One library per block of the paper's Fig. 2; dependencies point one way:
# random, choice, control <- policy <- loop <- design, abstract, sumo <- scenario <- app
# (the YAML reader, ergopark_yaml in scenario/, sits under policy: policies read their own entries;
# io, the one atomic file write, sits under sumo and app).
add_subdirectory(io)
add_subdirectory(random)
add_subdirectory(choice)
add_subdirectory(control)
add_subdirectory(policy)
add_subdirectory(loop)
add_subdirectory(design)
add_subdirectory(abstract)
add_subdirectory(sumo)
if(ERGOPARK_MPI)
  add_subdirectory(mpi)
endif()
add_subdirectory(scenario)
add_subdirectory(app)
