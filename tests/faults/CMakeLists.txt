# Faults and interruptions through the real binary: Interrupt.* and BadInput.* are quick ("cli"),
# the SUMO ones run SUMO ("sumo").
add_executable(faults_test faults_test.cpp)
target_link_libraries(faults_test PRIVATE GTest::gtest_main ergopark_options)
target_include_directories(faults_test PRIVATE "${PROJECT_SOURCE_DIR}/tests" "${PROJECT_SOURCE_DIR}/src")
target_link_libraries(faults_test PRIVATE Eigen3::Eigen PCG::pcg nlohmann_json::nlohmann_json)
target_compile_definitions(faults_test PRIVATE ERGOPARK_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                           ERGOPARK_SCRATCH_DIR="${CMAKE_CURRENT_BINARY_DIR}/scratch"
                           ERGOPARK_BINARY="$<TARGET_FILE:ergopark>")
if(ERGOPARK_MPI)
  target_compile_definitions(faults_test PRIVATE ERGOPARK_MPIEXEC="${MPIEXEC_EXECUTABLE}")
endif()
add_dependencies(faults_test ergopark)
gtest_discover_tests(faults_test TEST_FILTER "Interrupt.*:BadInput.*:Worker.*:Io.*" PROPERTIES LABELS cli)
gtest_discover_tests(faults_test TEST_FILTER "InterruptSumo.*:SumoFailure.*" PROPERTIES LABELS sumo
                     ENVIRONMENT "SUMO_HOME=/usr/share/sumo" TIMEOUT 600)
add_library(dying_plant MODULE dying_plant.cpp)
add_dependencies(faults_test dying_plant)
target_compile_definitions(faults_test PRIVATE ERGOPARK_DYING_PLANT="$<TARGET_FILE:dying_plant>")
