#include "sumo/plant_factory.hpp"

#include <dlfcn.h>

#include <cstdlib>
#include <stdexcept>
#include <string>
#include <utility>

// The library's entry point (defined in sumo_plant.cpp).
extern "C" {
using MakeSumoPlant = ergopark::loop::Plant* (*)(const ergopark::sumo::PlantRequest*);
}

namespace ergopark::sumo {
namespace {

// The SUMO plant library's symbol `name`, loading the library on first use.
void* plant_library_symbol(const char* name) {
  static const std::pair<void*, std::string> library = [] {
    const char* override_path = std::getenv("ERGOPARK_SUMO_PLUGIN");
    const std::string path = override_path ? override_path : ERGOPARK_SUMO_LIBRARY;
    void* handle = ::dlopen(path.c_str(), RTLD_NOW | RTLD_GLOBAL);
    if (!handle) throw std::runtime_error(std::string("cannot load the SUMO plant: ") + ::dlerror());
    return std::pair{handle, path};
  }();
  void* entry = ::dlsym(library.first, name);
  if (!entry) throw std::runtime_error(library.second + ": no " + name);
  return entry;
}

}  // namespace

std::unique_ptr<loop::Plant> make_sumo_plant(const PlantRequest& request) {
  static const auto make = reinterpret_cast<MakeSumoPlant>(plant_library_symbol("ergopark_make_sumo_plant"));
  return std::unique_ptr<loop::Plant>(make(&request));
}

}  // namespace ergopark::sumo
