#!/usr/bin/env bash
# The main job on a bundled sample: installs, builds, then measures the mesh
# and extracts its extended Reeb graph, checking loops == genus, and writes the
# graph as GLB (T* coloured by region, contours, the graph itself).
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
"$ergc" graph "$sample" --slices 32 -o "$out/$name.graph.glb"
genus=$("$ergc" info "$sample" --json | python3 -c 'import json,sys; print(json.load(sys.stdin)["genus"])')
loops=$("$ergc" graph "$sample" --slices 32 --json | python3 -c 'import json,sys; print(json.load(sys.stdin)["loops"])')
if [[ "$genus" != "$loops" ]]; then
  echo "topology check FAILED: genus $genus, graph loops $loops" >&2
  exit 4
fi
echo "topology check ok: genus $genus = $loops independent cycles of the graph"
echo "GLB: $out/$name.graph.glb"
