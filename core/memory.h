// How much memory the machine can give a request, so that work whose size
// the input or the options decide is refused up front rather than swapped or
// killed halfway.
#pragma once

#include <cstdint>
#include <string>

namespace ergc {

//! The memory available to this process now: the smaller of the kernel's
//! MemAvailable (/proc/meminfo) and the cgroup's limit less its usage, or the
//! physical memory when neither can be read.
std::uint64_t available_memory_bytes();

//! "12.3 GiB", "456 MiB": a byte count for messages.
std::string format_bytes(std::uint64_t bytes);

}  // namespace ergc
