// ERG extraction throughput: prepare (edges, topology check, orientation) plus
// build_erg, file parsing excluded. Prints a Markdown table row per mesh and
// slice count: best of R runs, in ms and million input triangles per second.
//
//   ergc_erg_bench [--repeat R] [--slices 32,128] MESH...
// A component bench: it times erg/ stages the public API does not separate,
// so it calls the module directly (the product benches use include/ergc only).
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

#include "erg/reeb_graph.h"
#include "ergc/mesh_io.h"

namespace {

double now_seconds() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

}  // namespace

int main(int argc, char** argv) {
  int repeat = 5;
  std::vector<int> slice_counts{32, 128};
  std::vector<std::string> files;
  for (int i = 1; i < argc; ++i) {
    if (!std::strcmp(argv[i], "--repeat") && i + 1 < argc) {
      repeat = std::max(1, std::atoi(argv[++i]));
    } else if (!std::strcmp(argv[i], "--slices") && i + 1 < argc) {
      slice_counts.clear();
      for (char* s = std::strtok(argv[++i], ","); s; s = std::strtok(nullptr, ","))
        slice_counts.push_back(std::atoi(s));
    } else {
      files.emplace_back(argv[i]);
    }
  }
  std::printf(
      "| mesh | triangles | slices | nodes | arcs | loops | prepare ms | ERG ms | total ms | "
      "Mtri/s |\n");
  std::printf("|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n");
  for (const std::string& file : files) {
    auto mesh = ergc::read_mesh(file);
    if (!mesh) {
      std::fprintf(stderr, "%s\n", mesh.status().message().c_str());
      return 3;
    }
    const std::size_t triangles = mesh->triangles.size();
    for (int slices : slice_counts) {
      double best_prepare = 1e300, best_build = 1e300;
      ergc::ReebGraph graph;
      for (int r = 0; r < repeat; ++r) {
        const double t0 = now_seconds();
        auto prepared = ergc::erg::prepare_mesh(*mesh);
        const double t1 = now_seconds();
        ergc::GraphSettings options;
        options.slices = slices;
        auto built = ergc::erg::build_erg(*prepared, options);
        const double t2 = now_seconds();
        if (!built) {
          std::fprintf(stderr, "%s: %s\n", file.c_str(), built.status().message().c_str());
          return 1;
        }
        graph = std::move(*built);
        best_prepare = std::min(best_prepare, t1 - t0);
        best_build = std::min(best_build, t2 - t1);
      }
      const double total = best_prepare + best_build;
      const std::string name = file.substr(file.find_last_of('/') + 1);
      std::printf("| %s | %zu | %d | %zu | %zu | %ld | %.1f | %.1f | %.1f | %.2f |\n", name.c_str(),
                  triangles, slices, graph.nodes.size(), graph.arcs.size(), graph.loops(),
                  best_prepare * 1e3, best_build * 1e3, total * 1e3, triangles / total * 1e-6);
    }
  }
  return 0;
}
