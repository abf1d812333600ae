// Encodes a mesh, decodes the sketch and prints what a caller checks: the
// original's genus, the decoded genus, and whether the check passed.
//   consumer MESH  ->  "genus 4 -> 4 ok 1234 bytes"
#include <cstdio>

#include "ergc/ergc.h"

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: consumer MESH\n");
    return 2;
  }
  auto mesh = ergc::read_mesh(argv[1]);
  if (!mesh) {
    std::fprintf(stderr, "%s\n", mesh.status().message().c_str());
    return static_cast<int>(mesh.status().code());
  }
  // What a reader guarantees, as a caller with arrays of its own checks it.
  if (const ergc::Status valid = ergc::check_mesh(*mesh); !valid.is_ok()) {
    std::fprintf(stderr, "%s\n", valid.message().c_str());
    return static_cast<int>(valid.code());
  }
  const ergc::TopologyReport original = ergc::topology(*mesh);
  auto encoded = ergc::encode(*mesh);
  if (!encoded) {
    std::fprintf(stderr, "%s\n", encoded.status().message().c_str());
    return static_cast<int>(encoded.status().code());
  }
  auto decoded = ergc::decode(encoded->bytes, "memory.erg");
  if (!decoded) {
    std::fprintf(stderr, "%s\n", decoded.status().message().c_str());
    return static_cast<int>(decoded.status().code());
  }
  std::printf("genus %ld -> %ld %s %zu bytes (ergc %s)\n", original.genus.value_or(-1),
              decoded->topology.genus.value_or(-1), decoded->topology_ok ? "ok" : "CHANGED",
              encoded->bytes.size(), ergc::version());
  return decoded->topology_ok ? 0 : 4;
}
