#!/usr/bin/env bash
# ctest: decodes sketches to GLB (plain and Draco) and glTF and runs the Khronos
# glTF validator on them, expecting 0 errors. Skips (exit 77) without node or
# without the validator package (scripts/install-deps.sh runs `npm ci` in tests/).
set -euo pipefail
ergc=$1
source_dir=$2
tests_dir="$source_dir/tests"
if ! command -v node >/dev/null 2>&1; then
  echo "SKIP: node is not installed, the glTF validator cannot run"
  exit 77
fi
if [[ ! -d "$tests_dir/node_modules/gltf-validator" ]]; then
  echo "SKIP: gltf-validator is not installed (run scripts/install-deps.sh or 'npm ci' in tests/)"
  exit 77
fi
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
for sample in "$source_dir/samples/fertility.off" "$source_dir/../shared/meshes/good/torus.STL"; do
  [[ -f "$sample" ]] || continue
  name=$(basename "${sample%%.*}")
  "$ergc" encode "$sample" -o "$work/$name.erg" --slices 32 --sections 4 >/dev/null
  "$ergc" decode "$work/$name.erg" -o "$work/$name.glb" >/dev/null
  "$ergc" decode "$work/$name.erg" -o "$work/$name.draco.glb" --draco >/dev/null
  "$ergc" decode "$work/$name.erg" -o "$work/$name.gltf" >/dev/null
  "$ergc" graph "$sample" -o "$work/$name.graph.glb" >/dev/null
done
node "$tests_dir/gltf_validate.js" "$work"/*.glb "$work"/*.gltf
