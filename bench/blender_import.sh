#!/usr/bin/env bash
# Which GLB variants Blender's glTF importer opens (docs/glb.md, "Which
# clients open which file"): a sketch (default: tests/data/fertility_v4.erg)
# decoded to every variant ergc writes, plus gltfpack's -cc output of the
# same surface for comparison, each imported by `blender -b`
# (bench/blender_import.py) and checked against `ergc info --json`: the
# triangle count, the bounding box within a thousandth of its diagonal, and
# whether the file's normals were taken (smooth shading).
# Prints a Markdown table. Needs Debian's `blender` (not a CI dependency:
# 87 MB and about 300 MB with what it pulls in).
#   bench/blender_import.sh [BUILD_DIR] [SKETCH.erg]
set -euo pipefail
cd "$(dirname "$0")/.."
build="${1:-build}"
sketch="${2:-tests/data/fertility_v4.erg}"
ergc="$build/bin/ergc"
command -v blender >/dev/null || { echo "blender is not installed (apt-get install blender)" >&2; exit 77; }
variants=("meshopt:" "meshopt_flat:--no-normals" "quantized:--compress none"
          "quantized_flat:--compress none --no-normals"
          "float:--compress none --position-bits 0"
          "draco:--compress draco" "draco_flat:--compress draco --no-normals"
          "meshopt_sketch:--embed-sketch" "quantized_sketch:--compress none --embed-sketch")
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
blender -b --factory-startup --python bench/blender_import.py -- "${files[@]}" 2>/dev/null |
  sed -n 's/^BLENDER //p' >"$work/blender.json"
for f in "${files[@]}"; do "$ergc" info "$f" --json; echo; done >"$work/info.jsonl"
python3 - "$work/blender.json" "$work/info.jsonl" "${files[@]}" <<'PY'
import json, os, re, sys
blender = json.load(open(sys.argv[1]))
infos = [json.loads(l) for l in open(sys.argv[2]) if l.strip()]
print("| variant | bytes | Blender opens it | triangles (Blender / ergc) | normals | bounding box |")
print("|---|---:|---|---|---|---|")
for path, info in zip(sys.argv[3:], infos):
    got = blender.get(path, {"error": "no report"})
    name = os.path.basename(path)[:-4]
    size = os.path.getsize(path)
    if "error" in got:
        print(f"| {name} | {size:,} | no: {re.sub(r'/[^ ]*/', '', got['error'])} | | | |")
        continue
    box, diagonal = info["bbox"], info["bbox"]["diagonal"]
    off = max(abs(got[k][i] - box[k][i]) for k in ("min", "max") for i in range(3))
    tri = "same" if got["triangles"] == info["faces"] else "DIFFERENT"
    print(f"| {name} | {size:,} | yes | {got['triangles']} / {info['faces']} ({tri}) | "
          f"{'taken' if got['normals'] else 'none'} | "
          f"{'same' if off <= 1e-3 * diagonal else 'DIFFERENT'} ({off / diagonal:.1e} of the diagonal) |")
PY
