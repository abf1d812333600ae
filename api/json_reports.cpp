// The JSON objects of the command line contract (DESIGN.md) for the public
// result types, defined once for the ergc program and the Python module.
#include <nlohmann/json.hpp>

#include "ergc/repair.h"
#include "ergc/sketch_info.h"
#include "ergc/topology.h"

namespace ergc {
namespace {

// Keys in the order of the contract, for readers of the string (the Python
// module's dicts keep it); the program reparses and prints them sorted.
using Json = nlohmann::ordered_json;

}  // namespace

std::string topology_json(const TopologyReport& r) {
  Json genus_per_component = Json::array();
  for (const ComponentTopology& c : r.components) {
    genus_per_component.push_back(c.genus ? Json(*c.genus) : Json());
  }
  const auto box = [&](const Vec3& p) { return Json::array({p.x, p.y, p.z}); };
  const Json json = {
      {"vertices", r.vertices},
      {"faces", r.faces},
      {"edges", r.edges},
      {"components", r.components.size()},
      {"boundary_edges", r.boundary_edges},
      {"boundary_loops", r.boundary_loops},
      {"nonmanifold_edges", r.nonmanifold_edges},
      {"nonmanifold_vertices", r.nonmanifold_vertices},
      {"degenerate_faces", r.degenerate_faces},
      {"unreferenced_vertices", r.unreferenced_vertices},
      {"closed", r.closed},
      {"manifold", r.manifold},
      {"orientable", r.orientable},
      {"consistently_oriented", r.consistently_oriented},
      {"inconsistent_edges", r.inconsistent_edges},
      {"euler", r.euler},
      {"genus", r.genus ? Json(*r.genus) : Json()},
      {"genus_per_component", genus_per_component},
      {"bbox", r.bounding_box.empty() ? Json()
                                      : Json{{"min", box(r.bounding_box.min)},
                                             {"max", box(r.bounding_box.max)},
                                             {"diagonal", r.bounding_box.diagonal()}}}};
  return json.dump();
}

namespace {

//! A progressive sketch's chunks: the bytes up to each one's end, and the
//! stored distances of the prefix it ends.
Json chunks_json(const ContainerInfo& info) {
  Json chunks = Json::array();
  for (const ChunkInfo& c : info.chunks) {
    chunks.push_back(
        {{"bytes", c.bytes}, {"hausdorff_rel", c.hausdorff_rel}, {"mean_rel", c.mean_rel}});
  }
  return chunks;
}

}  // namespace

std::string sketch_info_json(const SketchInfo& s) {
  const ContainerInfo& info = s.container;
  const std::size_t* counts = s.node_counts;
  const BoundingBox& box = s.original.bounding_box;
  Json sections = Json::object();
  for (const SectionSize& section : info.sections) sections[section.name] = section.bytes;
  Json j;
  j["version"] = info.version;
  j["bytes"] = info.total_bytes;
  j["bits"] = info.bits;
  j["draco"] = info.draco;
  j["sections"] = sections;
  j["original"] = {{"vertices", s.original.vertices},
                   {"faces", s.original.faces},
                   {"euler", s.original.euler},
                   {"components", s.original.components()},
                   {"genus", s.original.genus()},
                   {"genus_per_component", s.original.genus_per_component},
                   {"bbox_min", {box.min.x, box.min.y, box.min.z}},
                   {"bbox_max", {box.max.x, box.max.y, box.max.z}}};
  j["direction"] = {s.direction.x, s.direction.y, s.direction.z};
  j["levels"] = s.levels;
  j["nodes"] = {{"total", s.nodes},    {"min", counts[0]},        {"max", counts[1]},
                {"saddle", counts[2]}, {"degenerate", counts[3]}, {"handle_like", counts[4]},
                {"macro", counts[5]}};
  j["arcs"] = s.arcs;
  j["loops"] = s.loops();
  j["contours"] = info.contours;
  j["points"] = info.points;
  j["genus"] = s.original.genus();
  j["euler"] = s.original.euler;
  j["components"] = s.original.components();
  j["max_error"] = s.max_error;
  j["hausdorff_rel"] = s.hausdorff_rel;
  j["mean_rel"] = s.mean_rel;
  j["chunk_count"] = info.chunks.size();
  j["chunks"] = chunks_json(info);
  return j.dump();
}

std::string repair_report_json(const RepairReport& r) {
  const Json json = {{"welded_vertices", r.welded_vertices},
                     {"degenerate_faces_removed", r.degenerate_faces_removed},
                     {"duplicate_faces_removed", r.duplicate_faces_removed},
                     {"isolated_vertices_removed", r.isolated_vertices_removed},
                     {"flipped_faces", r.flipped_faces},
                     {"nonmanifold_vertices_split", r.nonmanifold_vertices_split},
                     {"holes_filled", r.holes_filled},
                     {"hole_faces_added", r.hole_faces_added},
                     {"holes_unfaired", r.holes_unfaired}};
  return json.dump();
}

}  // namespace ergc
