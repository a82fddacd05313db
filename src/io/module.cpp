#include "io/module.hpp"

#include "io/input_file.hpp"

#include <dlfcn.h>

#include <cstdlib>
#include <stdexcept>

namespace ergopark::io {

void* module_symbol(const char* what, const char* env_override, const std::string& default_path, const char* name) {
  const char* override_path = std::getenv(env_override);
  const std::string path = override_path ? override_path : default_path;
  // A module the user names is bad input when it is no library (exit 2); ours missing is a broken install.
  const auto refuse = [&](const std::string& reason) {
    throw InputFileError(path, std::string("named by ") + env_override + ": cannot load " + what + ": " + reason);
  };
  if (override_path) {
    try {
      check_input(path);  // dlopen of a FIFO would block
    } catch (const InputFileError& e) {
      refuse(e.reason());
    }
  }
  // A module already loaded comes back at once (the loader counts references).
  void* handle = ::dlopen(path.c_str(), RTLD_NOW | RTLD_GLOBAL);
  if (!handle && override_path) refuse(::dlerror());
  if (!handle) throw std::runtime_error(std::string("cannot load ") + what + ": " + ::dlerror());
  void* entry = ::dlsym(handle, name);
  if (!entry && override_path) refuse(std::string("it has no ") + name);
  if (!entry) throw std::runtime_error(path + ": no " + name);
  return entry;
}

}  // namespace ergopark::io
