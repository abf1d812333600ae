#!/usr/bin/env bash
# The main job on a bundled sample: installs, builds, measures the mesh, encodes
# it to a .erg shape sketch, decodes that to a GLB surface and prints the
# decoder's genus check (decode exits 4, writing nothing, if it fails).
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build=${ERGC_BUILD_DIR:-$root/build}
bash "$root/scripts/install-deps.sh"
bash "$root/scripts/build.sh"
ergc="$build/bin/ergc"
sample=${1:-$root/samples/fertility.off}
out=${OUT_DIR:-$build/demo}
mkdir -p "$out"
name=$(basename "${sample%%.*}")

"$ergc" info "$sample"
"$ergc" encode "$sample" -o "$out/$name.erg"   # error-bounded: within 2 % of the diagonal
report=$("$ergc" decode "$out/$name.erg" -o "$out/$name.glb" --json)
status=$?
python3 - "$report" <<'PY'
import json, sys
r = json.loads(sys.argv[1])
state = "ok" if r["topology_ok"] else "FAILED"
print(f"topology check {state}: decoded genus {r['genus']} in {r['components']} component(s), "
      f"original genus {r['original_genus']} in {r['original_components']}; "
      f"{r['vertices']} vertices, {r['faces']} triangles, closed={r['closed']}, manifold={r['manifold']}")
PY
echo "sketch: $out/$name.erg ($(stat -c %s "$out/$name.erg") bytes)"
echo "GLB: $out/$name.glb"
exit $status
