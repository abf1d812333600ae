#include "cli/progress.h"

#include <unistd.h>

#include <algorithm>
#include <utility>

namespace ergc::cli {
namespace {

std::string clock_text(double seconds) {
  const long s = static_cast<long>(seconds + 0.5);
  char text[32];
  if (s >= 3600) {
    std::snprintf(text, sizeof text, "%ld:%02ld:%02ld", s / 3600, s / 60 % 60, s % 60);
  } else {
    std::snprintf(text, sizeof text, "%ld:%02ld", s / 60, s % 60);
  }
  return text;
}

}  // namespace

ProgressBar::ProgressBar(std::size_t total_items, std::uint64_t total_weight, bool enabled)
    : total_items_(total_items),
      total_weight_(total_weight),
      enabled_(enabled),
      start_(std::chrono::steady_clock::now()) {
  std::lock_guard lock(mutex_);
  draw_locked();
}

bool ProgressBar::stderr_is_terminal() { return ::isatty(STDERR_FILENO) == 1; }

void ProgressBar::finished(std::uint64_t weight, bool ok) {
  std::lock_guard lock(mutex_);
  ++done_;
  if (!ok) ++failed_;
  done_weight_ += weight;
  draw_locked();
}

void ProgressBar::print_line(std::FILE* stream, const std::string& line) {
  std::lock_guard lock(mutex_);
  clear_locked();
  std::fputs(line.c_str(), stream);
  std::fputc('\n', stream);
  std::fflush(stream);
  draw_locked();
}

void ProgressBar::redraw() {
  std::lock_guard lock(mutex_);
  draw_locked();
}

void ProgressBar::finish() {
  std::lock_guard lock(mutex_);
  clear_locked();
  enabled_ = false;
}

void ProgressBar::clear_locked() {
  if (!drawn_) return;
  std::fputs("\r\033[K", stderr);
  std::fflush(stderr);
  drawn_ = false;
}

void ProgressBar::draw_locked() {
  if (!enabled_) return;
  constexpr int kWidth = 30;
  const double elapsed =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  const double fraction = total_weight_ > 0  ? static_cast<double>(done_weight_) / total_weight_
                          : total_items_ > 0 ? static_cast<double>(done_) / total_items_
                                             : 1.0;
  const int filled = static_cast<int>(fraction * kWidth);
  std::string bar(static_cast<std::size_t>(filled), '=');
  if (filled < kWidth) bar += '>';
  bar.resize(kWidth, ' ');
  std::string eta = "--:--";
  if (fraction > 0 && done_ < total_items_) eta = clock_text(elapsed * (1 - fraction) / fraction);
  if (done_ == total_items_) eta = "0:00";
  char text[256];
  std::snprintf(text, sizeof text, "\r\033[K[%s] %zu/%zu files", bar.c_str(), done_, total_items_);
  std::string line = text;
  if (failed_ > 0) line += ", " + std::to_string(failed_) + " failed";
  line += ", " + clock_text(elapsed) + " elapsed, ETA " + eta;
  std::fputs(line.c_str(), stderr);
  std::fflush(stderr);
  drawn_ = true;
}

namespace {
StageProgress* active_stage_line = nullptr;
}  // namespace

StageProgress::StageProgress(std::string verb, bool enabled)
    : verb_(std::move(verb)), enabled_(enabled), start_(std::chrono::steady_clock::now()) {
  if (enabled_) active_stage_line = this;
}

StageProgress::~StageProgress() {
  clear();
  if (active_stage_line == this) active_stage_line = nullptr;
}

void StageProgress::stage(const std::string& name) {
  stage_ = name;
  draw(-1);
}

void StageProgress::fraction(double done) {
  const auto now = std::chrono::steady_clock::now();
  if (drawn_ && now - last_draw_ < std::chrono::milliseconds(100)) return;
  draw(std::clamp(done, 0.0, 1.0));
}

void StageProgress::clear() {
  if (!drawn_) return;
  std::fputs("\r\033[K", stderr);
  std::fflush(stderr);
  drawn_ = false;
}

void StageProgress::draw(double fraction) {
  if (!enabled_) return;
  last_draw_ = std::chrono::steady_clock::now();
  const double elapsed = std::chrono::duration<double>(last_draw_ - start_).count();
  std::fprintf(stderr, "\r\033[Kergc %s: %s", verb_.c_str(), stage_.c_str());
  if (fraction >= 0) std::fprintf(stderr, " %d%%", static_cast<int>(fraction * 100));
  std::fprintf(stderr, " (%s)", clock_text(elapsed).c_str());
  std::fflush(stderr);
  drawn_ = true;
}

void show_stage(const std::string& name) {
  if (active_stage_line) active_stage_line->stage(name);
}

void clear_stage_line() {
  if (active_stage_line) active_stage_line->clear();
}

}  // namespace ergc::cli
