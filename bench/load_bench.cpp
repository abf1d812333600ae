// Mesh loading throughput: loads each file given on the command line N times
// and prints milliseconds per load and million triangles per second: the first
// load (what one `ergc` run pays: fresh memory), then the median of N loads
// through read_mesh (file system included) and through read_mesh_from_memory
// (parsing alone; .gz inflation included), and the CPU time of the latter.
//
//   ergc_load_bench [-n N] MESH...
// A component bench: it may use formats/ internals (the raw file bytes)
// where the public API has no such step; the product benches use include/ergc only.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <string>
#include <vector>

#include "ergc/mesh_io.h"
#include "formats/gzip_input.h"

namespace {

using Clock = std::chrono::steady_clock;

double median(std::vector<double> values) {
  std::sort(values.begin(), values.end());
  const std::size_t n = values.size();
  return n % 2 == 1 ? values[n / 2] : 0.5 * (values[n / 2 - 1] + values[n / 2]);
}

// Median wall-clock milliseconds per call of `load`; `cpu_ms` (when given) gets
// the median process CPU time, which other processes on the machine disturb less.
template <typename Load>
double time_ms(int repeats, Load&& load, double* cpu_ms = nullptr) {
  std::vector<double> times, cpu_times;
  for (int i = 0; i < repeats; ++i) {
    const std::clock_t cpu_start = std::clock();
    const auto start = Clock::now();
    if (!load()) return -1;
    times.push_back(std::chrono::duration<double, std::milli>(Clock::now() - start).count());
    cpu_times.push_back(1000.0 * static_cast<double>(std::clock() - cpu_start) / CLOCKS_PER_SEC);
  }
  if (cpu_ms != nullptr) *cpu_ms = median(cpu_times);
  return median(times);
}

}  // namespace

int main(int argc, char** argv) {
  int repeats = 5;
  std::vector<std::string> files;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg == "-n" && i + 1 < argc) {
      repeats = std::max(1, std::atoi(argv[++i]));
    } else if (arg == "-h" || arg == "--help") {
      std::printf("usage: ergc_load_bench [-n N] MESH...\n");
      return 0;
    } else {
      files.push_back(arg);
    }
  }
  if (files.empty()) {
    std::fprintf(stderr, "usage: ergc_load_bench [-n N] MESH...\n");
    return 2;
  }

  std::printf("%-30s %-28s %8s %9s %9s %7s %9s %7s %9s %7s %7s\n", "file", "format", "vertices",
              "triangles", "first ms", "Mtri/s", "file ms", "Mtri/s", "memory ms", "Mtri/s",
              "cpu ms");
  int failures = 0;
  for (const std::string& path : files) {
    ergc::MeshReadInfo info;
    const auto start = Clock::now();
    ergc::Expected<ergc::Mesh> mesh = ergc::read_mesh(path, &info);
    const double first = std::chrono::duration<double, std::milli>(Clock::now() - start).count();
    if (!mesh) {
      std::fprintf(stderr, "%s\n", mesh.status().message().c_str());
      ++failures;
      continue;
    }
    const double triangles = static_cast<double>(mesh->triangle_count());
    const double from_file = time_ms(repeats, [&] { return bool(ergc::read_mesh(path)); });
    ergc::Expected<std::string> bytes = ergc::formats::read_file_bytes(path);
    double cpu = 0;
    const double from_memory = time_ms(
        repeats, [&] { return bool(ergc::read_mesh_from_memory(*bytes, path)); }, &cpu);
    const std::string format = info.format + (info.compressed ? ", gzip" : "");
    const std::size_t slash = path.find_last_of('/');
    const std::string name = slash == std::string::npos ? path : path.substr(slash + 1);
    std::printf("%-30s %-28s %8zu %9zu %9.1f %7.2f %9.1f %7.2f %9.1f %7.2f %7.1f\n", name.c_str(),
                format.c_str(), mesh->vertex_count(), mesh->triangle_count(), first,
                triangles / first / 1000.0, from_file, triangles / from_file / 1000.0, from_memory,
                triangles / from_memory / 1000.0, cpu);
  }
  return failures == 0 ? 0 : 1;
}
