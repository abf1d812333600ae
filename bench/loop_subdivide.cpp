// Makes a large test mesh: Loop-subdivides a closed mesh with OpenMesh's
// uniform Loop subdivider, so each step multiplies the triangles by four and
// keeps the topology. The 4M-triangle benchmark (bench/large.sh) builds its
// input with it from the corpus's 1.2M-triangle turbine.
//
//   ergc_loop_subdivide IN OUT [--steps K]   (OUT by extension, as ergc writes)
#include <OpenMesh/Core/Mesh/TriMesh_ArrayKernelT.hh>
#include <OpenMesh/Tools/Subdivider/Uniform/LoopT.hh>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include "ergc/mesh_io.h"

namespace {

// OpenMesh's default traits use float points; doubles keep the subdivided
// surface exactly as smooth as Loop's masks make it.
struct DoubleTraits : OpenMesh::DefaultTraits {
  using Point = OpenMesh::Vec3d;
  using Normal = OpenMesh::Vec3d;
};
using HalfEdgeMesh = OpenMesh::TriMesh_ArrayKernelT<DoubleTraits>;

HalfEdgeMesh to_openmesh(const ergc::Mesh& mesh) {
  HalfEdgeMesh out;
  out.reserve(mesh.positions.size(), 3 * mesh.triangles.size() / 2, mesh.triangles.size());
  std::vector<HalfEdgeMesh::VertexHandle> handles;
  handles.reserve(mesh.positions.size());
  for (const ergc::Vec3& p : mesh.positions) handles.push_back(out.add_vertex({p.x, p.y, p.z}));
  for (const ergc::Triangle& t : mesh.triangles)
    out.add_face(handles[t[0]], handles[t[1]], handles[t[2]]);
  return out;
}

ergc::Mesh from_openmesh(const HalfEdgeMesh& mesh) {
  ergc::Mesh out;
  out.positions.reserve(mesh.n_vertices());
  out.triangles.reserve(mesh.n_faces());
  for (auto v : mesh.vertices()) {
    const auto& p = mesh.point(v);
    out.positions.push_back({p[0], p[1], p[2]});
  }
  for (auto f : mesh.faces()) {
    ergc::Triangle t{};
    int i = 0;
    for (auto v : mesh.fv_range(f)) t[i++] = static_cast<ergc::VertexIndex>(v.idx());
    out.triangles.push_back(t);
  }
  return out;
}

}  // namespace

int main(int argc, char** argv) {
  int steps = 1;
  std::vector<std::string> files;
  for (int i = 1; i < argc; ++i) {
    if (!std::strcmp(argv[i], "--steps") && i + 1 < argc) {
      steps = std::atoi(argv[++i]);
    } else {
      files.emplace_back(argv[i]);
    }
  }
  if (files.size() != 2 || steps < 1) {
    std::fprintf(stderr, "usage: ergc_loop_subdivide IN OUT [--steps K]\n");
    return 2;
  }
  auto mesh = ergc::read_mesh(files[0]);
  if (!mesh) {
    std::fprintf(stderr, "ergc_loop_subdivide: %s\n", mesh.status().message().c_str());
    return 3;
  }
  HalfEdgeMesh half_edge = to_openmesh(*mesh);
  if (half_edge.n_faces() != mesh->triangles.size()) {
    // OpenMesh refuses faces that would make the mesh non-manifold.
    std::fprintf(stderr, "ergc_loop_subdivide: %s: %zu of %zu faces are not manifold\n",
                 files[0].c_str(), mesh->triangles.size() - half_edge.n_faces(),
                 mesh->triangles.size());
    return 4;
  }
  OpenMesh::Subdivider::Uniform::LoopT<HalfEdgeMesh, double> loop;
  loop.attach(half_edge);
  loop(static_cast<std::size_t>(steps));
  loop.detach();
  const ergc::Mesh subdivided = from_openmesh(half_edge);
  if (const ergc::Status written = ergc::write_mesh(subdivided, files[1]);
      !written.is_ok()) {
    std::fprintf(stderr, "ergc_loop_subdivide: %s\n", written.message().c_str());
    return static_cast<int>(written.code());
  }
  std::printf("%s: %zu triangles -> %s: %zu triangles (%d Loop steps)\n", files[0].c_str(),
              mesh->triangles.size(), files[1].c_str(), subdivided.triangles.size(), steps);
  return 0;
}
