#include "io/module.hpp"

#include <dlfcn.h>

#include <cstdlib>
#include <stdexcept>

namespace ergopark::io {

void* module_symbol(const char* what, const char* env_override, const std::string& default_path, const char* name) {
  const char* override_path = std::getenv(env_override);
  const std::string path = override_path ? override_path : default_path;
  // A module already loaded comes back at once (the loader counts references).
  void* handle = ::dlopen(path.c_str(), RTLD_NOW | RTLD_GLOBAL);
  if (!handle) throw std::runtime_error(std::string("cannot load ") + what + ": " + ::dlerror());
  void* entry = ::dlsym(handle, name);
  if (!entry) throw std::runtime_error(path + ": no " + name);
  return entry;
}

}  // namespace ergopark::io
