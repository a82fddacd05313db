# MPI ensembles (label "mpi"): `mpiexec -n RANKS ergopark ensemble ...` against one process, byte for byte.
# --allow-run-as-root because CI runs as root, --oversubscribe for more ranks than free cores.
set(ERGOPARK_COMPARE_RANKS "${CMAKE_CURRENT_SOURCE_DIR}/compare_ranks.cmake")

function(ergopark_mpi_test name ranks scenario labels args)
  add_test(NAME mpi.${name}
           COMMAND ${CMAKE_COMMAND} "-DERGOPARK=$<TARGET_FILE:ergopark>" "-DMPIEXEC=${MPIEXEC_EXECUTABLE}"
                   "-DRANKS=${ranks}" "-DSCENARIO=${scenario}" "-DARGS=${args}"
                   "-DOUT=${CMAKE_CURRENT_BINARY_DIR}/out/${name}"
                   -P "${ERGOPARK_COMPARE_RANKS}")
  set_tests_properties(mpi.${name} PROPERTIES LABELS "${labels}" ENVIRONMENT "SUMO_HOME=/usr/share/sumo" TIMEOUT 600)
endfunction()

# 13 batches of 16 runs (the last one partial), handed out to whichever rank asks.
ergopark_mpi_test(abstract 2 "${PROJECT_SOURCE_DIR}/scenarios/paper.yaml" "mpi" "--runs|200|--steps|40|--seed|3")
ergopark_mpi_test(abstract_5_ranks 5 "${PROJECT_SOURCE_DIR}/scenarios/paper.yaml" "mpi" "--runs|200|--steps|40|--seed|3")
# More ranks than batches (2): two ranks get none and end at once.
ergopark_mpi_test(abstract_idle_ranks 4 "${PROJECT_SOURCE_DIR}/scenarios/paper.yaml" "mpi" "--runs|20|--steps|40|--seed|3")
# SUMO: one run per batch, 3 runs over 2 ranks, 2 days each.
ergopark_mpi_test(sumo 2 "${PROJECT_SOURCE_DIR}/scenarios/small.yaml" "mpi;sumo" "--runs|3|--steps|2|--seed|5")

add_test(NAME mpi.sumo_failure
         COMMAND ${CMAKE_COMMAND} "-DERGOPARK=$<TARGET_FILE:ergopark>" "-DMPIEXEC=${MPIEXEC_EXECUTABLE}"
                 "-DSOURCE=${PROJECT_SOURCE_DIR}" "-DOUT=${CMAKE_CURRENT_BINARY_DIR}/out/sumo_failure"
                 -P "${CMAKE_CURRENT_SOURCE_DIR}/failure.cmake")
set_tests_properties(mpi.sumo_failure PROPERTIES LABELS "mpi;sumo" ENVIRONMENT "SUMO_HOME=/usr/share/sumo" TIMEOUT 300)
