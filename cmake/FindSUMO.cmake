# SUMO's C++ client libraries (Debian's sumo package ships headers and libraries, no CMake config).
# Imported targets: SUMO::libsumo (in-process) and SUMO::libtraci (TraCI over a socket).
find_path(SUMO_INCLUDE_DIR libsumo/libsumo.h)
find_library(SUMO_LIBSUMO_LIBRARY sumocpp)
find_library(SUMO_LIBTRACI_LIBRARY tracicpp)
find_program(SUMO_EXECUTABLE sumo)
# The version, from the binary beside the libraries (SUMO installs no version header).
if(SUMO_EXECUTABLE)
  execute_process(COMMAND "${SUMO_EXECUTABLE}" --version OUTPUT_VARIABLE sumo_banner ERROR_QUIET)
  string(REGEX MATCH "Version ([0-9]+(\\.[0-9]+)*)" sumo_match "${sumo_banner}")
  set(SUMO_VERSION "${CMAKE_MATCH_1}")
endif()
include(FindPackageHandleStandardArgs)
find_package_handle_standard_args(SUMO REQUIRED_VARS SUMO_INCLUDE_DIR SUMO_LIBSUMO_LIBRARY SUMO_LIBTRACI_LIBRARY SUMO_EXECUTABLE
                                  VERSION_VAR SUMO_VERSION)
foreach(part libsumo libtraci)
  string(TOUPPER ${part} PART)
  if(SUMO_FOUND AND NOT TARGET SUMO::${part})
    add_library(SUMO::${part} UNKNOWN IMPORTED)
    set_target_properties(SUMO::${part} PROPERTIES IMPORTED_LOCATION "${SUMO_${PART}_LIBRARY}"
                          INTERFACE_INCLUDE_DIRECTORIES "${SUMO_INCLUDE_DIR}")
  endif()
endforeach()
