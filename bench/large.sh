#!/usr/bin/env bash
# Large meshes (issue 6): `ergc encode` on the corpus's 1.2M-triangle turbine
# and on a 4.7M-triangle mesh made from it by one Loop subdivision step
# (OpenMesh, bench/loop_subdivide.cpp), at 32 and 128 slices: wall time, the
# encoder's own `seconds`, peak RSS (GNU time) and bytes per input triangle,
# then the decode of the 4.7M-triangle sketch.
# Usage: bash bench/large.sh [WORKDIR]   (default: a temporary directory; the
# subdivided mesh, 118 MB, is kept there between runs)
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build=${ERGC_BUILD_DIR:-$root/build}
corpus=${ERGC_CORPUS:-$root/../shared/meshes}
work=${1:-${TMPDIR:-/tmp}/ergc-large-bench}
mkdir -p "$work"
turbine=$corpus/good/turbine_loop3.ply.gz
big=$work/turbine_loop4.ply
if [[ ! -s $big ]]; then
  /usr/bin/time -f 'subdivision: %e s, %M KB peak' "$build/bin/ergc_loop_subdivide" "$turbine" "$big"
fi
echo "| mesh | triangles | slices | wall s | encode seconds | peak RSS MB | bytes/triangle | .erg B |"
echo "|---|---:|---:|---:|---:|---:|---:|---:|"
for mesh in "$turbine" "$big"; do
  for slices in 32 128; do
    out=$work/$(basename "$mesh").$slices.erg
    timing=$( { /usr/bin/time -f '%e %M' "$build/bin/ergc" encode "$mesh" -o "$out" --slices "$slices" \
      --json >"$work/encode.json"; } 2>&1 | tail -1)
    faces=$("$build/bin/ergc" info "$out" --json | python3 -c 'import json,sys; print(json.load(sys.stdin)["original"]["faces"])')
    python3 - "$mesh" "$faces" "$slices" "$timing" "$work/encode.json" <<'PY'
import json, os, sys
mesh, faces, slices, timing, report = sys.argv[1], int(sys.argv[2]), sys.argv[3], sys.argv[4].split(), sys.argv[5]
encoded = json.load(open(report))
wall, peak_kb = float(timing[0]), int(timing[1])
print(f"| {os.path.basename(mesh)} | {faces} | {slices} | {wall:.2f} | {encoded['seconds']:.2f} | "
      f"{peak_kb / 1024:.0f} | {peak_kb * 1024 / faces:.0f} | {encoded['bytes']} |")
PY
  done
done
echo
/usr/bin/time -f 'decode of the 128-slice 4.7M-triangle sketch: %e s, %M KB peak' \
  "$build/bin/ergc" decode "$work/$(basename "$big").128.erg" -o "$work/decoded.glb" --json
