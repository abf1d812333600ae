// A one-line progress bar on stderr for batch work: counts, failures, elapsed
// time and ETA. Thread-safe; also serializes the lines printed around it.
#pragma once

#include <chrono>
#include <cstdint>
#include <cstdio>
#include <mutex>
#include <string>

namespace ergc::cli {

class ProgressBar {
 public:
  //! `total_weight` is the sum of the items' weights (e.g. input bytes), from
  //! which the ETA is estimated. Draws nothing unless `enabled`.
  ProgressBar(std::size_t total_items, std::uint64_t total_weight, bool enabled);

  //! True when stderr is a terminal: where a bar belongs.
  static bool stderr_is_terminal();

  //! Counts one finished item of `weight`; `ok` false counts it as failed.
  void finished(std::uint64_t weight, bool ok);

  //! Prints `line` (a newline is added) on `stream` with the bar cleared
  //! first and redrawn after, so lines and bar never mix.
  void print_line(std::FILE* stream, const std::string& line);

  //! Redraws the bar (the elapsed time moves even when no item finishes).
  void redraw();

  //! Clears the bar for good; later calls draw nothing.
  void finish();

  //! Locks what print_line locks, for output that must not interleave.
  std::mutex& mutex() { return mutex_; }

 private:
  void clear_locked();
  void draw_locked();

  std::mutex mutex_;
  const std::size_t total_items_;
  const std::uint64_t total_weight_;
  bool enabled_;
  std::size_t done_ = 0, failed_ = 0;
  std::uint64_t done_weight_ = 0;
  bool drawn_ = false;
  const std::chrono::steady_clock::time_point start_;
};

}  // namespace ergc::cli
