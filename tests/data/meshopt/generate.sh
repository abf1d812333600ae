#!/usr/bin/env bash
# Regenerates the gltfpack outputs in this folder from eight.off (CGAL's
# data/meshes/eight.off, CC0; 315 vertices, 634 triangles, genus 2) with the
# gltfpack pinned in tests/package-lock.json, and the meshopt fuzz seed from
# tests/data/seeds/tetrahedron.off. The tests (tests/meshopt_buffers_test.cpp)
# check these files against eight.off, so regenerate both together.
#   tests/data/meshopt/generate.sh BUILD_DIR
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
root="$(cd "$here/../../.." && pwd)"
ergc="${1:?usage: generate.sh BUILD_DIR}/bin/ergc"
gltfpack="$root/tests/node_modules/.bin/gltfpack"
[[ -x "$gltfpack" ]] || { echo "generate.sh: run npm ci in tests/ first" >&2; exit 1; }
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
# gltfpack reads glTF or OBJ: ergc writes the mesh as a float GLB first.
"$ergc" repair "$here/eight.off" -o "$work/eight.glb" >/dev/null
pack() {  # OUTPUT OPTIONS...
  local out="$1"
  shift
  "$gltfpack" -i "$work/eight.glb" -o "$here/$out" "$@" >/dev/null
}
pack eight_c.glb -c                # EXT_meshopt_compression + KHR_mesh_quantization (14-bit)
pack eight_cc.glb -cc              # the same, higher compression
pack eight_c_noq.glb -c -noq       # float positions, compressed
pack eight_cc_noq.glb -cc -noq
pack eight_cc_vpn.glb -cc -vpn     # normalized integer positions
pack eight_cc_vpf.glb -cc -vpf     # float positions through the EXPONENTIAL filter
pack eight_q.glb                   # KHR_mesh_quantization alone, no compression
pack eight_c.gltf -c               # .gltf + eight_c.bin, fallback buffer without a uri
pack eight_cc_si0.1.glb -cc -si 0.1  # simplified to a tenth
pack eight_cc_si0.2_sa.glb -cc -si 0.2 -sa  # aggressively: open, the genus lost
pack eight_cz.glb -cz              # KHR_meshopt_compression, vertex codec version 1
"$ergc" repair "$root/tests/data/seeds/tetrahedron.off" -o "$work/tetrahedron.glb" >/dev/null
"$gltfpack" -i "$work/tetrahedron.glb" -o "$root/tests/data/seeds/tetrahedron_meshopt.glb" -cc \
  >/dev/null
