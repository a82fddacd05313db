# Runs `ergopark ensemble SCENARIO ARGS` in one process and under `MPIEXEC -n RANKS`, and fails unless both
# succeed and write the same stats.csv and runs.csv, byte for byte. ARGS is '|'-separated.
cmake_minimum_required(VERSION 3.25)
string(REPLACE "|" ";" args "${ARGS}")
file(REMOVE_RECURSE "${OUT}")

function(run_ensemble dir)
  execute_process(COMMAND ${ARGN} "${ERGOPARK}" ensemble "${SCENARIO}" --out "${OUT}/${dir}" ${args} --quiet
                  RESULT_VARIABLE code ERROR_VARIABLE err)
  if(NOT code EQUAL 0)
    message(FATAL_ERROR "${dir}: exit code ${code}\n${err}")
  endif()
endfunction()

run_ensemble(one)
run_ensemble(ranks "${MPIEXEC}" --allow-run-as-root --oversubscribe -n ${RANKS})
file(READ "${OUT}/ranks/summary.json" summary)
if(NOT summary MATCHES "\"complete\": true")
  message(FATAL_ERROR "the ${RANKS}-rank summary.json does not say complete")
endif()
foreach(file IN ITEMS stats.csv runs.csv)
  execute_process(COMMAND "${CMAKE_COMMAND}" -E compare_files "${OUT}/one/${file}" "${OUT}/ranks/${file}"
                  RESULT_VARIABLE differ)
  if(NOT differ EQUAL 0)
    message(FATAL_ERROR "${file} differs between one process and ${RANKS} MPI ranks")
  endif()
endforeach()
