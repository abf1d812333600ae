#include "formats/mesh_writers.h"

#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>

#include "core/byte_order.h"

namespace ergc::formats {
namespace {

// Appends the shortest representation that parses back to exactly `value`.
void append_double(std::string& out, double value) {
  char buffer[32];
  const auto [end, error] = std::to_chars(buffer, buffer + sizeof buffer, value);
  (void)error;  // 32 bytes always suffice for a double
  out.append(buffer, static_cast<std::size_t>(end - buffer));
}

void append_unsigned(std::string& out, std::uint64_t value) {
  char buffer[24];
  const auto [end, error] = std::to_chars(buffer, buffer + sizeof buffer, value);
  (void)error;
  out.append(buffer, static_cast<std::size_t>(end - buffer));
}

void append_position(std::string& out, const Vec3& p) {
  append_double(out, p.x);
  out += ' ';
  append_double(out, p.y);
  out += ' ';
  append_double(out, p.z);
  out += '\n';
}

}  // namespace

Status check_mesh_invariant(const Mesh& mesh) {
  if (mesh.positions.size() >= std::numeric_limits<VertexIndex>::max()) {
    return internal_error("mesh has too many vertices to write");
  }
  for (std::size_t v = 0; v < mesh.positions.size(); ++v) {
    const Vec3& p = mesh.positions[v];
    if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z)) {
      return internal_error("vertex " + std::to_string(v) + " has a non-finite coordinate");
    }
  }
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
    for (const VertexIndex v : mesh.triangles[t]) {
      if (v >= mesh.positions.size()) {
        return internal_error("triangle " + std::to_string(t) + " refers to vertex " +
                              std::to_string(v) + " of " + std::to_string(mesh.positions.size()));
      }
    }
  }
  return Status::ok();
}

Expected<std::string> write_obj_bytes(const Mesh& mesh) {
  ERGC_RETURN_IF_ERROR(check_mesh_invariant(mesh));
  std::string out;
  out.reserve(mesh.positions.size() * 40 + mesh.triangles.size() * 24 + 64);
  out += "# written by ergc\n";
  for (const Vec3& p : mesh.positions) {
    out += "v ";
    append_position(out, p);
  }
  for (const Triangle& t : mesh.triangles) {
    out += "f ";
    append_unsigned(out, std::uint64_t{t[0]} + 1);
    out += ' ';
    append_unsigned(out, std::uint64_t{t[1]} + 1);
    out += ' ';
    append_unsigned(out, std::uint64_t{t[2]} + 1);
    out += '\n';
  }
  return out;
}

Expected<std::string> write_off_bytes(const Mesh& mesh) {
  ERGC_RETURN_IF_ERROR(check_mesh_invariant(mesh));
  std::string out;
  out.reserve(mesh.positions.size() * 40 + mesh.triangles.size() * 24 + 64);
  out += "OFF\n";
  append_unsigned(out, mesh.positions.size());
  out += ' ';
  append_unsigned(out, mesh.triangles.size());
  out += " 0\n";
  for (const Vec3& p : mesh.positions) append_position(out, p);
  for (const Triangle& t : mesh.triangles) {
    out += "3 ";
    append_unsigned(out, t[0]);
    out += ' ';
    append_unsigned(out, t[1]);
    out += ' ';
    append_unsigned(out, t[2]);
    out += '\n';
  }
  return out;
}

Expected<std::string> write_ply_bytes(const Mesh& mesh) {
  ERGC_RETURN_IF_ERROR(check_mesh_invariant(mesh));
  std::string out;
  out += "ply\nformat binary_little_endian 1.0\ncomment written by ergc\nelement vertex ";
  append_unsigned(out, mesh.positions.size());
  out += "\nproperty double x\nproperty double y\nproperty double z\nelement face ";
  append_unsigned(out, mesh.triangles.size());
  out += "\nproperty list uchar uint vertex_indices\nend_header\n";
  const std::size_t header = out.size();
  out.resize(header + mesh.positions.size() * 24 + mesh.triangles.size() * 13);
  char* p = out.data() + header;
  for (const Vec3& v : mesh.positions) {
    std::memcpy(p, &v.x, 8);
    std::memcpy(p + 8, &v.y, 8);
    std::memcpy(p + 16, &v.z, 8);
    p += 24;
  }
  for (const Triangle& t : mesh.triangles) {
    *p = 3;
    std::memcpy(p + 1, t.data(), 12);
    p += 13;
  }
  return out;
}

Expected<std::string> write_stl_bytes(const Mesh& mesh) {
  ERGC_RETURN_IF_ERROR(check_mesh_invariant(mesh));
  if (mesh.triangles.size() > std::numeric_limits<std::uint32_t>::max()) {
    return internal_error("too many triangles for binary STL");
  }
  std::string out(80, ' ');
  const std::string_view banner = "binary STL written by ergc";
  out.replace(0, banner.size(), banner);
  append_le(out, static_cast<std::uint32_t>(mesh.triangles.size()));
  const std::size_t header = out.size();
  out.resize(header + mesh.triangles.size() * 50);
  char* p = out.data() + header;
  for (const Triangle& t : mesh.triangles) {
    const Vec3& a = mesh.positions[t[0]];
    const Vec3& b = mesh.positions[t[1]];
    const Vec3& c = mesh.positions[t[2]];
    Vec3 n = cross(b - a, c - a);
    const double length = norm(n);
    n = length > 0 ? n * (1.0 / length) : Vec3{};
    const float values[12] = {
        static_cast<float>(n.x), static_cast<float>(n.y), static_cast<float>(n.z),
        static_cast<float>(a.x), static_cast<float>(a.y), static_cast<float>(a.z),
        static_cast<float>(b.x), static_cast<float>(b.y), static_cast<float>(b.z),
        static_cast<float>(c.x), static_cast<float>(c.y), static_cast<float>(c.z)};
    for (int i = 3; i < 12; ++i) {
      if (!std::isfinite(values[i])) return internal_error("coordinate beyond float range for STL");
    }
    std::memcpy(p, values, 48);
    p[48] = 0;
    p[49] = 0;
    p += 50;
  }
  return out;
}

}  // namespace ergc::formats
