// Progress on stderr, drawn only on a terminal: a one-line bar for batch
// work (counts, failures, elapsed time, ETA) and a stage line for the long
// steps of one large file.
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

//! "ergc VERB: stage 42% (0:03)" on one line of stderr while one large input
//! is worked on. While one that is enabled exists it is the active stage line:
//! show_stage() names its stage from anywhere in the verb, and the error and
//! note printers clear it first. For the main thread of a single-file verb
//! (batch mode has its ProgressBar). Draws nothing unless `enabled`.
class StageProgress {
 public:
  StageProgress(std::string verb, bool enabled);
  ~StageProgress();
  StageProgress(const StageProgress&) = delete;
  StageProgress& operator=(const StageProgress&) = delete;

  //! Starts a stage ("reading A", "distances"); its fraction is unknown.
  void stage(const std::string& name);
  //! The current stage's done fraction in [0, 1]; redrawn at most 10 times a second.
  void fraction(double done);
  //! Clears the line (call before printing results); stage() draws again.
  void clear();

 private:
  void draw(double fraction);

  const std::string verb_;
  const bool enabled_;
  std::string stage_;
  bool drawn_ = false;
  const std::chrono::steady_clock::time_point start_;
  std::chrono::steady_clock::time_point last_draw_;
};

//! Names the active StageProgress's stage; a no-op when there is none.
void show_stage(const std::string& name);

//! Clears the active stage line, if one is drawn, before a message is printed.
void clear_stage_line();

}  // namespace ergc::cli
