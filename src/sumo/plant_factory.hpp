#pragma once
// The SUMO plant is built into its own shared library, loaded (dlopen) the first time a SUMO plant is
// made: Debian's libsumocpp pulls in about 230 shared libraries (SUMO's GUI, GDAL, OSG, ...), whose
// loading costs ~0.1 s and 45-80 MB per process, which abstract runs never need. The loading happens
// in the process that runs SUMO (a worker), so the coordinating process stays light.
#include "choice/population.hpp"
#include "loop/plant.hpp"
#include "sumo/settings.hpp"

#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace ergopark::sumo {

struct PlantRequest {
  SumoSettings settings;
  std::vector<std::string> suburbs;
  std::string city;
  std::vector<choice::DriverClass> classes;
  std::optional<std::filesystem::path> outputs;  // where SUMO's outputs go, if kept
  std::vector<choice::ClassesFrom> class_changes;  // events: the classes from a day on (counts fixed)
  std::vector<CapacitiesFrom> capacity_changes;    // events: parking capacities from a day on
};

// A SumoPlant (see sumo_plant.hpp). Throws SumoError-like std::runtime_error if the plant library
// cannot be loaded. The library is found at its build location, or at $ERGOPARK_SUMO_PLUGIN.
std::unique_ptr<loop::Plant> make_sumo_plant(const PlantRequest& request);

}  // namespace ergopark::sumo
