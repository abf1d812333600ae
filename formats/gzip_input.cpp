#include "formats/gzip_input.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>
#include <zlib.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <limits>

#include "core/huge_pages.h"
#include "core/parse_error.h"

namespace ergc::formats {
namespace {

std::string errno_text(int error) { return std::strerror(error); }

// The ISIZE field of the last gzip member: the uncompressed size modulo 2^32.
// Only a hint for the first reservation; never trusted as a bound.
std::uint64_t gzip_size_hint(std::string_view compressed) {
  if (compressed.size() < 18) return 0;
  std::uint32_t size = 0;
  std::memcpy(&size, compressed.data() + compressed.size() - 4, 4);
  return size;
}

// Mesh files compress by a few times, not a hundred: past 64 MiB of output, a
// ratio above this is a decompression bomb rather than a mesh.
constexpr std::uint64_t kMaxInflationRatio = 100;
constexpr std::uint64_t kRatioCheckedAbove = std::uint64_t{64} << 20;

// A zlib stream: deflate method and a header checksum that is a multiple of 31.
bool has_zlib_header(std::string_view bytes) {
  if (bytes.size() < 2) return false;
  const unsigned method_and_flags = static_cast<unsigned char>(bytes[0]);
  const unsigned check = method_and_flags << 8 | static_cast<unsigned char>(bytes[1]);
  return (method_and_flags & 0x0f) == 8 && check % 31 == 0;
}

bool all_zero(std::string_view bytes) {
  return std::all_of(bytes.begin(), bytes.end(), [](char c) { return c == '\0'; });
}

}  // namespace

Expected<std::string> read_file_bytes(const std::string& path) {
  // O_NONBLOCK so that opening a FIFO without a writer (or a device) returns
  // at once; fstat then refuses it. It changes nothing for a regular file.
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC | O_NONBLOCK | O_NOCTTY);
  if (fd < 0) return parse_error(path, "cannot open (" + errno_text(errno) + ")");
  struct FdCloser {
    int fd;
    ~FdCloser() { ::close(fd); }
  } closer{fd};

  struct stat info {};
  if (::fstat(fd, &info) != 0) return parse_error(path, "cannot stat (" + errno_text(errno) + ")");
  if (S_ISDIR(info.st_mode)) return parse_error(path, "is a directory, not a mesh file");
  if (!S_ISREG(info.st_mode)) {
    return parse_error(path, std::string("is not a regular file (") +
                                 (S_ISFIFO(info.st_mode)   ? "a FIFO"
                                  : S_ISCHR(info.st_mode)  ? "a character device"
                                  : S_ISBLK(info.st_mode)  ? "a block device"
                                  : S_ISSOCK(info.st_mode) ? "a socket"
                                                           : "not a file") +
                                 ")");
  }
  const auto size = static_cast<std::uint64_t>(info.st_size);
  if (size > kMaxInputBytes) {
    return parse_error(path, "file is too large (" + std::to_string(size) + " bytes, limit " +
                                 std::to_string(kMaxInputBytes) + ")");
  }

  std::string bytes;
  resize_huge(bytes, static_cast<std::size_t>(size));
  std::size_t done = 0;
  while (done < bytes.size()) {
    const ssize_t got = ::read(fd, bytes.data() + done, bytes.size() - done);
    if (got < 0) {
      if (errno == EINTR) continue;
      return parse_error(path, "read failed (" + errno_text(errno) + ")");
    }
    if (got == 0) break;  // the file shrank while we read it
    done += static_cast<std::size_t>(got);
  }
  bytes.resize(done);
  return bytes;
}

bool has_gzip_magic(std::string_view bytes) {
  return bytes.size() >= 2 && static_cast<unsigned char>(bytes[0]) == 0x1f &&
         static_cast<unsigned char>(bytes[1]) == 0x8b;
}

Expected<std::string> gunzip(
    std::string_view compressed, const std::string& name, std::uint64_t max_output,
    const std::function<std::optional<std::uint64_t>(std::string_view head)>& extent) {
  if (compressed.empty()) return parse_error(name, "empty file (expected gzip data)");
  if (!has_gzip_magic(compressed) && !has_zlib_header(compressed)) {
    return parse_error_at_byte(name, "not gzip data (bad magic number)", 0);
  }

  z_stream stream{};
  // 15 + 32: the largest window, and detect gzip or zlib headers.
  if (inflateInit2(&stream, 15 + 32) != Z_OK) {
    return internal_error(name + ": zlib initialisation failed");
  }
  struct StreamEnder {
    z_stream* stream;
    ~StreamEnder() { inflateEnd(stream); }
  } ender{&stream};

  std::string out;
  const std::uint64_t hint = gzip_size_hint(compressed);
  // Reserve what the trailer announces only when it is plausible; grow by
  // doubling otherwise.
  std::uint64_t initial = std::max<std::uint64_t>(compressed.size() * 4, 1 << 16);
  if (hint > initial && hint <= compressed.size() * kMaxInflationRatio && hint <= max_output) {
    initial = hint + 1;  // +1 so that the end of the stream is seen without growing
  }
  initial = std::min<std::uint64_t>(initial, max_output + 1);
  // With an extent to ask, start small and size the output once it is known.
  const std::uint64_t sized_for_all = initial;
  if (extent) initial = std::min<std::uint64_t>(initial, std::uint64_t{1} << 17);
  resize_huge(out, static_cast<std::size_t>(initial));

  const auto* next_in = reinterpret_cast<const Bytef*>(compressed.data());
  std::size_t in_left = compressed.size();
  std::size_t produced = 0;           // bytes kept in `out`
  std::uint64_t discarded = 0;        // bytes inflated past the extent, not kept
  std::optional<std::uint64_t> keep;  // the extent, once asked
  bool asked = !extent;
  constexpr std::size_t kAskAfter = std::size_t{64} << 10;
  const auto ask = [&] {
    asked = true;
    keep = extent(std::string_view(out.data(), produced));
    if (keep && produced > *keep) {
      discarded += produced - *keep;
      produced = static_cast<std::size_t>(*keep);
    }
  };
  std::string scratch;  // where inflation goes past the extent: checked, not kept
  for (;;) {
    const std::uint64_t total = produced + discarded;
    if (total > kRatioCheckedAbove && total / kMaxInflationRatio > compressed.size()) {
      return parse_error(name, "gzip data inflates more than " +
                                   std::to_string(kMaxInflationRatio) +
                                   " times (a decompression bomb?); refusing it");
    }
    if (!asked && produced >= kAskAfter) {
      ask();
      const std::uint64_t wanted = keep ? std::min(*keep + 1, sized_for_all) : sized_for_all;
      if (wanted > out.size()) resize_huge(out, static_cast<std::size_t>(wanted));
    }
    const bool keeping = !keep || produced < *keep;
    if (!keeping && scratch.empty()) scratch.resize(std::size_t{1} << 16);
    if (keeping && produced == out.size()) {
      if (produced > max_output) break;
      const std::uint64_t grown =
          std::min<std::uint64_t>(std::uint64_t{out.size()} * 2, max_output + 1);
      resize_huge(out, static_cast<std::size_t>(grown));
    }
    // Bounded steps, so that the ratio check above runs every 16 MiB.
    constexpr std::size_t kChunk = std::size_t{16} << 20;
    stream.next_in = const_cast<Bytef*>(next_in);
    stream.avail_in = static_cast<uInt>(std::min(in_left, kChunk));
    stream.next_out = reinterpret_cast<Bytef*>(keeping ? out.data() + produced : scratch.data());
    stream.avail_out =
        static_cast<uInt>(keeping ? std::min(out.size() - produced, kChunk) : scratch.size());
    const uInt avail_in_before = stream.avail_in;
    const uInt avail_out_before = stream.avail_out;
    const int result = inflate(&stream, Z_NO_FLUSH);
    const std::size_t consumed = avail_in_before - stream.avail_in;
    next_in += consumed;
    in_left -= consumed;
    (keeping ? produced : discarded) += avail_out_before - stream.avail_out;
    const std::size_t at_byte = compressed.size() - in_left;

    if (result == Z_STREAM_END) {
      if (!asked) ask();  // a short stream: asked once it is all out
      if (in_left == 0) break;
      const std::string_view rest(reinterpret_cast<const char*>(next_in), in_left);
      if (has_gzip_magic(rest)) {  // another member follows (as `cat a.gz b.gz` makes)
        if (inflateReset(&stream) != Z_OK) return internal_error(name + ": zlib reset failed");
        continue;
      }
      if (all_zero(rest)) break;  // padding some tools append
      return parse_error_at_byte(name, "trailing garbage after the gzip data", at_byte);
    }
    if (result == Z_NEED_DICT || result == Z_DATA_ERROR) {
      const std::string detail = stream.msg != nullptr ? stream.msg : "invalid deflate data";
      return parse_error_at_byte(name, "corrupt gzip data: " + detail, at_byte);
    }
    if (result == Z_MEM_ERROR) return parse_error(name, "out of memory while inflating");
    if (result == Z_BUF_ERROR || result == Z_OK) {
      if (in_left == 0 && stream.avail_out > 0) {
        return parse_error_at_byte(name, "gzip data ends early (truncated file)", at_byte);
      }
      if (result == Z_BUF_ERROR && consumed == 0 && avail_out_before > 0) {
        return parse_error_at_byte(name, "corrupt gzip data", at_byte);
      }
      continue;
    }
    return parse_error_at_byte(
        name, "corrupt gzip data (zlib error " + std::to_string(result) + ")", at_byte);
  }
  if (produced > max_output) {
    return parse_error(name, "gzip data inflates to more than " + std::to_string(max_output) +
                                 " bytes; refusing it");
  }
  out.resize(produced);
  return out;
}

bool has_gz_suffix(std::string_view path) {
  if (path.size() < 3) return false;
  const std::string_view tail = path.substr(path.size() - 3);
  return tail[0] == '.' && (tail[1] == 'g' || tail[1] == 'G') && (tail[2] == 'z' || tail[2] == 'Z');
}

Expected<std::string> read_input_file(const std::string& path, bool* compressed) {
  if (compressed != nullptr) *compressed = false;
  Expected<std::string> bytes = read_file_bytes(path);
  if (!bytes || !has_gz_suffix(path)) return bytes;
  if (compressed != nullptr) *compressed = true;
  return gunzip(*bytes, path);
}

}  // namespace ergc::formats
