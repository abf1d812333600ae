#!/usr/bin/env bash
# Builds the fuzz targets with clang (ASan + UBSan + libFuzzer) in their own
# build directory and runs each for a bounded time; any finding fails.
#   erg_reader_fuzz   the .erg reader as shipped (checksums on)
#   erg_payload_fuzz  checksums ignored, so mutations reach the section parsers
#   mesh_FORMAT_fuzz  one mesh reader each: obj off ply stl glb gltf
# Seeds: the golden .erg files and the small meshes in tests/data/seeds.
#   fuzz/run.sh [SECONDS]   (default 60 per target; BUILD_DIR overrides the build dir)
set -euo pipefail
cd "$(dirname "$0")/.."
seconds="${1:-60}"
build="${BUILD_DIR:-build-fuzz}"
formats=(obj off ply stl glb gltf)
targets=(erg_reader_fuzz erg_payload_fuzz)
for f in "${formats[@]}"; do targets+=("mesh_${f}_fuzz"); done
CC=clang CXX=clang++ cmake -S . -B "$build" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DERGC_FUZZ=ON \
  -DERGC_BUILD_TESTS=OFF -DERGC_BUILD_BENCH=OFF >/dev/null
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
