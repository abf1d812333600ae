#!/usr/bin/env bash
# ctest: decodes sketches to every GLB variant (meshopt, quantized, float,
# Draco, each with and without normals, each also with the sketch embedded
# (ERGC_sketch), and the sketch-only GLB) and glTF and runs the Khronos glTF
# validator on them, expecting 0 errors (meshopt files also with their
# buffers decoded, tests/meshopt_unpack.mjs); ergc reads each GLB back with the
# triangle count decode reported. Skips (exit 77) without node or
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
  name=$(basename "$sample")
  name=${name%%.*}  # the file name up to its first dot (the path has "..")
  "$ergc" encode "$sample" -o "$work/$name.erg" --slices 32 --sections 4 >/dev/null
  faces=$("$ergc" decode "$work/$name.erg" -o "$work/$name.glb" --json |
    node -e 'let s="";process.stdin.on("data",d=>s+=d).on("end",()=>console.log(JSON.parse(s).faces))')
  declare -A variants=(
    [meshopt]="--compress meshopt"
    [meshopt_flat]="--compress meshopt --no-normals"
    [quantized]="--compress none"
    [quantized_flat]="--compress none --no-normals"
    [float]="--compress none --position-bits 0"
    [plain]="--compress none --position-bits 0 --no-normals"
    [meshopt_float]="--compress meshopt --position-bits 0"
    [draco]="--draco"
    [draco_flat]="--compress draco --no-normals"
    [draco16]="--compress draco --position-bits 16"
    [embed_meshopt]="--embed-sketch --compress meshopt"
    [embed_meshopt_flat]="--embed-sketch --compress meshopt --no-normals"
    [embed_none]="--embed-sketch --compress none"
    [embed_none_flat]="--embed-sketch --compress none --no-normals"
    [embed_plain]="--embed-sketch --compress none --position-bits 0 --no-normals"
    [embed_draco]="--embed-sketch --compress draco"
    [embed_draco_flat]="--embed-sketch --compress draco --no-normals"
  )
  for variant in "${!variants[@]}"; do
    # The writers are under test here, not decimation: the variants are of
    # the undecimated surface, which decodes in a fraction of the time.
    # shellcheck disable=SC2086
    "$ergc" decode "$work/$name.erg" -o "$work/$name.$variant.glb" --max-error 0 \
      ${variants[$variant]} >/dev/null
  done
  # The sketch alone (ERGC_sketch required, no mesh): ergc reports the
  # sketch it carries, of the .erg's size.
  "$ergc" decode "$work/$name.erg" -o "$work/$name.sketch_only.glb" --sketch-only >/dev/null
  carried=$("$ergc" info "$work/$name.sketch_only.glb" --json |
    node -e 'let s="";process.stdin.on("data",d=>s+=d).on("end",()=>console.log(JSON.parse(s).sketch.bytes))')
  if [[ $carried != "$(stat -c %s "$work/$name.erg")" ]]; then
    echo "FAIL: $name.sketch_only.glb carries $carried bytes, the .erg has $(stat -c %s "$work/$name.erg")"
    exit 1
  fi
  full_faces=$("$ergc" decode "$work/$name.erg" -o "$work/$name.full.glb" --max-error 0 --json |
    node -e 'let s="";process.stdin.on("data",d=>s+=d).on("end",()=>console.log(JSON.parse(s).faces))')
  for glb in "$work/$name".*glb; do
    [[ $glb == *.graph.glb || $glb == *.sketch_only.glb ]] && continue
    expected=$full_faces
    [[ $glb == "$work/$name.glb" ]] && expected=$faces
    read_back=$("$ergc" info "$glb" --json |
      node -e 'let s="";process.stdin.on("data",d=>s+=d).on("end",()=>console.log(JSON.parse(s).faces))')
    if [[ $read_back != "$expected" ]]; then
      echo "FAIL: $glb reads back with $read_back triangles, decode wrote $expected"
      exit 1
    fi
  done
  "$ergc" decode "$work/$name.erg" -o "$work/$name.gltf" >/dev/null
  "$ergc" graph "$sample" -o "$work/$name.graph.glb" >/dev/null
done
node "$tests_dir/gltf_validate.js" "$work"/*.glb "$work"/*.gltf | tee "$work/report.txt"
# Every meshopt file was validated a second time with its buffers decoded.
meshopt_files=$(grep -l EXT_meshopt_compression "$work"/*.glb | wc -l)
decoded=$(grep -c '(meshopt decoded): 0 errors' "$work/report.txt" || true)
if [[ $meshopt_files -eq 0 || $decoded -ne $meshopt_files ]]; then
  echo "FAIL: $decoded of $meshopt_files meshopt GLBs validated with their buffers decoded"
  exit 1
fi
