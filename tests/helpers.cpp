#include "tests/helpers.h"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <filesystem>
#include <map>
#include <unordered_map>

#include "container/container.h"
#include "encoder/sketch_builder.h"
#include "erg/prepared_mesh.h"
#include "erg/reeb_graph.h"
#include "ergc/files.h"

namespace ergc::test {
namespace {

constexpr double kPi = 3.14159265358979323846;

Vec3 normalized(Vec3 v) { return v * (1.0 / norm(v)); }

// Rotation matrix (rows) taking the z axis to `axis` (Rodrigues' formula).
std::array<Vec3, 3> rotation_z_to(Vec3 axis) {
  axis = normalized(axis);
  const Vec3 z{0, 0, 1};
  const Vec3 k = cross(z, axis);
  const double s = norm(k), c = dot(z, axis);
  if (s < 1e-15) {
    if (c > 0) return {Vec3{1, 0, 0}, Vec3{0, 1, 0}, Vec3{0, 0, 1}};
    return {Vec3{1, 0, 0}, Vec3{0, -1, 0}, Vec3{0, 0, -1}};
  }
  const Vec3 u = k * (1.0 / s);
  const double t = 1 - c;
  return {Vec3{c + u.x * u.x * t, u.x * u.y * t - u.z * s, u.x * u.z * t + u.y * s},
          Vec3{u.y * u.x * t + u.z * s, c + u.y * u.y * t, u.y * u.z * t - u.x * s},
          Vec3{u.z * u.x * t - u.y * s, u.z * u.y * t + u.x * s, c + u.z * u.z * t}};
}

}  // namespace

Mesh make_sphere(double radius, int rings, int segments, Vec3 center) {
  Mesh mesh;
  mesh.positions.push_back(center + Vec3{0, 0, -radius});
  for (int i = 1; i < rings; ++i) {
    const double theta = kPi * i / rings - kPi / 2;
    for (int j = 0; j < segments; ++j) {
      const double phi = 2 * kPi * j / segments;
      mesh.positions.push_back(center + Vec3{radius * std::cos(theta) * std::cos(phi),
                                             radius * std::cos(theta) * std::sin(phi),
                                             radius * std::sin(theta)});
    }
  }
  mesh.positions.push_back(center + Vec3{0, 0, radius});
  const auto ring_vertex = [&](int i, int j) {
    return static_cast<VertexIndex>(1 + (i - 1) * segments + (j % segments));
  };
  const VertexIndex top = static_cast<VertexIndex>(mesh.positions.size() - 1);
  for (int j = 0; j < segments; ++j) {
    mesh.triangles.push_back({0, ring_vertex(1, j + 1), ring_vertex(1, j)});
    mesh.triangles.push_back({top, ring_vertex(rings - 1, j), ring_vertex(rings - 1, j + 1)});
    for (int i = 1; i + 1 < rings; ++i) {
      mesh.triangles.push_back(
          {ring_vertex(i, j), ring_vertex(i, j + 1), ring_vertex(i + 1, j + 1)});
      mesh.triangles.push_back(
          {ring_vertex(i, j), ring_vertex(i + 1, j + 1), ring_vertex(i + 1, j)});
    }
  }
  return mesh;
}

Mesh make_torus(double R, double r, int major_segments, int minor_segments, Vec3 axis,
                Vec3 center) {
  Mesh mesh;
  for (int i = 0; i < major_segments; ++i) {
    // Half-step offsets keep the mesh free of vertices exactly on the
    // symmetry planes, like a scanned torus would be.
    const double u = 2 * kPi * (i + 0.25) / major_segments;
    for (int j = 0; j < minor_segments; ++j) {
      const double v = 2 * kPi * (j + 0.25) / minor_segments;
      mesh.positions.push_back({(R + r * std::cos(v)) * std::cos(u),
                                (R + r * std::cos(v)) * std::sin(u), r * std::sin(v)});
    }
  }
  const auto index = [&](int i, int j) {
    return static_cast<VertexIndex>((i % major_segments) * minor_segments + (j % minor_segments));
  };
  for (int i = 0; i < major_segments; ++i) {
    for (int j = 0; j < minor_segments; ++j) {
      mesh.triangles.push_back({index(i, j), index(i + 1, j), index(i + 1, j + 1)});
      mesh.triangles.push_back({index(i, j), index(i + 1, j + 1), index(i, j + 1)});
    }
  }
  rotate_z_to(mesh, axis);
  for (Vec3& p : mesh.positions) p = p + center;
  return mesh;
}

Mesh make_bipyramid(std::size_t n) {
  Mesh mesh;
  mesh.positions = {{0, 0, 1}, {0, 0, -1}};
  for (std::size_t i = 0; i < n; ++i) {
    const double angle = 2 * M_PI * static_cast<double>(i) / static_cast<double>(n);
    mesh.positions.push_back({std::cos(angle), std::sin(angle), 0});
  }
  for (std::size_t i = 0; i < n; ++i) {
    const auto a = static_cast<VertexIndex>(2 + i), b = static_cast<VertexIndex>(2 + (i + 1) % n);
    mesh.triangles.push_back({a, b, 0});
    mesh.triangles.push_back({b, a, 1});
  }
  return mesh;
}

Mesh make_box(Vec3 lo, Vec3 hi, int n) {
  Mesh mesh;
  std::map<std::array<int, 3>, VertexIndex> index_of;
  const auto vertex = [&](std::array<int, 3> g) {
    auto [it, inserted] = index_of.try_emplace(g, static_cast<VertexIndex>(mesh.positions.size()));
    if (inserted) {
      mesh.positions.push_back({lo.x + (hi.x - lo.x) * g[0] / n, lo.y + (hi.y - lo.y) * g[1] / n,
                                lo.z + (hi.z - lo.z) * g[2] / n});
    }
    return it->second;
  };
  // Each face: fixed axis a at 0 or n, spanned by axes b and c with b x c
  // pointing outward.
  for (int a = 0; a < 3; ++a) {
    for (int side = 0; side < 2; ++side) {
      int b = (a + 1) % 3, c = (a + 2) % 3;
      if (side == 0) std::swap(b, c);
      for (int i = 0; i < n; ++i) {
        for (int j = 0; j < n; ++j) {
          const auto at = [&](int di, int dj) {
            std::array<int, 3> g{};
            g[a] = side * n;
            g[b] = i + di;
            g[c] = j + dj;
            return vertex(g);
          };
          mesh.triangles.push_back({at(0, 0), at(1, 0), at(1, 1)});
          mesh.triangles.push_back({at(0, 0), at(1, 1), at(0, 1)});
        }
      }
    }
  }
  return mesh;
}

Mesh make_implicit(const std::function<double(const Vec3&)>& f, Vec3 lo, Vec3 hi, double cell) {
  const std::array<int, 3> cells{std::max(1, static_cast<int>(std::ceil((hi.x - lo.x) / cell))),
                                 std::max(1, static_cast<int>(std::ceil((hi.y - lo.y) / cell))),
                                 std::max(1, static_cast<int>(std::ceil((hi.z - lo.z) / cell)))};
  const auto grid_id = [&](int i, int j, int k) {
    return (i * (cells[1] + 1) + j) * (cells[2] + 1) + k;
  };
  const auto grid_point = [&](int i, int j, int k) {
    return Vec3{lo.x + cell * i, lo.y + cell * j, lo.z + cell * k};
  };
  std::vector<double> value(static_cast<std::size_t>(cells[0] + 1) * (cells[1] + 1) *
                            (cells[2] + 1));
  for (int i = 0; i <= cells[0]; ++i) {
    for (int j = 0; j <= cells[1]; ++j) {
      for (int k = 0; k <= cells[2]; ++k) {
        double v = f(grid_point(i, j, k));
        if (v == 0.0) v = 1e-12;  // the zero set must avoid grid points
        value[grid_id(i, j, k)] = v;
      }
    }
  }
  Mesh mesh;
  std::unordered_map<long long, VertexIndex> edge_vertex;
  const auto crossing = [&](int a, int b, Vec3 pa, Vec3 pb) {
    const long long key = static_cast<long long>(std::min(a, b)) * (1LL << 32) + std::max(a, b);
    auto [it, inserted] =
        edge_vertex.try_emplace(key, static_cast<VertexIndex>(mesh.positions.size()));
    if (inserted) {
      const double t = value[a] / (value[a] - value[b]);
      mesh.positions.push_back(pa + (pb - pa) * t);
    }
    return it->second;
  };
  // Kuhn's six tetrahedra per cube: walks from corner 000 to 111 along the
  // axes in each order; the decomposition matches across neighbouring cubes.
  static constexpr int kOrders[6][3] = {{0, 1, 2}, {0, 2, 1}, {1, 0, 2},
                                        {1, 2, 0}, {2, 0, 1}, {2, 1, 0}};
  for (int i = 0; i < cells[0]; ++i) {
    for (int j = 0; j < cells[1]; ++j) {
      for (int k = 0; k < cells[2]; ++k) {
        for (const auto& order : kOrders) {
          std::array<int, 3> g{i, j, k};
          std::array<int, 4> ids;
          std::array<Vec3, 4> pts;
          for (int s = 0; s < 4; ++s) {
            if (s > 0) ++g[order[s - 1]];
            ids[s] = grid_id(g[0], g[1], g[2]);
            pts[s] = grid_point(g[0], g[1], g[2]);
          }
          std::vector<int> inside, outside;
          for (int s = 0; s < 4; ++s) (value[ids[s]] < 0 ? inside : outside).push_back(s);
          if (inside.empty() || outside.empty()) continue;
          Vec3 in_center{}, out_center{};
          for (int s : inside) in_center = in_center + pts[s] * (1.0 / inside.size());
          for (int s : outside) out_center = out_center + pts[s] * (1.0 / outside.size());
          const auto emit = [&](VertexIndex a, VertexIndex b, VertexIndex c) {
            const Vec3 normal =
                cross(mesh.positions[b] - mesh.positions[a], mesh.positions[c] - mesh.positions[a]);
            if (dot(normal, out_center - in_center) < 0) std::swap(b, c);
            mesh.triangles.push_back({a, b, c});
          };
          const auto cut = [&](int s, int t) { return crossing(ids[s], ids[t], pts[s], pts[t]); };
          if (inside.size() == 1 || outside.size() == 1) {
            const auto& lone = inside.size() == 1 ? inside : outside;
            const auto& rest = inside.size() == 1 ? outside : inside;
            emit(cut(lone[0], rest[0]), cut(lone[0], rest[1]), cut(lone[0], rest[2]));
          } else {
            // A quad: the cycle in0-out0, in0-out1, in1-out1, in1-out0.
            const VertexIndex q0 = cut(inside[0], outside[0]), q1 = cut(inside[0], outside[1]);
            const VertexIndex q2 = cut(inside[1], outside[1]), q3 = cut(inside[1], outside[0]);
            emit(q0, q1, q2);
            emit(q0, q2, q3);
          }
        }
      }
    }
  }
  return mesh;
}

Mesh make_genus_chain(int genus, int cells_along_x) {
  const double R = 1.0, r = 0.35, spacing = 2.25;
  const auto f = [&](const Vec3& p) {
    double best = 1e300;
    for (int t = 0; t < genus; ++t) {
      const double dx = p.x - spacing * t;
      const double ring = std::sqrt(dx * dx + p.y * p.y) - R;
      best = std::min(best, ring * ring + p.z * p.z - r * r);
    }
    return best;
  };
  const double pad = R + r + 0.2;
  const double x_extent = spacing * (genus - 1) + 2 * pad;
  return make_implicit(f, {-pad, -pad, -(r + 0.2)}, {x_extent - pad, pad, r + 0.2},
                       x_extent / cells_along_x);
}

Mesh make_plate_with_holes(int holes, double cell) {
  const double length = 2.0 * holes + 1.0, width = 2.0, thickness = 0.5;
  // The max-norm of linear pieces: marching tetrahedra interpolates each
  // piece exactly, so faces come out flat.
  const auto f = [&](const Vec3& p) {
    double value = std::max({-p.x, p.x - length, -p.y, p.y - width, -p.z, p.z - thickness});
    for (int h = 0; h < holes; ++h) {
      const double cx = 1.5 + 2.0 * h, cy = 1.0, half = 0.5;
      value = std::max(value, -std::max(std::abs(p.x - cx) - half, std::abs(p.y - cy) - half));
    }
    return value;
  };
  // Offsets keep the faces off the grid's points.
  const Vec3 lo{-0.3 * cell - 2 * cell, -0.3 * cell - 2 * cell, -0.3 * cell - 2 * cell};
  return make_implicit(f, lo, {length + 3 * cell, width + 3 * cell, thickness + 3 * cell}, cell);
}

void rotate_z_to(Mesh& mesh, Vec3 axis) {
  const auto m = rotation_z_to(axis);
  for (Vec3& p : mesh.positions) p = {dot(m[0], p), dot(m[1], p), dot(m[2], p)};
}

void append(Mesh& mesh, const Mesh& other) {
  const auto offset = static_cast<VertexIndex>(mesh.positions.size());
  mesh.positions.insert(mesh.positions.end(), other.positions.begin(), other.positions.end());
  for (Triangle t : other.triangles)
    mesh.triangles.push_back({t[0] + offset, t[1] + offset, t[2] + offset});
}

std::string read_bytes(const std::string& path) {
  auto bytes = read_file(path);
  EXPECT_TRUE(bytes.has_value()) << bytes.status().message();
  return bytes ? *bytes : std::string();
}

void expect_bad_input(const Expected<Mesh>& result, const std::string& name,
                      const std::string& where) {
  ASSERT_FALSE(result.has_value()) << name << " was accepted";
  const std::string& message = result.status().message();
  EXPECT_EQ(result.status().code(), StatusCode::kBadInput) << message;
  EXPECT_NE(message.find(name + ": "), std::string::npos) << message;
  EXPECT_EQ(message.find('\n'), std::string::npos) << message;
  if (!where.empty()) {
    EXPECT_NE(message.find(where), std::string::npos)
        << "expected '" << where << "' in: " << message;
  }
}

std::string shared_mesh(const std::string& relative) {
  const std::filesystem::path path = std::filesystem::path(ERGC_SHARED_MESHES) / relative;
  return std::filesystem::exists(path) ? path.string() : std::string();
}

Sketch graph_sketch(const Mesh& mesh, Vec3 direction, int slices, int sections_per_arc) {
  auto prepared = erg::prepare_mesh(mesh);
  EXPECT_TRUE(prepared.has_value()) << prepared.status().message();
  GraphSettings options;
  options.direction = direction;
  options.slices = slices;
  auto graph = erg::build_erg(*prepared, options);
  EXPECT_TRUE(graph.has_value()) << graph.status().message();
  return encoder::build_sketch(*graph, prepared->topology, {sections_per_arc});
}

Status write_sketch(const std::string& path, const Sketch& sketch, bool draco) {
  auto bytes = container::encode_sketch(sketch, draco);
  if (!bytes) return bytes.status();
  return write_file(path, *bytes);
}

Expected<Sketch> read_sketch(const std::string& path, ContainerInfo* info) {
  auto bytes = read_file(path);
  if (!bytes) return bytes.status();
  return container::decode_sketch(*bytes, path, info);
}

}  // namespace ergc::test
