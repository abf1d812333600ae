// Decode fidelity through the whole product path: for each mesh, encode at
// default settings (12 bits, simplification to half a level spacing) into
// .erg bytes, read them back, decode, and measure the decoded surface against
// the original: sketch bytes, symmetric Hausdorff distance relative to the
// bounding-box diagonal, and whether the decoded surface self-intersects
// (CGAL), at 32 and 128 slices, without intermediate sections and with a
// section at every level (--sections 1000). Prints one Markdown table row per
// mesh; "orig SI" says whether the original itself self-intersects (a decoded
// surface cannot be expected to avoid what the original does), and a
// self-intersecting cell says how far its crossings are from the original's:
// the largest distance from a crossing triangle's centroid to the nearest
// centroid of a crossing triangle of the original, relative to the
// diagonal ("new" when the original crosses nowhere). Used by
// bench/decode_fidelity.sh for the README table. With --exact the sketch is
// the graph's contours as they are (encoder::build_sketch: no simplification,
// no quantization, no container), which measures the decoder alone.
//
//   ergc_decode_fidelity [--exact] [--samples N] MESH...
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include "compare/mesh_distance.h"
#include "decoder/patch_crossing.h"
#include "decoder/reconstruction.h"
#include "encoder/sketch_encoder.h"
#include "erg/reeb_graph.h"
#include "formats/erg_codec.h"
#include "formats/mesh_io.h"

namespace {

struct Cell {
  std::size_t bytes = 0;
  double hausdorff_rel = 0;
  bool self_intersects = false;
  //! The farthest of its crossing triangles from the original's (centroids,
  //! relative to the diagonal); infinite when the original has none.
  double crossing_distance_rel = 0;
  double decode_seconds = 0;
  bool ok = false;
};

std::vector<ergc::Vec3> crossing_centroids(const ergc::Mesh& mesh) {
  std::vector<ergc::Vec3> centroids;
  const std::vector<bool> all(mesh.triangles.size(), true);
  for (const std::size_t t :
       ergc::decoder::crossing_triangles(mesh.positions, mesh.triangles, all)) {
    const ergc::Triangle& tri = mesh.triangles[t];
    centroids.push_back((mesh.positions[tri[0]] + mesh.positions[tri[1]] + mesh.positions[tri[2]]) *
                        (1.0 / 3));
  }
  return centroids;
}

// The largest distance from a point of `from` to the nearest of `to`
// (infinite when `to` is empty and `from` is not).
double farthest_from(const std::vector<ergc::Vec3>& from, const std::vector<ergc::Vec3>& to) {
  double farthest = 0;
  for (const ergc::Vec3& p : from) {
    double nearest = HUGE_VAL;
    for (const ergc::Vec3& q : to) nearest = std::min(nearest, norm(p - q));
    farthest = std::max(farthest, nearest);
  }
  return farthest;
}

Cell measure(const ergc::Mesh& mesh, const ergc::erg::PreparedMesh& prepared,
             const std::vector<ergc::Vec3>& original_crossings, int slices, int sections,
             std::size_t samples, bool exact) {
  using namespace ergc;
  Cell cell;
  erg::ErgOptions erg_options;
  erg_options.slices = slices;
  auto graph = erg::build_erg(prepared, erg_options);
  if (!graph) return cell;
  encoder::EncodeOptions options;
  options.sections.sections_per_arc = sections;
  const Sketch sketch = exact ? encoder::build_sketch(*graph, prepared.topology, options.sections)
                              : encoder::encode_graph(*graph, prepared.topology, options);
  auto bytes = formats::encode_sketch(sketch, {});
  if (!bytes) return cell;
  auto stored = exact ? Expected<Sketch>(sketch) : formats::decode_sketch(*bytes, "bench.erg");
  if (!stored) return cell;
  const auto start = std::chrono::steady_clock::now();
  auto decoded = decoder::decode_surface(*stored);
  cell.decode_seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (!decoded) return cell;
  const auto distance = compare::mesh_distance(mesh, *decoded, samples);
  if (!distance) return cell;
  cell.bytes = bytes->size();
  cell.hausdorff_rel = distance->hausdorff / prepared.topology.bounding_box.diagonal();
  cell.self_intersects = compare::self_intersects(*decoded).value_or(true);
  if (cell.self_intersects) {
    cell.crossing_distance_rel = farthest_from(crossing_centroids(*decoded), original_crossings) /
                                 prepared.topology.bounding_box.diagonal();
  }
  cell.ok = true;
  return cell;
}

}  // namespace

int main(int argc, char** argv) {
  using namespace ergc;
  std::size_t samples = 20000;
  bool exact = false;
  std::vector<std::string> files;
  for (int i = 1; i < argc; ++i) {
    if (!std::strcmp(argv[i], "--exact")) {
      exact = true;
    } else if (!std::strcmp(argv[i], "--samples") && i + 1 < argc) {
      samples = static_cast<std::size_t>(std::atol(argv[++i]));
    } else {
      files.emplace_back(argv[i]);
    }
  }
  std::printf(
      "| mesh | triangles | orig SI | 32: B, H | 32+sections: B, H | 128: B, H | 128+sections: "
      "B, H | decode s (128+s) |\n");
  std::printf("|---|---:|---|---|---|---|---|---:|\n");
  int failures = 0;
  for (const std::string& file : files) {
    auto mesh = formats::read_mesh(file);
    if (!mesh) {
      std::fprintf(stderr, "%s\n", mesh.status().message().c_str());
      ++failures;
      continue;
    }
    auto prepared = erg::prepare_mesh(*mesh);
    if (!prepared) continue;  // not closed: not in the table
    const std::size_t slash = file.rfind('/', file.rfind('/') - 1);
    const std::string name = slash == std::string::npos ? file : file.substr(slash + 1);
    const bool original_si = compare::self_intersects(*mesh).value_or(false);
    const std::vector<Vec3> original_crossings =
        original_si ? crossing_centroids(*mesh) : std::vector<Vec3>{};
    std::printf("| %s | %zu | %s |", name.c_str(), mesh->triangles.size(),
                original_si ? "yes" : "no");
    double seconds = 0;
    for (int slices : {32, 128}) {
      for (int sections : {0, 1000}) {
        const Cell cell =
            measure(*mesh, *prepared, original_crossings, slices, sections, samples, exact);
        if (!cell.ok) {
          std::printf(" FAIL |");
          ++failures;
          continue;
        }
        std::printf(" %zu, %.2f%%", cell.bytes, 100 * cell.hausdorff_rel);
        if (cell.self_intersects && std::isinf(cell.crossing_distance_rel)) {
          std::printf(" SI (new)");
        } else if (cell.self_intersects) {
          std::printf(" SI (%.1f%%)", 100 * cell.crossing_distance_rel);
        }
        std::printf(" |");
        seconds = cell.decode_seconds;
      }
    }
    std::printf(" %.3f |\n", seconds);
    std::fflush(stdout);
  }
  return failures == 0 ? 0 : 1;
}
