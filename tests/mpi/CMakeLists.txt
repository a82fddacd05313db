# MPI ensembles (label "mpi"): `mpiexec -n 2 ergopark ensemble ...` against one process, byte for byte.
# Two ranks on this machine; --allow-run-as-root because CI runs as root, --oversubscribe in case
# fewer cores than ranks are free.
set(ERGOPARK_COMPARE_RANKS "${CMAKE_CURRENT_SOURCE_DIR}/compare_ranks.cmake")

function(ergopark_mpi_test name scenario labels args)
  add_test(NAME mpi.${name}
           COMMAND ${CMAKE_COMMAND} "-DERGOPARK=$<TARGET_FILE:ergopark>" "-DMPIEXEC=${MPIEXEC_EXECUTABLE}"
                   "-DSCENARIO=${scenario}" "-DARGS=${args}" "-DOUT=${CMAKE_CURRENT_BINARY_DIR}/out/${name}"
                   -P "${ERGOPARK_COMPARE_RANKS}")
  set_tests_properties(mpi.${name} PROPERTIES LABELS "${labels}" ENVIRONMENT "SUMO_HOME=/usr/share/sumo" TIMEOUT 600)
endfunction()

# 13 batches of 16 runs: rank 0 gets 7, rank 1 gets 6, the last round is partial.
ergopark_mpi_test(abstract "${PROJECT_SOURCE_DIR}/scenarios/paper.yaml" "mpi" "--runs|200|--steps|40|--seed|3")
# SUMO: one run per batch, 3 runs over 2 ranks, 2 days each.
ergopark_mpi_test(sumo "${PROJECT_SOURCE_DIR}/scenarios/small.yaml" "mpi;sumo" "--runs|3|--steps|2|--seed|5")

add_test(NAME mpi.sumo_failure
         COMMAND ${CMAKE_COMMAND} "-DERGOPARK=$<TARGET_FILE:ergopark>" "-DMPIEXEC=${MPIEXEC_EXECUTABLE}"
                 "-DSOURCE=${PROJECT_SOURCE_DIR}" "-DOUT=${CMAKE_CURRENT_BINARY_DIR}/out/sumo_failure"
                 -P "${CMAKE_CURRENT_SOURCE_DIR}/failure.cmake")
set_tests_properties(mpi.sumo_failure PROPERTIES LABELS "mpi;sumo" ENVIRONMENT "SUMO_HOME=/usr/share/sumo" TIMEOUT 300)
