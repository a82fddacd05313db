# SUMO tests on networks/small (label "sumo"): each gtest case is its own ctest test, hence its own
# process, since libsumo holds one simulation per process. The longest (a 5-policy compare of 24 days)
# takes minutes alone; the timeout leaves room for a CI machine that is busy with something else.
# The statistical targets over many SUMO days, the slowest tests of all (together half of ctest's time),
# also carry the label "long": tools/test.sh leaves them to tools/test.sh --all (docs/testing.md).
set(long_cases "SumoEvents.FeedbackBeatsAFixedIncentiveThroughTheEvents"
               "SumoTuned.SmallHoldsItsReferencesWithSmallDayToDaySwings"
               "SumoCompare.IncentivesMoveCommutersOutOfTheCbd"
               "SumoCompare.FiniteChargersShowInTheTradeOff"
               "SumoClosedLoop.MeanSuburbanOccupancyNearReferences"
               "SumoLearning.SlowParkAndRideTodayMeansFewerInTheSuburbsTomorrow")
list(JOIN long_cases ":" long_filter)
foreach(name sumo_plant_test sumo_cli_test meso_plant_test)
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE ergopark_sumo SUMO::libsumo
                        nlohmann_json::nlohmann_json GTest::gtest_main ergopark_options)
  target_include_directories(${name} PRIVATE "${PROJECT_SOURCE_DIR}/tests")
  target_compile_definitions(${name} PRIVATE ERGOPARK_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                             ERGOPARK_SCRATCH_DIR="${CMAKE_CURRENT_BINARY_DIR}/scratch")
  gtest_discover_tests(${name} TEST_FILTER "-${long_filter}" PROPERTIES LABELS "sumo"
                       ENVIRONMENT "SUMO_HOME=/usr/share/sumo" TIMEOUT 1500 DISCOVERY_TIMEOUT 120)
  # Two labels cannot pass through gtest_discover_tests' PROPERTIES (it splits lists), so a script that
  # ctest includes after the discovered tests sets them.
  gtest_discover_tests(${name} TEST_FILTER "${long_filter}" TEST_LIST ${name}_long
                       PROPERTIES ENVIRONMENT "SUMO_HOME=/usr/share/sumo" TIMEOUT 1500 DISCOVERY_TIMEOUT 120)
  set(labels_script "${CMAKE_CURRENT_BINARY_DIR}/${name}_long_labels.cmake")
  file(WRITE "${labels_script}"
       "if(${name}_long)\n  set_tests_properties(\${${name}_long} PROPERTIES LABELS \"sumo;long\")\nendif()\n")
  set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES "${labels_script}")
endforeach()

# plant.meso_days validated as a user would (docs/sumo-plants.md, "Meso to settle, micro to measure"):
# `compare` of small all in micro and with its first 6 days in meso, the same seed and 4 runs, window
# days 6..9 (micro in both); tools/bench_meso.py --hybrid exits 1 unless every window metric of every
# policy lies in the all-micro 95 % interval (or within 5 % of its mean where that is narrower) and the
# rankings agree. Deterministic (fixed seed), a few minutes of SUMO: label "long".
add_test(NAME SumoHybrid.ValidationAgainstAllMicroOnSmall
         COMMAND "${Python3_EXECUTABLE}" "${PROJECT_SOURCE_DIR}/tools/bench_meso.py" --hybrid --scenario small
                 --days 10 --meso-days 6 --runs 4 --out "${CMAKE_CURRENT_BINARY_DIR}/hybrid_small")
set_tests_properties(SumoHybrid.ValidationAgainstAllMicroOnSmall PROPERTIES LABELS "sumo;long" TIMEOUT 1500
                     ENVIRONMENT "SUMO_HOME=/usr/share/sumo;ERGOPARK=$<TARGET_FILE:ergopark>")
