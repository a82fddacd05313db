// libFuzzer target for the scenario loader: any input must either parse or be rejected with an
// InputError; anything else (a crash, another exception, a leak, undefined behaviour, a hang) is a bug.
#include "scenario/input_error.hpp"
#include "scenario/scenario.hpp"

#include <cstddef>
#include <cstdint>
#include <string>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    ergopark::scenario::parse_scenario(std::string(reinterpret_cast<const char*>(data), size), "fuzz.yaml");
  } catch (const ergopark::scenario::InputError&) {
    // Rejected with a message: the expected outcome for most inputs.
  }
  return 0;
}
