# One object library per block of the paper's Fig. 2; dependencies point one way:
# random, choice, control <- policy <- loop <- design, abstract, sumo <- scenario <- app
# (the policies are blocks that know no YAML: scenario/ reads their entries, as it reads controllers
# and filters; estimate, drivers' utilities from survey data, and analysis, what studies conclude from
# runs (compare, diagnose, check, gate), sit above scenario and under app; io, the one atomic file
# write, sits under sumo and app; stats, the output analysis of replications, sits at the bottom beside
# random: it depends on nothing of ours).
# The blocks make one shared library, libergopark (target ergopark_core), which everything else links:
# the CLI, the tests, the benchmarks and the modules loaded at run time (the SUMO plant, MPI), so a
# process holds one copy of the loop (its stop flag, its types) and the loader maps one object of ours,
# not twelve (~2 ms of every start here). Nothing links a block directly: its objects would be a
# second copy.
add_library(ergopark_core SHARED)
set_target_properties(ergopark_core PROPERTIES OUTPUT_NAME ergopark)
add_subdirectory(io)
add_subdirectory(random)
add_subdirectory(stats)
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
add_subdirectory(estimate)
add_subdirectory(analysis)
add_subdirectory(app)

target_link_libraries(ergopark_core PUBLIC
  ergopark_io ergopark_random ergopark_stats ergopark_choice ergopark_control
  ergopark_policy ergopark_loop ergopark_design ergopark_abstract ergopark_sumo_settings ergopark_scenario ergopark_estimate ergopark_analysis ergopark_app)
