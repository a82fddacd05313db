# A SUMO failure on another rank than 0: `MPIEXEC -n 1 ergopark ... small.yaml : -n 1 ergopark ...`
# where rank 1 reads a copy of the scenario whose network's net file SUMO rejects (the same layout, so
# both ranks agree on the ensemble). Rank 0 must write its finished run, then end the job with exit code
# 1 and rank 1's SUMO message on one line.
cmake_minimum_required(VERSION 3.25)
file(REMOVE_RECURSE "${OUT}")
file(COPY "${SOURCE}/networks/small" "${SOURCE}/networks/vtypes.add.xml" DESTINATION "${OUT}/networks")
file(READ "${OUT}/networks/small/small.net.xml" net)
string(LENGTH "${net}" length)
math(EXPR length "${length} - 200")
string(SUBSTRING "${net}" 0 ${length} net)
file(WRITE "${OUT}/networks/small/small.net.xml" "${net}")
file(COPY "${SOURCE}/scenarios/small.yaml" DESTINATION "${OUT}/scenarios")

set(options --out "${OUT}/out" --runs 2 --steps 1 --quiet)
execute_process(COMMAND "${MPIEXEC}" --allow-run-as-root --oversubscribe
                        -n 1 "${ERGOPARK}" ensemble "${SOURCE}/scenarios/small.yaml" ${options} :
                        -n 1 "${ERGOPARK}" ensemble "${OUT}/scenarios/small.yaml" ${options}
                RESULT_VARIABLE code ERROR_VARIABLE err)
if(NOT code EQUAL 1)
  message(FATAL_ERROR "exit code ${code}, expected 1\n${err}")
endif()
string(REGEX MATCHALL "error: [^\n]*" errors "${err}")
list(LENGTH errors n)
if(NOT n EQUAL 1 OR NOT errors MATCHES "small\\.net\\.xml.*\\(MPI rank 1\\)")
  message(FATAL_ERROR "expected one 'error: ...small.net.xml... (MPI rank 1)' line, found ${n}:\n${err}")
endif()
file(READ "${OUT}/out/summary.json" summary)
if(NOT summary MATCHES "\"complete\": false" OR NOT summary MATCHES "\"runs\": 1,")
  message(FATAL_ERROR "summary.json should hold rank 0's finished run:\n${summary}")
endif()
