# One object library per block of the paper's Fig. 2 (and of the studies around it). The blocks and
# their order, bottom first, are src/include_order.txt: a block includes only blocks above it there
# (ctest unit.include_order checks it), and they are added here in that order.
# The blocks make one shared library, libergopark (target ergopark_core), which everything else links:
# the CLI, the tests, the benchmarks and the modules loaded at run time (the SUMO plant, MPI), so a
# process holds one copy of the loop (its stop flag, its types) and the loader maps one object of ours,
# not twelve (~2 ms of every start here). Nothing links a block directly: its objects would be a
# second copy.
add_library(ergopark_core SHARED)
set_target_properties(ergopark_core PROPERTIES OUTPUT_NAME ergopark)
file(STRINGS include_order.txt blocks REGEX "^[a-z]")
foreach(line IN LISTS blocks)
  string(REGEX MATCH "^[a-z_]+" block "${line}")
  if(block STREQUAL "mpi" AND NOT ERGOPARK_MPI)
    continue()
  endif()
  add_subdirectory(${block})
endforeach()
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS include_order.txt)

target_link_libraries(ergopark_core PUBLIC
  ergopark_io ergopark_random ergopark_stats ergopark_choice ergopark_control ergopark_policy ergopark_loop
  ergopark_design ergopark_abstract ergopark_sumo_settings ergopark_scenario ergopark_estimate ergopark_analysis ergopark_app)
