#!/usr/bin/env bash
# Reproduces the ERG performance tables of docs/performance.md:
#  1. ergc_erg_bench: prepare + ERG (file parsing excluded), best of 5 runs,
#     at 32 and 128 slices;
#  2. whole `ergc info` and `ergc graph` processes: wall time, the verb's own
#     `seconds` (first run, cold memory), peak RSS and bytes per triangle.
# Usage: bash bench/run.sh [MESH...]   (default: horse, fertility_loop3, turbine_loop3)
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build=${ERGC_BUILD_DIR:-$root/build}
corpus=${ERGC_CORPUS:-$root/../shared/meshes}
if (($# == 0)); then
  set -- "$corpus/good/horse.ply" "$corpus/good/fertility_loop3.ply" "$corpus/good/turbine_loop3.ply.gz"
fi
# The ergc binary turns on transparent huge pages for itself; give the bench
# the same allocator setting so the two tables compare.
GLIBC_TUNABLES=glibc.malloc.hugetlb=1 "$build/bin/ergc_erg_bench" --repeat 5 --slices 32,128 "$@"
echo
echo "| mesh | triangles | info s | graph s | graph/info | graph seconds (cold) | Mtri/s (cold) | peak RSS MB | bytes/triangle |"
echo "|---|---:|---:|---:|---:|---:|---:|---:|---:|"
for mesh in "$@"; do
  info=$( { /usr/bin/time -f '%e %M' "$build/bin/ergc" info "$mesh" --json >/tmp/ergc_bench_info.json; } 2>&1 | tail -1)
  graph=$( { /usr/bin/time -f '%e %M' "$build/bin/ergc" graph "$mesh" --slices 32 --json >/tmp/ergc_bench_graph.json; } 2>&1 | tail -1)
  python3 - "$mesh" "$info" "$graph" <<'PY'
import json, os, sys
mesh, info, graph = sys.argv[1], sys.argv[2].split(), sys.argv[3].split()
faces = json.load(open('/tmp/ergc_bench_info.json'))['faces']
seconds = json.load(open('/tmp/ergc_bench_graph.json'))['seconds']
info_s, graph_s, peak_kb = float(info[0]), float(graph[0]), int(graph[1])
print(f"| {os.path.basename(mesh)} | {faces} | {info_s:.2f} | {graph_s:.2f} | {graph_s / info_s:.2f} | "
      f"{seconds:.3f} | {faces / seconds / 1e6:.2f} | {peak_kb / 1024:.0f} | {peak_kb * 1024 / faces:.0f} |")
PY
done
