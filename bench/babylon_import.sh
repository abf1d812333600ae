#!/usr/bin/env bash
# Which GLB variants Babylon.js's glTF loader opens (docs/glb.md, "Which
# clients open which file"): a sketch (default: tests/data/fertility_v4.erg)
# decoded to every variant ergc writes, plus gltfpack's -cc output of the
# same surface, each imported by Babylon in headless chromium
# (bench/babylon_import.mjs) and checked against `ergc info --json`: the
# triangle count, and the bounding box within a thousandth of its diagonal.
# Babylon is not a test dependency: its UMD packages (babylonjs and
# babylonjs-loaders, 26 MB packed), pinned below, are fetched with
# `npm pack` into BABYLON_DIR (default build/babylon) on the first run.
# Needs the test suite's npm packages (tests/node_modules) and chromium.
#   bench/babylon_import.sh [BUILD_DIR] [SKETCH.erg]
set -euo pipefail
cd "$(dirname "$0")/.."
build="${1:-build}"
sketch="${2:-tests/data/fertility_v4.erg}"
ergc="$build/bin/ergc"
version=9.28.0
babylon="${BABYLON_DIR:-$build/babylon}"
if [[ ! -f "$babylon/babylonjs-loaders/babylonjs.loaders.min.js" ]]; then
  mkdir -p "$babylon"
  (cd "$babylon" && npm pack -q "babylonjs@$version" "babylonjs-loaders@$version" >/dev/null &&
    for p in babylonjs babylonjs-loaders; do
      mkdir -p "$p" && tar xzf "$p-$version.tgz" -C "$p" --strip-components=1 && rm "$p-$version.tgz"
    done)
fi
variants=("meshopt:" "meshopt_flat:--no-normals" "quantized:--compress none"
          "quantized_flat:--compress none --no-normals"
          "float:--compress none --position-bits 0"
          "draco:--compress draco" "draco_flat:--compress draco --no-normals"
          "meshopt_sketch:--embed-sketch")
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
files=()
for v in "${variants[@]}"; do
  glb="$work/${v%%:*}.glb"
  # shellcheck disable=SC2086
  "$ergc" decode "$sketch" -o "$glb" ${v#*:} >/dev/null
  files+=("$glb")
done
gltfpack="tests/node_modules/.bin/gltfpack"
if [[ -x "$gltfpack" ]]; then
  "$gltfpack" -i "$work/float.glb" -o "$work/gltfpack_cc.glb" -cc >/dev/null
  files+=("$work/gltfpack_cc.glb")
fi
node bench/babylon_import.mjs "$babylon" "${files[@]}" >"$work/babylon.json"
for f in "${files[@]}"; do "$ergc" info "$f" --json; echo; done >"$work/info.jsonl"
python3 - "$work/babylon.json" "$work/info.jsonl" "$version" "${files[@]}" <<'PY'
import json, os, sys
babylon = json.load(open(sys.argv[1]))
infos = [json.loads(l) for l in open(sys.argv[2]) if l.strip()]
print(f"| variant | bytes | Babylon.js {sys.argv[3]} opens it | triangles (Babylon / ergc) | bounding box |")
print("|---|---:|---|---|---|")
for path, info in zip(sys.argv[4:], infos):
    got = babylon.get(path, {"error": "no report"})
    name = os.path.basename(path)[:-4]
    size = os.path.getsize(path)
    if "error" in got:
        print(f"| {name} | {size:,} | no: {got['error']} | | |")
        continue
    box, diagonal = info["bbox"], info["bbox"]["diagonal"]
    off = max(abs(got[k][i] - box[k][i]) for k in ("min", "max") for i in range(3))
    tri = "same" if got["triangles"] == info["faces"] else "DIFFERENT"
    print(f"| {name} | {size:,} | yes | {got['triangles']} / {info['faces']} ({tri}) | "
          f"{'same' if off <= 1e-3 * diagonal else 'DIFFERENT'} ({off / diagonal:.1e} of the diagonal) |")
PY
