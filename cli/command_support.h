// What every verb shares: error reporting in the one-line contract form,
// option parsing helpers and the clock for `seconds`.
#pragma once

#include <CLI/CLI.hpp>
#include <chrono>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "ergc/mesh.h"
#include "ergc/status.h"
#include "ergc/topology.h"

namespace ergc::cli {

//! On SIGINT, SIGTERM or SIGHUP (unless ignored by the parent), unlinks the
//! output temporaries being written and lets the signal end the process, so
//! that no verb leaves a half-written hidden file. Batch mode replaces it
//! with its own handler, which lets writes in flight finish.
void remove_temporaries_on_signals();

//! Prints "ergc: error: MESSAGE" on stderr and returns the status's exit code.
int report_error(const Status& status);

//! Prints "ergc: note: MESSAGE" on stderr unless quiet.
void note(const std::string& message, bool quiet);

//! `x`, `y`, `z` or `X,Y,Z`: any finite non-zero vector, as given (the
//! library normalizes it).
Expected<Vec3> parse_direction(const std::string& text);

//! A CLI11 check that refuses NaN, infinities and anything that is not a
//! number (CLI11's own PositiveNumber and NonNegativeNumber let NaN through).
const CLI::Validator& finite_number();

//! `a,b,c`: finite heights.
Expected<std::vector<double>> parse_levels(const std::string& text);

//! Prints `json` on stdout as one line.
void print_json(const nlohmann::json& json);

class Stopwatch {
 public:
  Stopwatch() : start_(std::chrono::steady_clock::now()) {}
  double seconds() const {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  }

 private:
  std::chrono::steady_clock::time_point start_;
};

}  // namespace ergc::cli
