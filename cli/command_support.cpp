#include "cli/command_support.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <csignal>
#include <iostream>

#include "cli/progress.h"
#include "core/atomic_file.h"

namespace ergc::cli {
namespace {

Expected<std::vector<double>> parse_numbers(const std::string& text, const char* what) {
  std::vector<double> values;
  std::size_t start = 0;
  while (start <= text.size()) {
    const std::size_t comma = std::min(text.find(',', start), text.size());
    const std::string item = text.substr(start, comma - start);
    double value = 0;
    const char* first = item.data();
    const char* last = item.data() + item.size();
    while (first < last && *first == ' ') ++first;
    const auto [end, error] = std::from_chars(first, last, value);
    if (error != std::errc() || end != last || !std::isfinite(value)) {
      return usage_error(std::string(what) + ": '" + item + "' is not a finite number");
    }
    values.push_back(value);
    start = comma + 1;
  }
  return values;
}

extern "C" void remove_temporaries_and_die(int signal_number) {
  ergc::remove_temporary_files();
  std::signal(signal_number, SIG_DFL);
  std::raise(signal_number);
}

}  // namespace

void remove_temporaries_on_signals() {
  for (const int signal_number : {SIGINT, SIGTERM, SIGHUP}) {
    struct sigaction previous {};
    // A signal the parent ignores (nohup, `cmd &` in a script) stays ignored.
    if (sigaction(signal_number, nullptr, &previous) == 0 && previous.sa_handler == SIG_IGN) {
      continue;
    }
    struct sigaction action {};
    action.sa_handler = remove_temporaries_and_die;
    sigemptyset(&action.sa_mask);
    sigaction(signal_number, &action, nullptr);
  }
}

int report_error(const Status& status) {
  clear_stage_line();
  std::cerr << "ergc: error: " << status.message() << '\n';
  return static_cast<int>(status.code());
}

void note(const std::string& message, bool quiet) {
  if (quiet) return;
  clear_stage_line();
  std::cerr << "ergc: note: " << message << '\n';
}

Expected<Vec3> parse_direction(const std::string& text) {
  if (text == "x" || text == "X") return Vec3{1, 0, 0};
  if (text == "y" || text == "Y") return Vec3{0, 1, 0};
  if (text == "z" || text == "Z") return Vec3{0, 0, 1};
  auto numbers = parse_numbers(text, "--direction");
  if (!numbers) return numbers.status();
  if (numbers->size() != 3) return usage_error("--direction takes x, y, z or three numbers X,Y,Z");
  const Vec3 d{(*numbers)[0], (*numbers)[1], (*numbers)[2]};
  // Refused here, before a large mesh is read; the library makes it a unit
  // vector.
  if (d.x == 0 && d.y == 0 && d.z == 0) return usage_error("--direction must not be zero");
  return d;
}

const CLI::Validator& finite_number() {
  static const CLI::Validator validator(
      [](std::string& text) -> std::string {
        double value = 0;
        const char* last = text.data() + text.size();
        const auto [end, error] = std::from_chars(text.data(), last, value);
        if (error != std::errc() || end != last || !std::isfinite(value)) {
          return "'" + text + "' is not a finite number";
        }
        return {};
      },
      "FINITE");
  return validator;
}

Expected<std::vector<double>> parse_levels(const std::string& text) {
  return parse_numbers(text, "--levels");
}

void print_json(const nlohmann::json& json) { std::cout << json.dump() << std::endl; }

}  // namespace ergc::cli
