#!/usr/bin/env bash
# Builds the fuzz targets with clang (ASan + UBSan + libFuzzer) in their own
# build directory and runs each for a bounded time; any finding fails.
#   erg_reader_fuzz   the .erg reader as shipped (checksums on)
#   erg_payload_fuzz  checksums ignored, so mutations reach the section parsers
#   mesh_FORMAT_fuzz  one mesh reader each: obj off ply stl glb gltf
#   polygon_triangulation_fuzz  ear clipping and the constrained Delaunay path
# Seeds: the golden .erg files, the small meshes in tests/data/seeds (among
# them a glTF nesting past the JSON bound, a gltfpack -cc GLB, whose
# buffers are EXT_meshopt_compression streams, and a sphere's GLBs with its
# sketch embedded and alone, ERGC_sketch) and generated polygons.
#   fuzz/run.sh [SECONDS]   (default 60 per target; BUILD_DIR overrides the build dir)
# A BUILD_DIR already configured with ERGC_FUZZ=ON is used as it is: CI runs
# the targets from the sanitized test build (scripts/test-sanitized.sh), which
# then compiles the readers once for both.
set -euo pipefail
cd "$(dirname "$0")/.."
seconds="${1:-60}"
build="${BUILD_DIR:-build-fuzz}"
formats=(obj off ply stl glb gltf)
targets=(erg_reader_fuzz erg_payload_fuzz)
for f in "${formats[@]}"; do targets+=("mesh_${f}_fuzz"); done
targets+=(polygon_triangulation_fuzz)
if ! grep -qx 'ERGC_FUZZ:BOOL=ON' "$build/CMakeCache.txt" 2>/dev/null; then
  CC=clang CXX=clang++ cmake -S . -B "$build" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DERGC_FUZZ=ON \
    -DERGC_BUILD_TESTS=OFF -DERGC_BUILD_BENCH=OFF >/dev/null
fi
cmake --build "$build" -j "$(nproc)" --target "${targets[@]}"
# One target per core at a time, each logging to its own file; the run fails
# when any target found something.
jobs=$(nproc)
failed=0
for ((i = 0; i < ${#targets[@]}; i += jobs)); do
  pids=()
  batch=("${targets[@]:i:jobs}")
  for target in "${batch[@]}"; do
    corpus="$build/corpus_$target"
    mkdir -p "$corpus"
    case "$target" in
      erg_*) cp tests/data/*.erg "$corpus/" ;;
      polygon_*)
        # A convex polygon of 300 corners (past ear clipping's bound) and a
        # small star: 4 bytes a corner, x y z and "new vertex".
        python3 -c "import math,sys
def poly(n, star):
    out = bytearray()
    for i in range(n):
        r = 100 if (i % 2 == 0 or not star) else 50
        a = 2 * math.pi * i / n
        out += bytes([int(r * math.cos(a)) & 255, int(r * math.sin(a)) & 255, 0, 0])
    return bytes(out)
open(sys.argv[1] + '/convex300', 'wb').write(poly(300, False))
open(sys.argv[1] + '/star40', 'wb').write(poly(40, True))" "$corpus" ;;
      *) ext=${target#mesh_}; ext=${ext%_fuzz}; cp tests/data/seeds/*."$ext" "$corpus/" ;;
    esac
    "$build/fuzz/$target" -max_total_time="$seconds" -max_len=8192 -rss_limit_mb=2048 \
      -malloc_limit_mb=512 -timeout=5 -print_final_stats=1 "$corpus" >"$build/$target.log" 2>&1 &
    pids+=($!)
  done
  for j in "${!batch[@]}"; do
    status=0
    wait "${pids[j]}" || status=$?
    echo "== ${batch[j]} for ${seconds}s: exit $status"
    tail -8 "$build/${batch[j]}.log"
    if ((status != 0)); then failed=1; fi
  done
done
exit "$failed"
