// Where the default (error-bounded) encode spends its time: for each mesh,
// the whole encode through the public API, then the loop's parts timed one
// by one on the sketch it chose: one decode, one measurement by the loop's
// meter, the graph at the chosen slicing, the container round trip, and one
// exact measurement (ergc::compare's, the original's side built once, as the
// encoder does). The encode makes `trials` decodes and measurements, one
// graph per slice count it climbs through, and an exact measurement per
// slicing that reaches the target and per prefix of the file's chunks (at
// least `chunks` of them in all), so the table says what bounds it. Prints
// one Markdown row per mesh.
//
//   ergc_encode_breakdown MESH...      (run under `taskset -c 0` for one core)
//
// A component bench: it times stages the public API does not separate, so
// it calls the modules directly (the product benches use include/ergc only).
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <string>
#include <vector>

#include "compare/mesh_distance.h"
#include "container/chunks.h"
#include "container/container.h"
#include "decoder/reconstruction.h"
#include "erg/prepared_mesh.h"
#include "erg/reeb_graph.h"
#include "ergc/encode.h"
#include "ergc/mesh_io.h"

namespace {

double now_seconds() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

// Best of three runs of `work`, in milliseconds.
template <class Work>
double best_ms(Work work) {
  double best = 1e300;
  for (int r = 0; r < 3; ++r) {
    const double t0 = now_seconds();
    work();
    best = std::min(best, now_seconds() - t0);
  }
  return 1000 * best;
}

}  // namespace

int main(int argc, char** argv) {
  std::printf(
      "| mesh | triangles | encode s | trials | slices | sketch B | decode ms | meter ms | "
      "graph ms | container ms | exact ms | chunks | trials x (decode + meter) s | "
      "chunks x exact s |\n");
  std::printf("|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n");
  for (int i = 1; i < argc; ++i) {
    const std::string file = argv[i];
    auto mesh = ergc::read_mesh(file);
    if (!mesh) {
      std::fprintf(stderr, "%s\n", mesh.status().message().c_str());
      return 3;
    }
    const double t0 = now_seconds();
    auto encoded = ergc::encode(*mesh);
    const double encode_s = now_seconds() - t0;
    if (!encoded) {
      std::fprintf(stderr, "%s: %s\n", file.c_str(), encoded.status().message().c_str());
      return 1;
    }
    const ergc::EncodeReport& report = encoded->report;
    auto sketch = ergc::container::decode_sketch(encoded->bytes, file);
    if (!sketch) return 1;
    ergc::Mesh decoded;
    const double decode_ms = best_ms([&] { decoded = *ergc::decoder::decode_surface(*sketch); });
    auto meter = ergc::mesh_compare::ReferenceMeter::build(*mesh, 10000, 10000);
    if (!meter) return 1;
    const double threshold = 0.9 * report.max_error * mesh->bounding_box().diagonal();
    const double meter_ms = best_ms([&] { (void)meter->measure(decoded, threshold); });
    auto prepared = ergc::erg::prepare_mesh(*mesh);
    if (!prepared) return 1;
    ergc::GraphSettings graph_settings;
    graph_settings.slices = report.slices;
    const double graph_ms = best_ms([&] { (void)ergc::erg::build_erg(*prepared, graph_settings); });
    const double container_ms = best_ms([&] {
      auto bytes = ergc::container::encode_sketch(*sketch, false);
      (void)ergc::container::decode_sketch(*bytes, file);
    });
    auto exact = ergc::mesh_compare::ReferenceDistance::build(*mesh, 100000);
    if (!exact) return 1;
    const double exact_ms = best_ms([&] { (void)exact->measure(decoded); });
    const std::size_t chunks = ergc::container::chunk_count(*sketch);
    const std::string name = file.substr(file.find_last_of('/') + 1);
    std::printf(
        "| %s | %zu | %.2f | %zu | %d | %zu | %.0f | %.0f | %.0f | %.1f | %.0f | %zu | %.2f | %.2f "
        "|\n",
        name.c_str(), mesh->triangles.size(), encode_s, report.trials, report.slices,
        encoded->bytes.size(), decode_ms, meter_ms, graph_ms, container_ms, exact_ms, chunks,
        static_cast<double>(report.trials) * (decode_ms + meter_ms) / 1000,
        static_cast<double>(chunks) * exact_ms / 1000);
    std::fflush(stdout);
  }
  return 0;
}
