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
// the largest distance from a point where two of its triangles cross
// (decoder::crossing_points) to the nearest point where the original
// crosses itself or two of its components come within 0.1 % of the
// diagonal of each other (decoder::contact_points), relative to the
// diagonal ("new" when the original does neither). Used by
// bench/decode_fidelity.sh for the README table. With --exact the sketch is
// the graph's contours as they are (encoder::build_sketch: no simplification,
// no quantization, no container), which measures the decoder alone.
//
//   ergc_decode_fidelity [--exact] [--samples N] MESH...
#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "compare/mesh_distance.h"
#include "decoder/patch_crossing.h"
#include "decoder/reconstruction.h"
#include "encoder/sketch_builder.h"
#include "erg/reeb_graph.h"
#include "ergc/compare.h"
#include "ergc/decode.h"
#include "ergc/encode.h"
#include "ergc/mesh_io.h"

namespace {

struct Cell {
  std::size_t bytes = 0;
  double hausdorff_rel = 0;
  bool self_intersects = false;
  //! The farthest of its crossing points from where the original crosses
  //! or nearly touches itself (relative to the diagonal); infinite when the
  //! original does neither.
  double crossing_distance_rel = 0;
  double decode_seconds = 0;
  bool ok = false;
};

// Points closer than this, relative to the diagonal, are one: they only
// bound the measure below, which is printed to a tenth of a percent.
constexpr double kMergeRel = 5e-4;
// Parts of the original closer than this, relative to the diagonal, nearly
// touch: a tenth of a percent is under a slice spacing at 128 slices on
// every corpus mesh, so the bands between two levels cannot keep them apart.
constexpr double kContactRel = 1e-3;

// Where the original crosses itself or two of its components nearly touch,
// one point per cell of a grid kMergeRel of the diagonal wide.
std::vector<ergc::Vec3> where_original_crosses_or_touches(const ergc::Mesh& mesh, double diagonal) {
  using namespace ergc;
  const std::vector<Vec3> points =
      decoder::crossing_or_contact_points(mesh, kContactRel * diagonal);
  const double cell = kMergeRel * diagonal;
  std::set<std::array<long long, 3>> seen;
  std::vector<Vec3> merged;
  for (const Vec3& p : points) {
    const std::array<long long, 3> key{std::llround(p.x / cell), std::llround(p.y / cell),
                                       std::llround(p.z / cell)};
    if (seen.insert(key).second) merged.push_back(p);
  }
  return merged;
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

// The sketch of `mesh` at `slices` and `sections` and its decode: through the
// public API (encode, decode) as a user gets it, or with `exact` the graph's
// contours as they are, straight into the decoder.
struct Decode {
  std::size_t bytes = 0;
  double seconds = 0;
  ergc::Mesh surface;
};

std::optional<Decode> encode_and_decode(const ergc::Mesh& mesh,
                                        const ergc::erg::PreparedMesh& prepared, int slices,
                                        int sections, bool exact) {
  using namespace ergc;
  EncodeSettings settings;
  settings.graph.slices = slices;
  settings.sections.sections_per_arc = sections;
  Decode out;
  using Clock = std::chrono::steady_clock;
  Clock::time_point start;
  if (exact) {
    auto graph = erg::build_erg(prepared, settings.graph);
    if (!graph) return std::nullopt;
    const Sketch sketch = encoder::build_sketch(*graph, prepared.topology, settings.sections);
    start = Clock::now();
    auto decoded = decoder::decode_surface(sketch);
    if (!decoded) return std::nullopt;
    out.surface = std::move(*decoded);
  } else {
    auto encoded = encode(mesh, settings);
    if (!encoded) return std::nullopt;
    out.bytes = encoded->bytes.size();
    start = Clock::now();
    auto decoded = decode(encoded->bytes, "bench.erg");
    if (!decoded) return std::nullopt;
    out.surface = std::move(decoded->mesh);
  }
  out.seconds = std::chrono::duration<double>(Clock::now() - start).count();
  return out;
}

Cell measure(const ergc::Mesh& mesh, const ergc::erg::PreparedMesh& prepared,
             const std::vector<ergc::Vec3>& original_crossings, int slices, int sections,
             std::size_t samples, bool exact) {
  using namespace ergc;
  Cell cell;
  const std::optional<Decode> decoded = encode_and_decode(mesh, prepared, slices, sections, exact);
  if (!decoded) return cell;
  cell.decode_seconds = decoded->seconds;
  CompareSettings compare_settings;
  compare_settings.samples_per_mesh = samples;
  const auto compared = compare(mesh, decoded->surface, compare_settings);
  if (!compared) return cell;
  cell.bytes = decoded->bytes;
  cell.hausdorff_rel = compared->hausdorff_rel();
  cell.self_intersects = compared->b_self_intersects.value_or(true);
  if (cell.self_intersects) {
    cell.crossing_distance_rel =
        farthest_from(decoder::crossing_points(decoded->surface.positions,
                                               decoded->surface.triangles),
                      original_crossings) /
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
    auto mesh = ergc::read_mesh(file);
    if (!mesh) {
      std::fprintf(stderr, "%s\n", mesh.status().message().c_str());
      ++failures;
      continue;
    }
    auto prepared = erg::prepare_mesh(*mesh);
    if (!prepared) continue;  // not closed: not in the table
    const std::size_t slash = file.rfind('/', file.rfind('/') - 1);
    const std::string name = slash == std::string::npos ? file : file.substr(slash + 1);
    const bool original_si = mesh_compare::self_intersects(*mesh).value_or(false);
    const std::vector<Vec3> original_crossings =
        where_original_crosses_or_touches(*mesh, prepared->topology.bounding_box.diagonal());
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
