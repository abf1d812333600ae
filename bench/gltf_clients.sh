#!/usr/bin/env bash
# Which GLB variants a glTF client opens (docs/glb.md, "Which clients open
# which file"): a sketch (default: tests/data/fertility_v4.erg) decoded to
# every variant ergc writes, with and without an embedded sketch, plus
# gltfpack's -cc output of the same surface, each imported by the client and
# checked against `ergc info --json`: the triangle count, whether the file's
# normals were taken (smooth shading), and the bounding box within a
# thousandth of its diagonal. Prints a Markdown table.
#   blender  `blender -b` with bench/blender_import.py. Needs Debian's
#            `blender` (87 MB, and about 300 MB with what it pulls in).
#   babylon  Babylon.js in headless chromium, bench/babylon_import.mjs. Its
#            UMD packages (babylonjs and babylonjs-loaders, 26 MB packed),
#            pinned below, are fetched with `npm pack` into BABYLON_DIR
#            (default BUILD_DIR/babylon) on the first run. Needs the test
#            suite's npm packages (tests/node_modules) and chromium.
# Neither client is a test dependency.
#   bench/gltf_clients.sh blender|babylon [BUILD_DIR] [SKETCH.erg]
set -euo pipefail
cd "$(dirname "$0")/.."
client="${1:?usage: bench/gltf_clients.sh blender|babylon [BUILD_DIR] [SKETCH.erg]}"
build="${2:-build}"
sketch="${3:-tests/data/fertility_v4.erg}"
ergc="$build/bin/ergc"
babylon_version=9.28.0
case "$client" in
  blender)
    command -v blender >/dev/null || { echo "blender is not installed (apt-get install blender)" >&2; exit 77; }
    label="Blender $(blender --version 2>/dev/null | sed -n '1s/^Blender //p')" ;;
  babylon)
    babylon="${BABYLON_DIR:-$build/babylon}"
    if [[ ! -f "$babylon/babylonjs-loaders/babylonjs.loaders.min.js" ]]; then
      mkdir -p "$babylon"
      (cd "$babylon" && npm pack -q "babylonjs@$babylon_version" "babylonjs-loaders@$babylon_version" >/dev/null &&
        for p in babylonjs babylonjs-loaders; do
          mkdir -p "$p" && tar xzf "$p-$babylon_version.tgz" -C "$p" --strip-components=1 &&
            rm "$p-$babylon_version.tgz"
        done)
    fi
    label="Babylon.js $babylon_version" ;;
  *) echo "unknown client '$client' (blender or babylon)" >&2; exit 2 ;;
esac
source bench/corpus_lists.sh
variants=("${glb_variants[@]}" "draco_sketch:--embed-sketch"
          "meshopt_sketch:--compress meshopt --embed-sketch"
          "quantized_sketch:--compress none --embed-sketch")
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
# Each importer reports, per file, {triangles, normals, min, max} in glTF's
# axes, or {error}.
case "$client" in
  blender)
    blender -b --factory-startup --python bench/blender_import.py -- "${files[@]}" 2>/dev/null |
      sed -n 's/^BLENDER //p' >"$work/client.json" ;;
  babylon) node bench/babylon_import.mjs "$babylon" "${files[@]}" >"$work/client.json" ;;
esac
for f in "${files[@]}"; do "$ergc" info "$f" --json; echo; done >"$work/info.jsonl"
python3 - "$work/client.json" "$work/info.jsonl" "$label" "${files[@]}" <<'PY'
import json, os, re, sys
client = json.load(open(sys.argv[1]))
infos = [json.loads(l) for l in open(sys.argv[2]) if l.strip()]
label = sys.argv[3]
print(f"| variant | bytes | {label} opens it | triangles ({label} / ergc) | normals | bounding box |")
print("|---|---:|---|---|---|---|")
for path, info in zip(sys.argv[4:], infos):
    got = client.get(path, {"error": "no report"})
    name = os.path.basename(path)[:-4]
    size = os.path.getsize(path)
    if "error" in got:
        # Paths in the message (a missing library's) are cut to the file name.
        print(f"| {name} | {size:,} | no: {re.sub(r'/[^ ]*/', '', got['error'])} | | | |")
        continue
    box, diagonal = info["bbox"], info["bbox"]["diagonal"]
    off = max(abs(got[k][i] - box[k][i]) for k in ("min", "max") for i in range(3))
    tri = "same" if got["triangles"] == info["faces"] else "DIFFERENT"
    print(f"| {name} | {size:,} | yes | {got['triangles']} / {info['faces']} ({tri}) | "
          f"{'taken' if got['normals'] else 'none'} | "
          f"{'same' if off <= 1e-3 * diagonal else 'DIFFERENT'} ({off / diagonal:.1e} of the diagonal) |")
PY
