#include "core/memory.h"

#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <limits>
#include <string>

namespace ergc {
namespace {

// A number read from the first line of `path`, or nothing ("max" reads as nothing).
bool read_number(const char* path, std::uint64_t* value) {
  std::ifstream in(path);
  std::string text;
  if (!(in >> text) || text.empty() || text[0] < '0' || text[0] > '9') return false;
  *value = std::stoull(text);
  return true;
}

}  // namespace

std::uint64_t available_memory_bytes() {
  std::uint64_t available = std::numeric_limits<std::uint64_t>::max();
  std::ifstream meminfo("/proc/meminfo");
  std::string key;
  std::uint64_t kib = 0;
  std::string unit;
  while (meminfo >> key >> kib >> unit) {
    if (key == "MemAvailable:") {
      available = kib * 1024;
      break;
    }
  }
  std::uint64_t limit = 0, usage = 0;
  if (read_number("/sys/fs/cgroup/memory.max", &limit) &&
      read_number("/sys/fs/cgroup/memory.current", &usage)) {
    available = std::min(available, limit > usage ? limit - usage : 0);
  }
  if (available == std::numeric_limits<std::uint64_t>::max()) {
    const long pages = ::sysconf(_SC_PHYS_PAGES), page = ::sysconf(_SC_PAGE_SIZE);
    if (pages > 0 && page > 0) available = static_cast<std::uint64_t>(pages) * page;
  }
  return available;
}

std::string format_bytes(std::uint64_t bytes) {
  char text[32];
  const double gib = static_cast<double>(bytes) / (1u << 30);
  if (gib >= 1) {
    std::snprintf(text, sizeof text, "%.1f GiB", gib);
  } else {
    std::snprintf(text, sizeof text, "%.0f MiB", static_cast<double>(bytes) / (1u << 20));
  }
  return text;
}

}  // namespace ergc
