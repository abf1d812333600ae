#include "core/atomic_file.h"

#include <dirent.h>
#include <fcntl.h>
#include <signal.h>
#include <sys/stat.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <chrono>
#include <cstdlib>
#include <cstring>
#include <mutex>
#include <optional>
#include <random>
#include <set>

namespace ergc {
namespace {

std::string errno_text(int error) { return std::strerror(error); }

struct SplitPath {
  std::string directory;  // "." when the path has none
  std::string file_name;
};

SplitPath split_path(const std::string& path) {
  const std::size_t slash = path.find_last_of('/');
  if (slash == std::string::npos) return {".", path};
  if (slash == 0) return {"/", path.substr(1)};
  return {path.substr(0, slash), path.substr(slash + 1)};
}

// A name no other writer in this or another process is likely to pick; the
// exclusive create below makes a collision a retry, never an overwrite.
std::string random_suffix() {
  static std::atomic<unsigned> counter{0};
  std::random_device device;
  std::uint64_t bits = (std::uint64_t{device()} << 32) ^ device();
  bits ^= static_cast<std::uint64_t>(std::chrono::steady_clock::now().time_since_epoch().count());
  bits ^= std::uint64_t{counter.fetch_add(1)} << 48;
  bits ^= static_cast<std::uint64_t>(::getpid());
  static constexpr char kAlphabet[] = "abcdefghijklmnopqrstuvwxyz0123456789";
  std::string suffix;
  for (int i = 0; i < 10; ++i) {
    suffix += kAlphabet[bits % 36];
    bits /= 36;
  }
  return suffix;
}

// The temporary files being written now, for remove_temporary_files() to
// unlink from a signal handler: fixed slots of heap strings, claimed and
// released with atomic exchanges (lock-free, so async-signal-safe to read).
constexpr int kTemporarySlots = 256;
std::atomic<char*> g_temporaries[kTemporarySlots];

class TemporaryRegistration {
 public:
  explicit TemporaryRegistration(const std::string& path) {
    char* copy = ::strdup(path.c_str());
    for (int i = 0; i < kTemporarySlots && copy != nullptr; ++i) {
      char* expected = nullptr;
      if (g_temporaries[i].compare_exchange_strong(expected, copy)) {
        slot_ = i;
        return;
      }
    }
    std::free(copy);  // more writers than slots: this one is not cleaned on a signal
  }
  ~TemporaryRegistration() {
    if (slot_ >= 0) std::free(g_temporaries[slot_].exchange(nullptr));
  }
  TemporaryRegistration(const TemporaryRegistration&) = delete;
  TemporaryRegistration& operator=(const TemporaryRegistration&) = delete;

 private:
  int slot_ = -1;
};

// "NAME.ergc-tmp-HOST-PID-": what every temporary file of this process for
// NAME starts with after its leading dot, so that a later run can tell whose
// it was (remove_stale_temporaries).
std::string host_name() {
  char host[256] = {};
  if (::gethostname(host, sizeof host - 1) != 0 || host[0] == '\0') return "host";
  std::string name(host);
  for (char& c : name) {
    if (c == '-' || c == '/' || c == '.') c = '_';
  }
  return name;
}

// Removes, once per directory and process, the temporary files that an ergc
// killed by SIGKILL (or a power cut) left in `directory`: those of this host
// whose process no longer exists. A live writer's file is never touched.
void remove_stale_temporaries(const std::string& directory) {
  static std::mutex mutex;
  static std::set<std::string> cleaned;
  {
    std::lock_guard lock(mutex);
    if (!cleaned.insert(directory).second) return;
  }
  DIR* dir = ::opendir(directory.c_str());
  if (dir == nullptr) return;
  const std::string marker = ".ergc-tmp-" + host_name() + "-";
  while (const dirent* entry = ::readdir(dir)) {
    const std::string name = entry->d_name;
    const std::size_t at = name.find(marker);
    if (name.empty() || name[0] != '.' || at == std::string::npos) continue;
    const char* digits = name.c_str() + at + marker.size();
    char* end = nullptr;
    const long pid = std::strtol(digits, &end, 10);
    if (end == digits || *end != '-' || pid <= 0) continue;
    if (::kill(static_cast<pid_t>(pid), 0) == 0 || errno != ESRCH) continue;
    ::unlinkat(::dirfd(dir), entry->d_name, 0);
  }
  ::closedir(dir);
}

Status write_all(int fd, std::string_view bytes) {
  std::size_t done = 0;
  while (done < bytes.size()) {
    const ssize_t wrote = ::write(fd, bytes.data() + done, bytes.size() - done);
    if (wrote < 0) {
      if (errno == EINTR) continue;
      return internal_error(errno_text(errno));
    }
    done += static_cast<std::size_t>(wrote);
  }
  return Status::ok();
}

}  // namespace

Status write_file_atomically(const std::string& path, std::string_view bytes) {
  if (path.empty()) return usage_error("empty output path");
  const SplitPath parts = split_path(path);
  if (parts.file_name.empty() || parts.file_name == "." || parts.file_name == "..") {
    return usage_error(path + ": not a file name");
  }

  struct stat existing {};
  bool exists = false;
  if (::stat(path.c_str(), &existing) == 0) {
    exists = true;
    if (S_ISDIR(existing.st_mode)) return usage_error(path + ": is a directory");
    if (!S_ISREG(existing.st_mode)) {
      return usage_error(path + ": exists and is not a regular file; refusing to replace it");
    }
  }
  struct stat directory {};
  if (::stat(parts.directory.c_str(), &directory) != 0) {
    return usage_error(path + ": cannot write there (" + errno_text(errno) + ")");
  }
  if (!S_ISDIR(directory.st_mode)) return usage_error(path + ": parent is not a directory");

  remove_stale_temporaries(parts.directory);
  std::string temp_path;
  int fd = -1;
  const std::string prefix = (parts.directory == "/" ? std::string("/") : parts.directory + "/") +
                             "." + parts.file_name + ".ergc-tmp-" + host_name() + "-" +
                             std::to_string(::getpid()) + "-";
  // Registered before it is created: a signal landing just after the create
  // must find the name to remove (the name carries this process's id, so
  // unlinking it when the create did not happen touches no one else's file).
  std::optional<TemporaryRegistration> registration;
  for (int attempt = 0; attempt < 100 && fd < 0; ++attempt) {
    temp_path = prefix + random_suffix();
    registration.emplace(temp_path);
    fd = ::open(temp_path.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
    if (fd < 0 && errno != EEXIST) {
      return usage_error(path + ": cannot create a file there (" + errno_text(errno) + ")");
    }
  }
  if (fd < 0) return internal_error(path + ": cannot find a free temporary file name");

  // The output cannot be written (a full disk or quota, a file-size limit, a
  // read-only or failing device): a property of where it goes, not a bug, so
  // the same code as any other unwritable output.
  auto fail = [&](const std::string& what) {
    if (fd >= 0) ::close(fd);
    ::unlink(temp_path.c_str());
    return usage_error(path + ": cannot write the output: " + what);
  };

  if (exists && ::fchmod(fd, existing.st_mode & 07777) != 0) {
    return fail("cannot set permissions (" + errno_text(errno) + ")");
  }
  if (Status written = write_all(fd, bytes); !written.is_ok()) {
    return fail("write failed (" + written.message() + ")");
  }
  if (::fsync(fd) != 0) return fail("fsync failed (" + errno_text(errno) + ")");
  const int closed = ::close(fd);
  fd = -1;
  if (closed != 0) return fail("close failed (" + errno_text(errno) + ")");
  if (::rename(temp_path.c_str(), path.c_str()) != 0) {
    return fail("rename failed (" + errno_text(errno) + ")");
  }
  // Make the rename itself durable; failing here cannot be undone, and the
  // file is complete, so it is not an error.
  const int directory_fd = ::open(parts.directory.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (directory_fd >= 0) {
    ::fsync(directory_fd);
    ::close(directory_fd);
  }
  return Status::ok();
}

void remove_temporary_files() {
  for (std::atomic<char*>& slot : g_temporaries) {
    const char* path = slot.load();
    if (path != nullptr) ::unlink(path);
  }
}

bool is_same_file(const std::string& a, const std::string& b) {
  struct stat first {
  }, second{};
  if (::stat(a.c_str(), &first) != 0 || ::stat(b.c_str(), &second) != 0) return false;
  return first.st_dev == second.st_dev && first.st_ino == second.st_ino;
}

Status refuse_to_overwrite_input(const std::string& input, const std::string& output) {
  if (input == output || is_same_file(input, output)) {
    return usage_error(output + ": refusing to overwrite the input file " + input);
  }
  return Status::ok();
}

}  // namespace ergc
