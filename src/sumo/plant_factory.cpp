#include "sumo/plant_factory.hpp"

#include "io/module.hpp"

// The library's entry point (defined in sumo_plant.cpp).
extern "C" {
using MakeSumoPlant = ergopark::loop::Plant* (*)(const ergopark::sumo::PlantRequest*);
}

namespace ergopark::sumo {

std::unique_ptr<loop::Plant> make_sumo_plant(const PlantRequest& request) {
  static const auto make = reinterpret_cast<MakeSumoPlant>(
      io::module_symbol("the SUMO plant", "ERGOPARK_SUMO_PLUGIN", ERGOPARK_SUMO_LIBRARY, "ergopark_make_sumo_plant"));
  return std::unique_ptr<loop::Plant>(make(&request));
}

}  // namespace ergopark::sumo
