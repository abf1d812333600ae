#include "cli/batch_encode.h"

#include <signal.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <condition_variable>
#include <cstdio>
#include <filesystem>
#include <mutex>
#include <thread>

#include "cli/batch_inputs.h"
#include "cli/command_support.h"
#include "cli/progress.h"

namespace ergc::cli {

const char* const kBatchHelp =
    "Batch mode (several MESH arguments, a directory, or --shard): directories are\n"
    "scanned recursively for .obj .off .ply .stl .gltf .glb (and .gz); -o is an output\n"
    "directory and each mesh goes to DIR/<path relative to its argument>.erg (the\n"
    "extension kept, as in a.obj.erg, when two inputs differ only in it). A failed\n"
    "file is reported (\"ergc: error: FILE: reason\", or a JSON line with \"ok\": false)\n"
    "and the rest go on. --json prints one JSON line per file and a final summary.\n"
    "Exit codes in batch mode: 0 all encoded; otherwise the highest code among the\n"
    "failed files (3 unreadable or corrupt, 4 topology refused, 2 unwritable output,\n"
    "1 internal); 130 / 143 when interrupted by SIGINT / SIGTERM (only complete\n"
    "outputs are left).";

namespace {

namespace fs = std::filesystem;

// Set by the signal handler; read by workers and the main thread. Lock-free
// atomics are async-signal-safe.
std::atomic<int> g_signal{0};
std::atomic<int> g_signals_seen{0};
// Workers inside an atomic write: while it is non-zero the process must not
// exit, or a temporary file could stay behind.
std::atomic<int> g_writers{0};

extern "C" void on_interrupt(int signal_number) {
  int none = 0;
  g_signal.compare_exchange_strong(none, signal_number);
  // A second signal exits at once, unless a write is in flight (it is short).
  if (g_signals_seen.fetch_add(1) >= 1 && g_writers.load() == 0) _exit(128 + g_signal.load());
}

void install_interrupt_handlers() {
  struct sigaction action {};
  action.sa_handler = on_interrupt;
  sigemptyset(&action.sa_mask);
  action.sa_flags = SA_RESTART;
  for (const int signal_number : {SIGINT, SIGTERM}) {
    // A signal the parent ignores (nohup, `cmd &` in a script) stays ignored.
    struct sigaction previous {};
    if (sigaction(signal_number, nullptr, &previous) == 0 && previous.sa_handler == SIG_IGN) {
      continue;
    }
    sigaction(signal_number, &action, nullptr);
  }
}

const char* signal_name(int signal_number) {
  return signal_number == SIGINT ? "SIGINT" : signal_number == SIGTERM ? "SIGTERM" : "signal";
}

// "ergc: error: FILE: reason", without repeating the file when the message
// already starts with it.
std::string error_line(const std::string& file, const std::string& message) {
  if (message.rfind(file, 0) == 0) return "ergc: error: " + message;
  return "ergc: error: " + file + ": " + message;
}

struct BatchTotals {
  std::size_t ok = 0, failed = 0, abandoned = 0;
  std::uint64_t bytes = 0, triangles = 0;
  int exit_code = 0;
};

class BatchRun {
 public:
  BatchRun(const EncodeCliOptions& options, std::vector<BatchInput> inputs, bool show_bar)
      : options_(options),
        inputs_(std::move(inputs)),
        order_(inputs_.size()),
        progress_(inputs_.size(), total_weight(inputs_), show_bar) {
    // Largest first: a big file started last would leave the other workers idle.
    for (std::size_t i = 0; i < order_.size(); ++i) order_[i] = i;
    std::stable_sort(order_.begin(), order_.end(), [this](std::size_t a, std::size_t b) {
      return inputs_[a].size > inputs_[b].size;
    });
  }

  int run(unsigned jobs) {
    const Stopwatch clock;
    std::vector<std::thread> workers;
    for (unsigned j = 0; j < jobs; ++j) workers.emplace_back([this] { work(); });
    {
      std::unique_lock lock(state_mutex_);
      while (workers_done_ < jobs) {
        if (g_signal.load() != 0 && g_writers.load() == 0) {
          lock.unlock();
          interrupted(clock.seconds());  // does not return
        }
        state_changed_.wait_for(lock, std::chrono::milliseconds(100));
        progress_.redraw();
      }
    }
    for (std::thread& worker : workers) worker.join();
    if (g_signal.load() != 0) interrupted(clock.seconds());
    progress_.finish();
    print_summary(clock.seconds(), "");
    return totals_.exit_code;
  }

 private:
  static std::uint64_t total_weight(const std::vector<BatchInput>& inputs) {
    std::uint64_t sum = 0;
    for (const BatchInput& input : inputs) sum += std::max<std::uintmax_t>(input.size, 1);
    return sum;
  }

  void work() {
    while (g_signal.load() == 0) {
      const std::size_t next = next_.fetch_add(1);
      if (next >= order_.size()) break;
      encode(inputs_[order_[next]]);
    }
    std::lock_guard lock(state_mutex_);
    ++workers_done_;
    state_changed_.notify_all();
  }

  void encode(const BatchInput& input) {
    EncodeResult result;
    bool writing = false;
    std::error_code error;
    fs::create_directories(fs::path(input.output).parent_path(), error);
    if (error) {
      result.status =
          usage_error(input.output + ": cannot create its directory (" + error.message() + ")");
      result.exit_code = static_cast<int>(result.status.code());
    } else {
      const auto begin_write = [&writing] {
        // Counted before the flag is read, so the main thread never sees
        // zero writers while this one goes on to write.
        g_writers.fetch_add(1);
        if (g_signal.load() != 0) {
          g_writers.fetch_sub(1);
          return false;
        }
        writing = true;
        return true;
      };
      result = encode_mesh_file(options_, input.path, input.output, true, begin_write);
    }
    report(input, result);
    // Only after the report: an interrupt then exits with the line printed.
    if (writing) g_writers.fetch_sub(1);
  }

  void report(const BatchInput& input, const EncodeResult& result) {
    const std::uint64_t weight = std::max<std::uintmax_t>(input.size, 1);
    if (result.abandoned) {
      std::lock_guard lock(state_mutex_);
      ++totals_.abandoned;
      return;
    }
    const bool ok = result.status.is_ok() && result.exit_code == 0;
    {
      std::lock_guard lock(state_mutex_);
      if (ok) {
        ++totals_.ok;
        totals_.bytes += result.bytes;
        totals_.triangles += result.triangles;
      } else {
        ++totals_.failed;
        totals_.exit_code = std::max(totals_.exit_code, result.exit_code);
      }
    }
    const std::string message =
        result.status.is_ok() ? "graph invariants violated" : result.status.message();
    if (options_.json) {
      nlohmann::json json;
      if (ok) {
        json = result.json;
      } else {
        json["error"] = message;
        json["exit_code"] = result.exit_code;
      }
      json["file"] = input.path;
      json["ok"] = ok;
      progress_.print_line(stdout, json.dump());
    } else if (ok) {
      char text[64];
      std::snprintf(text, sizeof text, " (%zu bytes, %.3f s)", result.bytes, result.seconds);
      progress_.print_line(stdout, input.path + " -> " + result.output + text);
    } else {
      progress_.print_line(stderr, error_line(input.path, message));
    }
    progress_.finished(weight, ok);
  }

  void print_summary(double seconds, const std::string& interrupted_by) {
    std::lock_guard lock(state_mutex_);
    if (options_.json) {
      nlohmann::json summary = {{"files", inputs_.size()},
                                {"ok", totals_.ok},
                                {"failed", totals_.failed},
                                {"seconds", seconds},
                                {"bytes", totals_.bytes},
                                {"triangles", totals_.triangles},
                                {"not_encoded", inputs_.size() - totals_.ok - totals_.failed}};
      if (!interrupted_by.empty()) summary["interrupted"] = interrupted_by;
      std::printf("%s\n", nlohmann::json{{"summary", summary}}.dump().c_str());
    } else {
      std::printf("encoded %zu of %zu files (%zu failed) in %.3f s, %llu bytes\n", totals_.ok,
                  inputs_.size(), totals_.failed, seconds,
                  static_cast<unsigned long long>(totals_.bytes));
    }
    std::fflush(stdout);
  }

  [[noreturn]] void interrupted(double seconds) {
    const int signal_number = g_signal.load();
    // Hold the output lock so no worker prints half a line, then leave
    // without waiting for the encodes still computing: they have not
    // started writing (g_writers is zero) and will never start.
    progress_.finish();
    std::lock_guard lock(progress_.mutex());
    print_summary(seconds, signal_name(signal_number));
    std::fprintf(stderr,
                 "ergc: error: interrupted by %s: %zu of %zu files encoded, the rest not "
                 "written\n",
                 signal_name(signal_number), totals_.ok, inputs_.size());
    std::fflush(stderr);
    _exit(128 + signal_number);
  }

  const EncodeCliOptions& options_;
  const std::vector<BatchInput> inputs_;
  std::vector<std::size_t> order_;
  ProgressBar progress_;
  std::atomic<std::size_t> next_{0};
  std::mutex state_mutex_;
  std::condition_variable state_changed_;
  unsigned workers_done_ = 0;
  BatchTotals totals_;
};

}  // namespace

bool is_batch(const EncodeCliOptions& options) {
  if (options.inputs.size() > 1 || !options.shard.empty()) return true;
  std::error_code error;
  return !options.inputs.empty() && fs::is_directory(options.inputs.front(), error);
}

int run_batch_encode(const EncodeCliOptions& options) {
  Shard shard;
  if (!options.shard.empty()) {
    auto parsed = parse_shard(options.shard);
    if (!parsed) return report_error(parsed.status());
    shard = *parsed;
  }
  // The level options are shared by every file: check them once, up front.
  if (auto direction = parse_direction(options.in.direction); !direction) {
    return report_error(direction.status());
  }
  if (options.in.levels_option && options.in.levels_option->count() > 0) {
    if (auto levels = parse_levels(options.in.levels); !levels) {
      return report_error(levels.status());
    }
  }
  std::error_code error;
  if (fs::exists(options.output, error) && !fs::is_directory(options.output, error)) {
    return report_error(usage_error(options.output + ": not a directory (batch mode writes " +
                                    "one .erg per input into -o DIR)"));
  }
  auto all = collect_batch_inputs(options.inputs, options.output);
  if (!all) return report_error(all.status());
  std::vector<BatchInput> inputs = select_shard(*all, shard);
  fs::create_directories(options.output, error);
  if (error) {
    return report_error(
        usage_error(options.output + ": cannot create the directory (" + error.message() + ")"));
  }

  unsigned jobs = options.jobs > 0 ? static_cast<unsigned>(options.jobs)
                                   : std::max(1u, std::thread::hardware_concurrency());
  jobs =
      static_cast<unsigned>(std::max<std::size_t>(1, std::min<std::size_t>(jobs, inputs.size())));
  install_interrupt_handlers();
  const bool show_bar = !options.json && ProgressBar::stderr_is_terminal();
  BatchRun batch(options, std::move(inputs), show_bar);
  return batch.run(jobs);
}

}  // namespace ergc::cli
