// The WebAssembly decoder's binding (embind): .erg bytes from JavaScript in,
// the surface and its topology check out as plain JavaScript values. Every
// failure, C++ exceptions included, comes back as {error, code}, so no input
// can trap the module: web/ergc_decoder.js turns it into a thrown Error.
#include <emscripten/bind.h>
#include <emscripten/val.h>

#include <chrono>
#include <cstdint>
#include <exception>
#include <new>
#include <string>
#include <vector>

#include "core/vertex_normals.h"
#include "ergc/decode.h"
#include "ergc/sketch_info.h"

namespace ergc::web {
namespace {

using emscripten::typed_memory_view;
using emscripten::val;

//! A JavaScript copy of `values` (a view into the module's memory would go
//! stale when the memory grows).
template <typename T>
val typed_array_copy(const std::vector<T>& values) {
  return val(typed_memory_view(values.size(), values.data())).call<val>("slice");
}

template <typename T>
val js_array(const std::vector<T>& values) {
  val array = val::array();
  for (const T& v : values) array.call<void>("push", v);
  return array;
}

val error_value(const std::string& message, StatusCode code) {
  val error = val::object();
  error.set("error", message);
  error.set("code", static_cast<int>(code));
  return error;
}

//! x, y, z of each point, as float32.
std::vector<float> float_coordinates(const std::vector<Vec3>& points) {
  std::vector<float> coordinates;
  coordinates.reserve(3 * points.size());
  for (const Vec3& p : points) {
    coordinates.insert(coordinates.end(),
                       {static_cast<float>(p.x), static_cast<float>(p.y), static_cast<float>(p.z)});
  }
  return coordinates;
}

val surface_value(const Decoded& decoded) {
  const Mesh& mesh = decoded.mesh;
  std::vector<std::uint32_t> indices;
  indices.reserve(3 * mesh.triangles.size());
  for (const Triangle& t : mesh.triangles) indices.insert(indices.end(), t.begin(), t.end());
  std::vector<long> genus_per_component;
  for (const ComponentTopology& c : decoded.topology.components) {
    genus_per_component.push_back(c.genus.value_or(-1));
  }

  val out = val::object();
  out.set("positions", typed_array_copy(float_coordinates(mesh.positions)));
  out.set("indices", typed_array_copy(indices));
  out.set("normals", typed_array_copy(float_coordinates(area_weighted_vertex_normals(mesh))));
  // The keys and values of `ergc decode --json` (DESIGN), camel case kept as is.
  const TopologyReport& r = decoded.topology;
  out.set("vertices", static_cast<double>(r.vertices));
  out.set("faces", static_cast<double>(r.faces));
  out.set("closed", r.closed);
  out.set("manifold", r.manifold);
  out.set("euler", static_cast<double>(r.euler));
  out.set("genus", r.genus ? val(static_cast<double>(*r.genus)) : val::null());
  out.set("components", static_cast<double>(r.components.size()));
  out.set("genus_per_component", js_array(genus_per_component));
  out.set("original_genus", static_cast<double>(decoded.original.genus()));
  out.set("original_components", static_cast<double>(decoded.original.components()));
  out.set("original_genus_per_component", js_array(decoded.original.genus_per_component));
  out.set("topology_ok", decoded.topology_ok);
  out.set("topology_message", decoded.topology_message);
  return out;
}

//! The sketch's own geometry, for a viewer to draw over the surface:
//! `contours` [{points: Float32Array x y z ..., closed: true, height}],
//! `nodes` [{position: [x, y, z], type: "min" | ...}] and `arcs` [[lower, upper]].
void add_sketch_geometry(const SketchGeometry& geometry, val& out) {
  val contours = val::array();
  for (const SketchSection& section : geometry.contours) {
    val contour = val::object();
    contour.set("points", typed_array_copy(float_coordinates(section.points)));
    contour.set("closed", true);
    contour.set("height", section.height);
    contours.call<void>("push", contour);
  }
  val nodes = val::array();
  for (const SketchGraphNode& node : geometry.nodes) {
    val entry = val::object();
    entry.set("position",
              js_array(std::vector<double>{node.position.x, node.position.y, node.position.z}));
    entry.set("type", std::string(node_type_name(node.type)));
    nodes.call<void>("push", entry);
  }
  val arcs = val::array();
  for (const auto& [lower, upper] : geometry.arcs) {
    arcs.call<void>("push", js_array(std::vector<double>{static_cast<double>(lower),
                                                         static_cast<double>(upper)}));
  }
  out.set("contours", contours);
  out.set("nodes", nodes);
  out.set("arcs", arcs);
}

//! Decodes `bytes` (a Uint8Array) named `name` in messages, as `ergc decode`
//! does: a surface of another topology is returned with topology_ok false.
//! `decodeSeconds` is the time of ergc::decode alone, as the CLI's `seconds`.
val decode_sketch(const val& bytes, const std::string& name) {
  try {
    std::string data(bytes["length"].as<std::size_t>(), '\0');
    val(typed_memory_view(data.size(), reinterpret_cast<std::uint8_t*>(data.data())))
        .call<void>("set", bytes);
    DecodeSettings settings;
    settings.allow_topology_change = true;
    const auto start = std::chrono::steady_clock::now();
    auto decoded = decode(data, name, settings);
    const std::chrono::duration<double> seconds = std::chrono::steady_clock::now() - start;
    if (!decoded) return error_value(decoded.status().message(), decoded.status().code());
    auto geometry = sketch_geometry(data, name);
    if (!geometry) return error_value(geometry.status().message(), geometry.status().code());
    val out = surface_value(*decoded);
    add_sketch_geometry(*geometry, out);
    out.set("decodeSeconds", seconds.count());
    return out;
  } catch (const std::bad_alloc&) {
    return error_value(name + ": out of memory (the WebAssembly decoder's limit is 1 GB)",
                       StatusCode::kInternal);
  } catch (const std::exception& e) {
    return error_value(name + ": internal error: " + e.what(), StatusCode::kInternal);
  } catch (...) {
    return error_value(name + ": internal error", StatusCode::kInternal);
  }
}

}  // namespace
}  // namespace ergc::web

EMSCRIPTEN_BINDINGS(ergc) { emscripten::function("decode", &ergc::web::decode_sketch); }
