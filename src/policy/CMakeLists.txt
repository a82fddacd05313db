add_library(ergopark_policy OBJECT policy.cpp lti.cpp fixed.cpp band.cpp city.cpp)
target_include_directories(ergopark_policy PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(ergopark_policy PUBLIC ergopark_control PRIVATE ergopark_options fmt::fmt)
