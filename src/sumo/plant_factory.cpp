#include "sumo/plant_factory.hpp"

#include <dlfcn.h>

#include <cstdlib>
#include <stdexcept>

extern "C" {
using MakeSumoPlant = ergopark::loop::Plant* (*)(const ergopark::sumo::PlantRequest*);
}

namespace ergopark::sumo {

std::unique_ptr<loop::Plant> make_sumo_plant(const PlantRequest& request) {
  static const MakeSumoPlant make = [] {
    const char* override_path = std::getenv("ERGOPARK_SUMO_PLUGIN");
    const std::string path = override_path ? override_path : ERGOPARK_SUMO_LIBRARY;
    void* library = ::dlopen(path.c_str(), RTLD_NOW | RTLD_GLOBAL);
    if (!library) throw std::runtime_error(std::string("cannot load the SUMO plant: ") + ::dlerror());
    auto* entry = reinterpret_cast<MakeSumoPlant>(::dlsym(library, "ergopark_make_sumo_plant"));
    if (!entry) throw std::runtime_error(path + ": no ergopark_make_sumo_plant");
    return entry;
  }();
  return std::unique_ptr<loop::Plant>(make(&request));
}

}  // namespace ergopark::sumo
