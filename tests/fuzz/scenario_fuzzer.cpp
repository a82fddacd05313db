// libFuzzer target for everything ergopark reads from a user's files: the first byte of an input picks
// the reader, the rest is the file's text.
//   0  a scenario (the scenario loader)
//   1  a network folder's layout.json, in a copy of networks/small
//   2  that folder's parking.add.xml (the additional file ergopark parses for areas and capacities)
//   3  a checkpoint.json (what --resume reads)
// Any input must either load or be rejected with an InputError (for a network folder, the
// std::runtime_error naming the file its loader throws); anything else (a crash, another exception, a
// leak, undefined behaviour, a hang) is a bug. tools/fuzz.sh runs it from the repository's scenarios/.
#include "app/experiment.hpp"
#include "scenario/input_error.hpp"
#include "scenario/scenario.hpp"
#include "sumo/settings.hpp"

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>

namespace {

namespace fs = std::filesystem;

// A private copy of networks/small (and the vehicle types beside it) whose files the inputs replace,
// removed at exit. Never destroyed itself: the exit handler that removes it runs after static destructors.
const fs::path& network_copy() {
  static const fs::path* folder = [] {
    char name[] = "/tmp/ergopark-fuzz-XXXXXX";
    if (!::mkdtemp(name)) std::abort();
    const fs::path root(name);
    fs::create_directories(root / "networks");
    fs::copy("../networks/small", root / "networks" / "small", fs::copy_options::recursive);
    fs::copy_file("../networks/vtypes.add.xml", root / "networks" / "vtypes.add.xml");
    std::atexit([] {
      std::error_code ignored;
      fs::remove_all(network_copy().parent_path().parent_path(), ignored);
    });
    return new fs::path(root / "networks" / "small");
  }();
  return *folder;
}

void load_network_with(const std::string& file, const std::string& text) {
  const fs::path original = fs::path("../networks/small") / file, replaced = network_copy() / file;
  std::ofstream(replaced, std::ios::binary | std::ios::trunc) << text;
  try {
    ergopark::sumo::load_network_layout(network_copy(), "city");
  } catch (const std::runtime_error&) {
    // Rejected with a message naming the file.
  }
  fs::copy_file(original, replaced, fs::copy_options::overwrite_existing);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  const std::string text(reinterpret_cast<const char*>(data) + 1, size - 1);
  try {
    switch (data[0] % 4) {
      case 0: ergopark::scenario::parse_scenario(text, "fuzz.yaml"); break;
      case 1: load_network_with("layout.json", text); break;
      case 2: load_network_with("parking.add.xml", text); break;
      default: ergopark::app::read_checkpoint(text, "fuzz/checkpoint.json"); break;
    }
  } catch (const ergopark::scenario::InputError&) {
    // Rejected with a message: the expected outcome for most inputs.
  }
  return 0;
}
