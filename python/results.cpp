#include "python/results.h"

#include <optional>

#include "ergc/graph_export.h"
#include "ergc/node_type.h"
#include "python/arrays.h"

namespace ergc::python {
namespace {

namespace py = pybind11;

py::object optional_value(const std::optional<long>& value) {
  return value ? py::object(py::int_(*value)) : py::object(py::none());
}

py::tuple point_tuple(const Vec3& p) { return py::make_tuple(p.x, p.y, p.z); }

template <typename Index>
py::list index_list(const std::vector<Index>& indices) {
  py::list list;
  for (const Index index : indices) list.append(index);
  return list;
}

// The library's JSON objects (graph_summary_json, topology_json, ...) are
// the one definition of the tool's --json keys; parsing them keeps the
// module's dicts and the tool's output the same.
py::object json_object(const std::string& json) {
  return py::module_::import("json").attr("loads")(json);
}

py::object graph_summary(const ReebGraph& graph) { return json_object(graph_summary_json(graph)); }

}  // namespace

py::dict topology_dict(const TopologyReport& r) {
  py::dict d = json_object(topology_json(r));
  // Points are tuples in the module (as graph_dict's direction is), lists in JSON.
  if (!d["bbox"].is_none()) {
    py::dict bbox = d["bbox"].cast<py::dict>();
    bbox["min"] = point_tuple(r.bounding_box.min);
    bbox["max"] = point_tuple(r.bounding_box.max);
  }
  return d;
}

py::dict sketch_info_dict(const SketchInfo& info) { return json_object(sketch_info_json(info)); }

py::dict repair_report_dict(const RepairReport& report) {
  py::dict d = json_object(repair_report_json(report));
  d["summary"] = report.summary();
  return d;
}

py::dict graph_dict(const ReebGraph& graph) {
  py::list nodes;
  for (const Node& node : graph.nodes) {
    py::dict n;
    n["type"] = node_type_name(node.type);
    n["extremum"] = node.extremum == ExtremumKind::kMinimum   ? py::object(py::str("min"))
                    : node.extremum == ExtremumKind::kMaximum ? py::object(py::str("max"))
                                                              : py::object(py::none());
    n["height_min"] = node.height_min;
    n["height_max"] = node.height_max;
    n["contours"] = index_list(node.contours);
    n["representative"] = vector_array(node.representative);
    n["component"] = node.component;
    nodes.append(n);
  }
  py::list arcs;
  for (const Arc& arc : graph.arcs) {
    arcs.append(py::dict(py::arg("lower") = arc.lower_node, py::arg("upper") = arc.upper_node,
                         py::arg("contours") = index_list(arc.contours)));
  }
  py::list contours;
  for (const Contour& contour : graph.contours) {
    contours.append(py::dict(py::arg("level") = contour.level, py::arg("height") = contour.height,
                             py::arg("arc") = contour.arc,
                             py::arg("points") = point_array(contour.points)));
  }
  py::array_t<double> levels(static_cast<py::ssize_t>(graph.levels.size()));
  std::copy(graph.levels.begin(), graph.levels.end(), levels.mutable_data());
  py::dict d;
  d["stats"] = graph_summary(graph);
  d["direction"] = point_tuple(graph.direction);
  d["levels"] = levels;
  d["nodes"] = nodes;
  d["arcs"] = arcs;
  d["contours"] = contours;
  return d;
}

py::dict decode_report_dict(const Decoded& decoded) {
  const TopologyReport& r = decoded.topology;
  const OriginalStats& original = decoded.original;
  py::list genus_per_component;
  for (const ComponentTopology& c : r.components)
    genus_per_component.append(optional_value(c.genus));
  py::dict d;
  d["vertices"] = r.vertices;
  d["faces"] = r.faces;
  d["closed"] = r.closed;
  d["manifold"] = r.manifold;
  d["consistently_oriented"] = r.consistently_oriented;
  d["euler"] = r.euler;
  d["genus"] = optional_value(r.genus);
  d["components"] = r.components.size();
  d["genus_per_component"] = genus_per_component;
  d["original_genus"] = original.genus();
  d["original_components"] = original.components();
  d["original_genus_per_component"] = index_list(original.genus_per_component);
  d["topology_ok"] = decoded.topology_ok;
  d["topology_message"] = decoded.topology_message;
  d["chunks"] = decoded.chunks;
  d["chunks_used"] = decoded.chunks_read;
  d["bytes_used"] = decoded.bytes_read;
  d["hausdorff_rel"] = decoded.hausdorff_rel;
  d["mean_rel"] = decoded.mean_rel;
  d["triangles_before_decimation"] = decoded.triangles_before_decimation;
  d["decimation_error"] = decoded.decimation_error;
  return d;
}

py::dict comparison_dict(const Comparison& c) {
  const auto summary = [](const std::optional<ReebGraph>& graph) {
    return graph ? graph_summary(*graph) : py::object(py::none());
  };
  py::dict d;
  d["same_topology"] = c.same_topology;
  d["hausdorff"] = c.hausdorff;
  d["hausdorff_rel"] = c.hausdorff_rel();
  d["hausdorff_a_to_b"] = c.a_to_b;
  d["hausdorff_b_to_a"] = c.b_to_a;
  d["mean"] = c.mean;
  d["mean_rel"] = c.mean_rel();
  d["diagonal"] = c.diagonal;
  d["samples"] = c.samples;
  d["normal_deviation_deg"] = c.normal_deviation_deg;
  d["self_intersects"] =
      c.b_self_intersects ? py::object(py::bool_(*c.b_self_intersects)) : py::object(py::none());
  d["a"] = topology_dict(c.a);
  d["b"] = topology_dict(c.b);
  d["graph_a"] = summary(c.graph_a);
  d["graph_b"] = summary(c.graph_b);
  d["graph_a_error"] = c.graph_a_error;  // why graph_a is None; empty otherwise
  d["graph_b_error"] = c.graph_b_error;
  return d;
}

}  // namespace ergc::python
