# ergopark's tests. Labels:
#   unit        core maths, sampling, loop, scenario parsing; seconds in total (the asan preset runs these)
#   regression  the paper's ensemble, reduced, against tests/regression/paper_expected.json
#   cli         the built `ergopark` binary, run through tests/cli/run_cli.cmake
#   mpi         `mpiexec -n 2 ergopark ensemble` against one process (when ERGOPARK_MPI is on)
#   estimation  `ergopark estimate`: the mixed logit on Swissmetro, self-consistency over many surveys (tens of seconds)
#   docs        every relative link and anchor of README.md and docs/ resolves (tools/check_doc_links.py)
find_package(GTest REQUIRED)
include(GoogleTest)

set(ERGOPARK_TEST_LIBRARIES ergopark_core)

# One executable per <thing>_test.cpp, its gtest cases discovered as ctest tests with the given label.
function(ergopark_add_gtest source label)
  get_filename_component(name "${source}" NAME_WE)
  add_executable(${name} "${source}")
  target_link_libraries(${name} PRIVATE ${ERGOPARK_TEST_LIBRARIES} ${ARGN} GTest::gtest_main ergopark_options)
  target_include_directories(${name} PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}")
  target_compile_definitions(${name} PRIVATE ERGOPARK_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  # Discovery runs the binary once; sanitizer builds start slowly, hence the generous timeout.
  gtest_discover_tests(${name} PROPERTIES LABELS "${label}" DISCOVERY_TIMEOUT 120)
endfunction()

foreach(source IN ITEMS
        unit/random_test.cpp
        unit/logit_test.cpp
        unit/population_test.cpp
        unit/state_space_test.cpp
        unit/controller_test.cpp
        unit/signals_test.cpp
        unit/feedback_loop_test.cpp
        unit/step_statistics_test.cpp
        unit/ensemble_test.cpp
        unit/ensemble_resume_test.cpp
        unit/checkpoint_test.cpp
        unit/scenario_test.cpp
        unit/output_test.cpp
        unit/response_test.cpp
        unit/design_test.cpp
        unit/tuner_test.cpp
        unit/rewrite_test.cpp
        unit/policy_test.cpp
        unit/city_policy_test.cpp
        unit/diagnose_statistics_test.cpp
        unit/diagnose_test.cpp
        unit/parking_search_test.cpp
        unit/bus_service_test.cpp
        unit/learning_test.cpp
        unit/charger_queue_test.cpp
        unit/step_totals_test.cpp
        unit/output_analysis_test.cpp
        unit/gate_test.cpp
        unit/comparison_validation_test.cpp
        unit/estimate_test.cpp
        unit/estimate_mixed_logit_test.cpp
        unit/estimate_transfer_test.cpp
        unit/estimate_variants_test.cpp
        unit/sumo_failure_test.cpp)
  ergopark_add_gtest(${source} unit)
endforeach()

ergopark_add_gtest(unit/estimate_mixture_test.cpp estimation)
ergopark_add_gtest(unit/estimate_population_test.cpp estimation)
ergopark_add_gtest(unit/schema_test.cpp unit nlohmann_json::nlohmann_json)
# The scenario schema (scenarios/schema/scenario.schema.json; schema_test.cpp holds it against the loader):
# every bundled and valid test scenario carries the editors' modeline and validates; the bad scenarios
# whose mistakes are in the file's shape are refused by it too (the others need the network or the
# controller's poles: only the loader sees those); docs/scenario-keys.md is what tools/schema_docs.py makes.
set(ERGOPARK_SCHEMA "${PROJECT_SOURCE_DIR}/scenarios/schema/scenario.schema.json")
file(GLOB ERGOPARK_VALID_SCENARIOS "${PROJECT_SOURCE_DIR}/scenarios/*.yaml" "${PROJECT_SOURCE_DIR}/tests/data/*.yaml"
     "${PROJECT_SOURCE_DIR}/tests/data/schema/*.yaml")
add_test(NAME schema.scenarios_validate
         COMMAND "${Python3_EXECUTABLE}" "${PROJECT_SOURCE_DIR}/tools/validate_scenarios.py" "${ERGOPARK_SCHEMA}"
                 ${ERGOPARK_VALID_SCENARIOS})
set(ERGOPARK_SCHEMA_REFUSES bad_currency missing_key out_of_range three_mistakes unknown_key wrong_type zero_chargers)
list(TRANSFORM ERGOPARK_SCHEMA_REFUSES PREPEND "${PROJECT_SOURCE_DIR}/tests/data/bad/")
list(TRANSFORM ERGOPARK_SCHEMA_REFUSES APPEND ".yaml")
add_test(NAME schema.bad_scenarios_refused
         COMMAND "${Python3_EXECUTABLE}" "${PROJECT_SOURCE_DIR}/tools/validate_scenarios.py" --expect-invalid
                 "${ERGOPARK_SCHEMA}" ${ERGOPARK_SCHEMA_REFUSES})
add_test(NAME schema.docs_up_to_date
         COMMAND "${Python3_EXECUTABLE}" "${PROJECT_SOURCE_DIR}/tools/schema_docs.py" --check "${ERGOPARK_SCHEMA}"
                 "${PROJECT_SOURCE_DIR}/docs/scenario-keys.md")
set_tests_properties(schema.scenarios_validate schema.bad_scenarios_refused schema.docs_up_to_date PROPERTIES LABELS unit)
ergopark_add_gtest(regression/paper_regression_test.cpp regression nlohmann_json::nlohmann_json)
# The paper's loop against tools/paper_numpy.py, an independent NumPy model, in distribution: each run's
# window means (Welch's t, log sd ratio) and every step's ensemble mean and std of each occupancy, at
# Bonferroni thresholds for a family-wise error of 1e-3. --self-test: the paper passes, and four wrong
# loops the regression test lets through (2-step delay, alpha flipped, suburb2's beta 0.9, 2-step moving
# average) fail. 4000 runs x 1000 steps: about 10 s on 2 loaded cores; the timeout leaves room for a busier machine.
add_test(NAME regression.paper_cross_check_numpy
         COMMAND "${Python3_EXECUTABLE}" "${PROJECT_SOURCE_DIR}/tools/cross_check_paper.py" --self-test
                 --ergopark $<TARGET_FILE:ergopark> --scenario "${PROJECT_SOURCE_DIR}/scenarios/paper.yaml"
                 --out "${CMAKE_CURRENT_BINARY_DIR}/cross_check")
set_tests_properties(regression.paper_cross_check_numpy PROPERTIES LABELS regression TIMEOUT 300)

# The block order of src/include_order.txt: no include in src/ points up (tools/check_include_order.py).
# Its second test runs the checker on a tree with a back-arrow and an unlisted block, which it must name.
add_test(NAME unit.include_order
         COMMAND "${Python3_EXECUTABLE}" "${PROJECT_SOURCE_DIR}/tools/check_include_order.py" "${PROJECT_SOURCE_DIR}/src")
add_test(NAME unit.include_order_finds_back_arrows
         COMMAND "${Python3_EXECUTABLE}" "${PROJECT_SOURCE_DIR}/tools/check_include_order.py"
                 "${CMAKE_CURRENT_SOURCE_DIR}/data/include_order/src")
set_tests_properties(unit.include_order PROPERTIES LABELS unit)
set_tests_properties(unit.include_order_finds_back_arrows PROPERTIES LABELS unit PASS_REGULAR_EXPRESSION
  "^src/extra: block extra is not listed in include_order.txt\nsrc/loop/feedback_loop.hpp:3: loop includes \"app/commands.hpp\", but app sits above loop in include_order.txt \\(a back-arrow\\)\n2 problem\\(s\\) with the block order\n$")

add_subdirectory(cli)
add_subdirectory(sumo)
add_subdirectory(faults)
if(ERGOPARK_MPI)
  add_subdirectory(mpi)
endif()

# Every relative link and anchor of README.md and docs/ resolves (--self-test: broken ones are caught).
add_test(NAME docs_links COMMAND "${Python3_EXECUTABLE}" "${PROJECT_SOURCE_DIR}/tools/check_doc_links.py" --self-test
                                 "${PROJECT_SOURCE_DIR}")
set_tests_properties(docs_links PROPERTIES LABELS docs)
