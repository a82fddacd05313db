#pragma once
// Counts and seeds, range-checked at the door. CLI11 converts "-1" into a std::size_t as 2^64-1 and
// "18446744073709551616" as 2^64-1 too, and a checkpoint is only JSON: both are read here from their
// text (or JSON number) and refused with exit 2 unless they are whole numbers within their range.
#include "io/count.hpp"
#include "sumo/settings.hpp"

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace ergopark::app {

// Exit 2: a command-line option (or argument) is bad; one line naming it.
[[noreturn]] void bad_argument(const std::string& option, const std::string& message);

// Threads and worker processes by default: every core.
std::size_t default_threads();

using io::CountRange;
using io::kDays, io::kPoints, io::kRuns, io::kSeed, io::kSteps, io::kThreads, io::kWorkers;

// A CLI11 check on the option's text, before CLI11 converts it: decimal digits only, within range.
CLI::Validator count_check(CountRange range);

// "1 suburb", "3 suburbs": a count with its noun in the right number.
std::string counted(std::size_t n, std::string_view one, std::string_view many);
// The same for a real number: finite and in (0, max].
CLI::Validator positive_check(double max);

// Every option of `app` and its subcommands, once all are added: a list option takes one value per
// occurrence (`--policies a,b SCENARIO` leaves SCENARIO positional; repeat the option for more), and a
// floating one refuses NaN and infinities (CLI11 converts them) whatever else it checks.
void harden_options(CLI::App& app);

// A confidence level (intervals, tests, a selection's guarantee): in [0.5, 1).
CLI::Validator confidence_check();

// --connect's HOST:PORT: a host, then a port from 1 to 65535.
CLI::Validator host_port_check();

// How SUMO is reached: in-process libsumo, or libtraci to sumo-gui (gui) or to a running server.
// Exit 2 for gui without a display, gui with connect, or connect_timeout_s without connect.
sumo::Transport transport_for(bool gui, const std::optional<std::string>& connect,
                              std::optional<double> connect_timeout_s);

// A value that did not come from the option's text (a default from the scenario): exit 2 naming
// the option unless within range.
void check_count(const std::string& option, std::uint64_t value, CountRange range);

// --sumo-option words (from the command line or a checkpoint's record of it) face the scenario's rule
// (sumo/option_policy.hpp): exit 2 with one line per refused word.
void check_sumo_options(const std::string& where, const std::vector<std::string>& words);

// j[key] of the checkpoint `file`, which must be an unsigned integer within range (exit 2 naming file
// and key otherwise, also when the key is missing).
std::uint64_t checkpoint_count(const nlohmann::json& j, const std::string& key, CountRange range,
                               const std::filesystem::path& file);

// Exit 2: the checkpoint `file` is unusable at `key`.
[[noreturn]] void refuse_checkpoint(const std::filesystem::path& file, const std::string& key, const std::string& message);

// j[key] of the checkpoint `file` as a T (`expected` says what that is, for the message).
template <class T>
T checkpoint_value(const nlohmann::json& j, const std::string& key, const char* expected,
                   const std::filesystem::path& file) {
  if (!j.contains(key)) refuse_checkpoint(file, key, "missing (not a checkpoint ergopark wrote?)");
  try {
    return j.at(key).get<T>();
  } catch (const nlohmann::json::exception&) {
    refuse_checkpoint(file, key, std::string("expected ") + expected + ", found " + j.at(key).dump().substr(0, 60));
  }
}

}  // namespace ergopark::app
