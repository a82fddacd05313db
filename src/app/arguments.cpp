#include "app/arguments.hpp"

#include "scenario/input_error.hpp"
#include "sumo/option_policy.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <thread>

namespace ergopark::app {
void bad_argument(const std::string& option, const std::string& message) {
  throw scenario::InputError({scenario::Problem{"command line", 0, 0, option, message}});
}

std::size_t default_threads() { return std::max(1U, std::thread::hardware_concurrency()); }

std::string counted(std::size_t n, std::string_view one, std::string_view many) {
  return fmt::format("{} {}", n, n == 1 ? one : many);
}

CLI::Validator count_check(CountRange range) {
  return CLI::Validator(
      [range](std::string& text) -> std::string {
        std::uint64_t value = 0;
        return io::count_problem(text, range, value);
      },
      "");
}

CLI::Validator positive_check(double max) {
  return CLI::Validator(
      [max](std::string& text) -> std::string {
        char* end = nullptr;
        const double value = std::strtod(text.c_str(), &end);
        if (text.empty() || end != text.c_str() + text.size() || !std::isfinite(value) || !(value > 0.0) || value > max)
          return fmt::format("expected a number above 0 and at most {}, found '{}'", max, text);
        return "";
      },
      "");
}

void harden_options(CLI::App& app) {
  const CLI::Validator finite(
      [](std::string& text) -> std::string {
        char* end = nullptr;
        const double value = std::strtod(text.c_str(), &end);
        if (text.empty() || end != text.c_str() + text.size() || !std::isfinite(value))
          return "expected a finite number, found '" + text + "'";
        return "";
      },
      "");
  for (CLI::Option* option : app.get_options()) {
    if (option->get_positional()) continue;
    if (option->get_expected_max() > 1) option->allow_extra_args(false);
    if (option->get_type_name().starts_with("FLOAT")) option->check(finite);
  }
  for (CLI::App* sub : app.get_subcommands({})) harden_options(*sub);
}

CLI::Validator confidence_check() {
  return CLI::Validator(
      [](std::string& text) -> std::string {
        char* end = nullptr;
        const double value = std::strtod(text.c_str(), &end);
        if (text.empty() || end != text.c_str() + text.size() || !(value >= 0.5 && value < 1.0))
          return fmt::format("expected a confidence of at least 0.5 and below 1, found '{}'", text);
        return "";
      },
      "");
}

CLI::Validator host_port_check() {
  return CLI::Validator(
      [](std::string& text) -> std::string {
        const std::size_t colon = text.rfind(':');
        std::uint64_t port = 0;
        const char* digits = colon == std::string::npos ? text.data() + text.size() : text.data() + colon + 1;
        const auto [end, error] = std::from_chars(digits, text.data() + text.size(), port);
        if (colon == 0 || colon == std::string::npos || error != std::errc() || end != text.data() + text.size() ||
            port < 1 || port > 65535)
          return "expected HOST:PORT (a port from 1 to 65535), found '" + text + "'";
        return "";
      },
      "");
}

sumo::Transport transport_for(bool gui, const std::optional<std::string>& connect,
                              std::optional<double> connect_timeout_s) {
  // sumo-gui without a display exits at once, and libtraci would wait a minute for it to listen.
  // --connect drives a SUMO someone else started: there is no sumo-gui of ours to open.
  if (gui && connect)
    bad_argument("--gui", "cannot be combined with --connect (the SUMO at " + *connect + " is already running)");
  const auto set = [](const char* name) { return std::getenv(name) && *std::getenv(name); };
  if (gui && !set("DISPLAY") && !set("WAYLAND_DISPLAY"))
    bad_argument("--gui", "no display to open sumo-gui on (neither DISPLAY nor WAYLAND_DISPLAY is set); run without --gui");
  if (connect_timeout_s && !connect)
    bad_argument("--connect-timeout-s", "expected --connect too (it bounds the waits for that SUMO)");
  sumo::Transport transport{gui || connect.has_value(), gui ? "sumo-gui" : "sumo", connect};
  if (connect_timeout_s) transport.connect_timeout_s = *connect_timeout_s;
  return transport;
}

void check_count(const std::string& option, std::uint64_t value, CountRange range) {
  if (std::string problem = io::range_problem(value, range); !problem.empty())
    throw scenario::InputError({scenario::Problem{"command line", 0, 0, option, problem}});
}

void check_sumo_options(const std::string& where, const std::vector<std::string>& words) {
  std::vector<scenario::Problem> problems;
  for (std::string& problem : sumo::sumo_option_problems(words))
    problems.push_back(scenario::Problem{where, 0, 0, "--sumo-option", std::move(problem)});
  if (!problems.empty()) throw scenario::InputError(std::move(problems));
}

void refuse_checkpoint(const std::filesystem::path& file, const std::string& key, const std::string& message) {
  throw scenario::InputError({scenario::Problem{file.string(), 0, 0, key, message}});
}

std::uint64_t checkpoint_count(const nlohmann::json& j, const std::string& key, CountRange range,
                               const std::filesystem::path& file) {
  const auto refuse = [&](const std::string& message) { refuse_checkpoint(file, key, message); };
  if (!j.contains(key)) refuse("missing (not a checkpoint ergopark wrote?)");
  const nlohmann::json& v = j.at(key);
  if (!v.is_number_unsigned()) refuse(fmt::format("expected a whole number from {} to {}, found {}", range.min, range.max, v.dump()));
  const auto value = v.get<std::uint64_t>();
  if (std::string problem = io::range_problem(value, range); !problem.empty()) refuse(problem);
  return value;
}

}  // namespace ergopark::app
