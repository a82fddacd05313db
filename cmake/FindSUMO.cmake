# SUMO's C++ client libraries (Debian's sumo package ships headers and libraries, no CMake config).
# Imported targets: SUMO::libsumo (in-process) and SUMO::libtraci (TraCI over a socket).
find_path(SUMO_INCLUDE_DIR libsumo/libsumo.h)
find_library(SUMO_LIBSUMO_LIBRARY sumocpp)
find_library(SUMO_LIBTRACI_LIBRARY tracicpp)
find_program(SUMO_EXECUTABLE sumo)
include(FindPackageHandleStandardArgs)
find_package_handle_standard_args(SUMO REQUIRED_VARS SUMO_INCLUDE_DIR SUMO_LIBSUMO_LIBRARY SUMO_LIBTRACI_LIBRARY SUMO_EXECUTABLE)
foreach(part libsumo libtraci)
  string(TOUPPER ${part} PART)
  if(SUMO_FOUND AND NOT TARGET SUMO::${part})
    add_library(SUMO::${part} UNKNOWN IMPORTED)
    set_target_properties(SUMO::${part} PROPERTIES IMPORTED_LOCATION "${SUMO_${PART}_LIBRARY}"
                          INTERFACE_INCLUDE_DIRECTORIES "${SUMO_INCLUDE_DIR}")
  endif()
endforeach()
