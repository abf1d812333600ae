#include "formats/meshopt_buffers.h"

#include <meshoptimizer.h>

#include <limits>
#include <string>

#include "core/memory.h"

namespace ergc::formats {
namespace {

// The newest vertex codec version the linked meshoptimizer decodes: version 1
// (KHR_meshopt_compression, gltfpack -cz or -ce khr) arrived in 0.23.
constexpr int kVertexCodecVersion = MESHOPTIMIZER_VERSION >= 230 ? 1 : 0;

const char* mode_name(MeshoptMode mode) {
  switch (mode) {
    case MeshoptMode::kAttributes:
      return "ATTRIBUTES";
    case MeshoptMode::kTriangles:
      return "TRIANGLES";
    case MeshoptMode::kIndices:
      return "INDICES";
  }
  return "?";
}

// The extension's validity rules, which meshoptimizer asserts rather than
// checks.
Status check_layout(const MeshoptView& view) {
  const std::string what = std::string("mode ") + mode_name(view.mode) + " with byteStride " +
                           std::to_string(view.byte_stride);
  if (view.mode == MeshoptMode::kAttributes) {
    if (view.byte_stride == 0 || view.byte_stride > 256 || view.byte_stride % 4 != 0) {
      return bad_input(what + " (must be a multiple of 4 up to 256)");
    }
    const bool fits = view.filter == MeshoptFilter::kNone ||
                      (view.filter == MeshoptFilter::kOctahedral &&
                       (view.byte_stride == 4 || view.byte_stride == 8)) ||
                      (view.filter == MeshoptFilter::kQuaternion && view.byte_stride == 8) ||
                      view.filter == MeshoptFilter::kExponential;
    if (!fits) return bad_input(what + " does not fit its filter");
    return Status::ok();
  }
  if (view.byte_stride != 2 && view.byte_stride != 4) return bad_input(what + " (must be 2 or 4)");
  if (view.filter != MeshoptFilter::kNone) {
    return bad_input(std::string("mode ") + mode_name(view.mode) + " has a filter");
  }
  if (view.mode == MeshoptMode::kTriangles && view.count % 3 != 0) {
    return bad_input("mode TRIANGLES with count " + std::to_string(view.count) +
                     ", not a multiple of 3");
  }
  return Status::ok();
}

}  // namespace

std::optional<MeshoptMode> meshopt_mode(std::string_view text) {
  if (text == "ATTRIBUTES") return MeshoptMode::kAttributes;
  if (text == "TRIANGLES") return MeshoptMode::kTriangles;
  if (text == "INDICES") return MeshoptMode::kIndices;
  return std::nullopt;
}

std::optional<MeshoptFilter> meshopt_filter(std::string_view text) {
  if (text == "NONE") return MeshoptFilter::kNone;
  if (text == "OCTAHEDRAL") return MeshoptFilter::kOctahedral;
  if (text == "QUATERNION") return MeshoptFilter::kQuaternion;
  if (text == "EXPONENTIAL") return MeshoptFilter::kExponential;
  return std::nullopt;
}

Expected<std::vector<unsigned char>> decode_meshopt_view(const MeshoptView& view,
                                                         std::size_t max_bytes) {
  ERGC_RETURN_IF_ERROR(check_layout(view));
  if (view.count == 0) return std::vector<unsigned char>();
  const std::size_t compressed = view.compressed.size();
  // Both bounds before the multiplication can overflow, then the one the
  // bitstream sets: no count may make us allocate more than the bytes at hand
  // can describe.
  if (view.count > std::numeric_limits<std::size_t>::max() / view.byte_stride ||
      view.count * view.byte_stride / kMeshoptMaxExpansion > compressed) {
    return bad_input("count " + std::to_string(view.count) + " of " +
                     std::to_string(view.byte_stride) + " bytes cannot be held by " +
                     std::to_string(compressed) + " compressed bytes");
  }
  const std::size_t size = view.count * view.byte_stride;
  if (size > max_bytes) {
    return bad_input("decodes to " + format_bytes(size) + ", more than the " +
                     format_bytes(max_bytes) + " available");
  }
  const auto* data = reinterpret_cast<const unsigned char*>(view.compressed.data());
  if (view.mode == MeshoptMode::kAttributes && compressed > 0 && (data[0] & 0xf0) == 0xa0 &&
      (data[0] & 0x0f) > kVertexCodecVersion) {
    return bad_input("vertex data of codec version " + std::to_string(data[0] & 0x0f) +
                     ", which needs meshoptimizer 0.23 or later (ergc is built with " +
                     std::to_string(MESHOPTIMIZER_VERSION / 1000) + "." +
                     std::to_string(MESHOPTIMIZER_VERSION / 10 % 100) + ")");
  }
  std::vector<unsigned char> out(size);
  int result = 0;
  switch (view.mode) {
    case MeshoptMode::kAttributes:
      result =
          meshopt_decodeVertexBuffer(out.data(), view.count, view.byte_stride, data, compressed);
      break;
    case MeshoptMode::kTriangles:
      result =
          meshopt_decodeIndexBuffer(out.data(), view.count, view.byte_stride, data, compressed);
      break;
    case MeshoptMode::kIndices:
      result =
          meshopt_decodeIndexSequence(out.data(), view.count, view.byte_stride, data, compressed);
      break;
  }
  if (result != 0) {
    return bad_input(std::string("corrupt ") + mode_name(view.mode) + " data (meshoptimizer " +
                     (result == -1 ? "does not know its header" : "found it malformed") +
                     ", code " + std::to_string(result) + ")");
  }
  switch (view.filter) {
    case MeshoptFilter::kNone:
      break;
    case MeshoptFilter::kOctahedral:
      meshopt_decodeFilterOct(out.data(), view.count, view.byte_stride);
      break;
    case MeshoptFilter::kQuaternion:
      meshopt_decodeFilterQuat(out.data(), view.count, view.byte_stride);
      break;
    case MeshoptFilter::kExponential:
      meshopt_decodeFilterExp(out.data(), view.count, view.byte_stride);
      break;
  }
  return out;
}

}  // namespace ergc::formats
