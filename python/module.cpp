// The Python module `ergc`: the public API (include/ergc) over numpy arrays.
// Arguments are converted and checked with the GIL held; the library runs
// without it, so other Python threads keep going meanwhile.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <cstdint>
#include <optional>
#include <string>
#include <utility>

#include "ergc/ergc.h"
#include "python/arguments.h"
#include "python/arrays.h"
#include "python/errors.h"
#include "python/results.h"

namespace ergc::python {
namespace {

namespace py = pybind11;

// Runs `work` with the GIL released. It must not touch Python objects.
template <typename Work>
auto without_gil(Work&& work) {
  const py::gil_scoped_release release;
  return work();
}

// str, bytes or os.PathLike, as the file name the library opens.
std::string path_from(py::handle path) {
  return py::module_::import("os").attr("fsdecode")(path).cast<std::string>();
}

// A copy: a bytearray could change under a library call that runs without the GIL.
std::string bytes_from(py::handle data) {
  if (PyBytes_Check(data.ptr())) return data.cast<std::string>();
  if (PyByteArray_Check(data.ptr()) || PyMemoryView_Check(data.ptr())) {
    return py::bytes(py::reinterpret_steal<py::object>(PyBytes_FromObject(data.ptr())))
        .cast<std::string>();
  }
  throw py::type_error("data must be bytes, bytearray or memoryview, not " +
                       py::str(py::type::handle_of(data).attr("__name__")).cast<std::string>());
}

// `progress` (None or a callable taking the stage name) as the library's
// StageCallback. The library calls it on this thread without the GIL; the
// callback takes the GIL for the call. What the callable raises leaves the
// library call as error_already_set, which pybind11 raises again in Python.
// The callback holds the callable without a reference: it is copied where
// there is no GIL, and the caller's argument keeps the callable alive.
StageCallback stage_callback(py::handle progress) {
  if (progress.is_none()) return {};
  if (!PyCallable_Check(progress.ptr())) {
    throw py::type_error(
        "progress must be callable or None, not " +
        py::str(py::type::handle_of(progress).attr("__name__")).cast<std::string>());
  }
  return [callable = progress.ptr()](const std::string& stage) {
    const py::gil_scoped_acquire gil;
    const py::handle function(callable);
    function(stage);
  };
}

py::tuple mesh_tuple(const Mesh& mesh) {
  return py::make_tuple(point_array(mesh.positions), triangle_array(mesh.triangles));
}

py::tuple read_mesh_py(py::handle path) {
  const std::string file = path_from(path);
  return mesh_tuple(value_or_raise(without_gil([&] { return read_mesh(file); })));
}

void write_mesh_py(py::handle path, py::handle vertices, py::handle faces, bool draco,
                   py::handle sketch, bool sketch_only) {
  const std::string file = path_from(path);
  const Mesh mesh = mesh_from_arrays(vertices, faces, "V", "F");
  WriteSettings settings;
  settings.draco = draco;
  const std::string sketch_bytes = sketch.is_none() ? std::string() : bytes_from(sketch);
  if (sketch_only && sketch.is_none()) raise_usage("sketch_only needs a sketch");
  if (!sketch.is_none()) {
    settings.sketch_embedding =
        sketch_only ? SketchEmbedding::kSketchOnly : SketchEmbedding::kWithMesh;
    settings.sketch = sketch_bytes;
  }
  const Status written = without_gil([&] { return write_mesh(mesh, file, settings); });
  if (!written.is_ok()) raise_status(written);
}

py::object embedded_sketch_py(py::handle data) {
  const std::string bytes = bytes_from(data);
  const std::optional<EmbeddedSketch> embedded =
      value_or_raise(without_gil([&] { return read_embedded_sketch(bytes, "data"); }));
  if (!embedded) return py::none();
  py::dict dict;
  dict["bytes"] = py::bytes(embedded->bytes);
  dict["original_genus"] = embedded->original_genus;
  dict["original_components"] = embedded->original_components;
  dict["sketch_only"] = embedded->sketch_only;
  return dict;
}

py::dict topology_py(py::handle vertices, py::handle faces) {
  const Mesh mesh = mesh_from_arrays(vertices, faces, "V", "F");
  return topology_dict(without_gil([&] { return topology(mesh); }));
}

py::dict reeb_graph_py(py::handle vertices, py::handle faces, int slices, py::handle direction,
                       py::handle levels, py::handle progress) {
  GraphSettings settings = graph_settings_from(slices, direction, levels);
  settings.on_stage = stage_callback(progress);
  const Mesh mesh = mesh_from_arrays(vertices, faces, "V", "F");
  return graph_dict(value_or_raise(without_gil([&] { return reeb_graph(mesh, settings); })));
}

py::dict write_graph_py(py::handle path, py::handle vertices, py::handle faces, int slices,
                        py::handle direction, py::handle levels, py::handle progress) {
  const std::string file = path_from(path);
  GraphSettings settings = graph_settings_from(slices, direction, levels);
  settings.on_stage = stage_callback(progress);
  const Mesh mesh = mesh_from_arrays(vertices, faces, "V", "F");
  return graph_dict(value_or_raise(without_gil([&] { return write_graph(file, mesh, settings); })));
}

py::bytes encode_py(py::handle vertices, py::handle faces, py::handle max_error, py::handle slices,
                    py::handle direction, py::handle levels, py::handle sections,
                    py::handle tolerance, int bits, double simplify, bool draco,
                    py::handle progress) {
  // As on the command line: asking for a fixed slicing turns the error bound off.
  const bool fixed =
      !slices.is_none() || !levels.is_none() || !sections.is_none() || !tolerance.is_none();
  if (fixed && !max_error.is_none()) {
    throw py::value_error(
        "max_error chooses the slicing: give it or slices/levels/sections/"
        "tolerance, not both");
  }
  EncodeSettings settings;
  const bool auto_direction =
      py::isinstance<py::str>(direction) && direction.cast<std::string>() == "auto";
  settings.graph = graph_settings_from(slices.is_none() ? 32 : slices.cast<int>(),
                                       auto_direction ? py::str("z") : direction, levels);
  settings.graph.on_stage = stage_callback(progress);
  settings.auto_direction = auto_direction;
  settings.max_error = fixed                 ? 0
                       : max_error.is_none() ? kDefaultMaxError
                                             : max_error.cast<double>();
  settings.sections.sections_per_arc = sections.is_none() ? 0 : sections.cast<int>();
  settings.sections.tolerance = tolerance.is_none() ? 0.0 : tolerance.cast<double>();
  settings.bits = bits;
  settings.simplify = simplify;
  settings.draco = draco;
  const Mesh mesh = mesh_from_arrays(vertices, faces, "V", "F");
  return py::bytes(value_or_raise(without_gil([&] { return encode(mesh, settings); })).bytes);
}

py::tuple decode_py(py::handle data, bool allow_topology_change, std::size_t max_bytes,
                    bool decimate, py::handle max_error, std::size_t triangles,
                    py::handle progress) {
  const std::string bytes = bytes_from(data);
  DecodeSettings settings;
  settings.allow_topology_change = allow_topology_change;
  settings.max_bytes = max_bytes;
  const int asked = int(decimate) + int(!max_error.is_none()) + int(triangles > 0);
  if (asked > 1) raise_usage("decimate, max_error and triangles exclude each other");
  settings.decimate = decimate;
  if (!max_error.is_none()) settings.max_error = max_error.cast<double>();
  settings.max_triangles = triangles;
  settings.on_stage = stage_callback(progress);
  const Decoded decoded =
      value_or_raise(without_gil([&] { return decode(bytes, "data", settings); }));
  return py::make_tuple(point_array(decoded.mesh.positions), triangle_array(decoded.mesh.triangles),
                        decode_report_dict(decoded));
}

py::dict inspect_py(py::handle data) {
  const std::string bytes = bytes_from(data);
  return sketch_info_dict(value_or_raise(without_gil([&] { return inspect(bytes, "data"); })));
}

py::tuple repair_mesh_py(py::handle vertices, py::handle faces) {
  const Mesh mesh = mesh_from_arrays(vertices, faces, "V", "F");
  RepairReport report;
  const Mesh repaired = value_or_raise(without_gil([&] { return repair_mesh(mesh, &report); }));
  return py::make_tuple(point_array(repaired.positions), triangle_array(repaired.triangles),
                        repair_report_dict(report));
}

py::dict compare_py(py::handle vertices_a, py::handle faces_a, py::handle vertices_b,
                    py::handle faces_b, std::int64_t samples, int slices, py::handle direction) {
  if (samples < 0) raise_usage("samples must not be negative");
  CompareSettings settings;
  settings.samples_per_mesh = static_cast<std::size_t>(samples);
  settings.slices = slices;
  settings.direction = direction_from(direction);
  const Mesh a = mesh_from_arrays(vertices_a, faces_a, "V1", "F1");
  const Mesh b = mesh_from_arrays(vertices_b, faces_b, "V2", "F2");
  return comparison_dict(value_or_raise(without_gil([&] { return compare(a, b, settings); })));
}

}  // namespace
}  // namespace ergc::python

PYBIND11_MODULE(ergc, module) {
  namespace py = pybind11;
  using namespace pybind11::literals;
  using namespace ergc::python;

  module.doc() =
      "Closed triangle meshes to topologically exact shape sketches and back.\n\n"
      "Meshes are numpy arrays: V, float64 of shape (N, 3), and F, integers of shape (M, 3)\n"
      "indexing V. Failures raise ergc.Error subclasses whose exit_code is the exit code of\n"
      "the ergc command line tool for the same failure.";
  module.attr("__version__") = ergc::version();
  // Each docstring starts with the signature in Python's terms; pybind11's
  // own would show every array argument as `handle`.
  py::options options;
  options.disable_function_signatures();
  add_error_classes(module);

  module.def("read_mesh", &read_mesh_py, "path"_a,
             "read_mesh(path) -> (V, F)\n\n"
             "Reads an OBJ, OFF, PLY, STL, glTF or GLB file (optionally .gz), chosen by\n"
             "extension. Polygons are triangulated; STL and glTF vertices are welded.\n"
             "Raises UnreadableInput for a missing, unreadable or malformed file.");
  module.def("write_mesh", &write_mesh_py, "path"_a, "V"_a, "F"_a, py::kw_only(), "draco"_a = false,
             "sketch"_a = py::none(), "sketch_only"_a = false,
             "write_mesh(path, V, F, *, draco=False, sketch=None, sketch_only=False)\n\n"
             "Writes .obj, .off, .ply (lossless), .stl or .glb/.gltf (floats) by extension,\n"
             "atomically. draco: a .glb with KHR_draco_mesh_compression. sketch: .erg bytes\n"
             "the .glb also carries (ERGC_sketch, as `ergc decode --embed-sketch`), or alone\n"
             "with sketch_only (as `--sketch-only`; V and F are then not written).\n"
             "Raises UsageError for an unknown extension or an unwritable path, or a sketch\n"
             "for another format; UnreadableInput for a sketch that is not a valid .erg.");
  module.def("embedded_sketch", &embedded_sketch_py, "data"_a,
             "embedded_sketch(data) -> dict or None\n\n"
             "The sketch a glTF/GLB (bytes) carries in its ERGC_sketch extension: bytes (the\n"
             ".erg, which decode and inspect take), original_genus, original_components and\n"
             "sketch_only; None without the extension. decode(data) also accepts such a GLB.\n"
             "Raises UnreadableInput for a corrupt file or sketch.");
  module.def("topology", &topology_py, "V"_a, "F"_a,
             "topology(V, F) -> dict\n\n"
             "The keys of `ergc info --json`: vertices faces edges components boundary_edges\n"
             "nonmanifold_edges closed manifold orientable euler genus genus_per_component and\n"
             "more. Any mesh is accepted; an undefined genus is None.");
  module.def("reeb_graph", &reeb_graph_py, "V"_a, "F"_a, py::kw_only(), "slices"_a = 32,
             "direction"_a = "z", "levels"_a = py::none(), "progress"_a = py::none(),
             "reeb_graph(V, F, *, slices=32, direction='z', levels=None, progress=None) -> dict\n\n"
             "The extended Reeb graph under the height dot(p, direction): direction is 'x',\n"
             "'y', 'z' or (x, y, z); levels, when given, are explicit heights instead of\n"
             "`slices` uniform ones. Returns stats (levels refinements loops euler genus\n"
             "morse_ok, node counts...), levels (heights), nodes (type 'min' 'max' 'saddle'\n"
             "'degenerate' 'handle_like' 'macro', representative point, contours), arcs\n"
             "(lower, upper node; contours lowest first) and contours (level, height, arc,\n"
             "points: float64 N x 3). progress, when given, is called with the name of each\n"
             "step as it starts; what it raises ends the call. Raises TopologyError unless\n"
             "the mesh is a closed orientable manifold.");
  module.def("write_graph", &write_graph_py, "path"_a, "V"_a, "F"_a, py::kw_only(), "slices"_a = 32,
             "direction"_a = "z", "levels"_a = py::none(), "progress"_a = py::none(),
             "write_graph(path, V, F, *, slices=32, direction='z', levels=None, progress=None)\n"
             "    -> dict\n\n"
             "Builds the graph as reeb_graph does and writes it by extension, atomically:\n"
             ".json (nodes, arcs, contours, stats), .dot (Graphviz) or .glb (the retiled\n"
             "surface coloured by region, contours and graph), as `ergc graph -o` does.\n"
             "Returns the graph as reeb_graph does. Raises UsageError for an unknown\n"
             "extension or an unwritable path.");
  module.def("encode", &encode_py, "V"_a, "F"_a, py::kw_only(), "max_error"_a = py::none(),
             "slices"_a = py::none(), "direction"_a = "z", "levels"_a = py::none(),
             "sections"_a = py::none(), "tolerance"_a = py::none(), "bits"_a = 12,
             "simplify"_a = -1.0, "draco"_a = false, "progress"_a = py::none(),
             "encode(V, F, *, max_error=None, slices=None, direction='z', levels=None,\n"
             "       sections=None, tolerance=None, bits=12, simplify=-1.0, draco=False,\n"
             "       progress=None) -> bytes\n\n"
             "The .erg shape sketch of a closed orientable manifold mesh, as `ergc encode`\n"
             "makes it: by default error-bounded (max_error=0.02 of the bounding-box\n"
             "diagonal: the slicing and sections are chosen until the decoded surface is\n"
             "within it); slices, levels, sections or tolerance ask for the paper's fixed\n"
             "slicing instead. direction='auto' tries z and the principal axes. sections:\n"
             "intermediate contours kept per arc; tolerance > 0 (relative to the bounding-box\n"
             "diagonal) chooses them by shape change instead; bits: quantization, 4..24;\n"
             "simplify: contour simplification relative to the diagonal (< 0: half the level\n"
             "spacing, 0: none); draco: the point stream through Draco; progress: as in\n"
             "reeb_graph. The same mesh and settings always give the same bytes. Raises "
             "TopologyError for a mesh that is\n"
             "not a closed orientable manifold, UsageError for settings out of range.");
  module.def("decode", &decode_py, "data"_a, py::kw_only(), "allow_topology_change"_a = false,
             "max_bytes"_a = 0, "decimate"_a = false, "max_error"_a = py::none(), "triangles"_a = 0,
             "progress"_a = py::none(),
             "decode(data, *, allow_topology_change=False, max_bytes=0, decimate=False,\n"
             "       max_error=None, triangles=0, progress=None) -> (V, F, report)\n\n"
             "Rebuilds a closed surface from .erg bytes. report holds the keys of\n"
             "`ergc decode --json`: vertices faces closed manifold euler genus components\n"
             "original_genus original_components topology_ok chunks chunks_used bytes_used...\n"
             "max_bytes > 0 decodes the longest prefix of whole chunks of a progressive\n"
             "sketch within the first max_bytes bytes (UsageError below the first chunk).\n"
             "Decimation, as `ergc decode` has it (off unless asked): decimate=True within\n"
             "half the sketch's error, max_error=E within E of the decoded surface\n"
             "(relative to the diagonal), triangles=N at most N triangles; one of them.\n"
             "Raises UnreadableInput for corrupt bytes and TopologyError when the surface\n"
             "does not keep the original's genus per component (unless\n"
             "allow_topology_change: then topology_ok says it). progress: as in reeb_graph.");
  module.def("inspect", &inspect_py, "data"_a,
             "inspect(data) -> dict\n\n"
             "What .erg bytes hold, without rebuilding a surface: the keys of\n"
             "`ergc info FILE.erg --json` (version bytes bits draco sections original\n"
             "direction levels nodes arcs loops contours points genus euler components).\n"
             "The bytes are checked as decode checks them: raises UnreadableInput for\n"
             "corrupt bytes or an inconsistent sketch.");
  module.def("repair_mesh", &repair_mesh_py, "V"_a, "F"_a,
             "repair_mesh(V, F) -> (V, F, report)\n\n"
             "Welds duplicate vertices, drops degenerate and duplicate faces, orients\n"
             "consistently, splits non-manifold vertices and fills holes, as `ergc repair`\n"
             "does. report holds its counts (the keys of `ergc repair --json`: welded_vertices\n"
             "holes_filled hole_faces_added...) and a one-line summary. Raises TopologyError\n"
             "for what cannot be repaired into a surface (a Moebius band, a triangle soup).");
  module.def("compare", &compare_py, "V1"_a, "F1"_a, "V2"_a, "F2"_a, py::kw_only(),
             "samples"_a = 100000, "slices"_a = 32, "direction"_a = "z",
             "compare(V1, F1, V2, F2, *, samples=100000, slices=32, direction='z') -> dict\n\n"
             "Mesh 1 against mesh 2: hausdorff, hausdorff_rel, mean, mean_rel (relative to\n"
             "mesh 1's bounding-box diagonal), diagonal, self_intersects (of mesh 2; None when\n"
             "it is not a polygon mesh), same_topology, both topologies (a, b) and graph\n"
             "summaries at mesh 1's levels (graph_a, graph_b). Distances are sampled with a\n"
             "fixed seed: reproducible.");
}
