#!/usr/bin/env bash
# Builds the .erg reader fuzz targets with clang (ASan + UBSan + libFuzzer) in
# their own build directory and runs each for a bounded time on a seed corpus
# made of the golden files in tests/data:
#   erg_reader_fuzz   the reader as shipped (checksums on)
#   erg_payload_fuzz  checksums ignored, so mutations reach the section parsers
#   fuzz/run.sh [SECONDS]   (default 60 per target; BUILD_DIR overrides the build dir)
set -euo pipefail
cd "$(dirname "$0")/.."
seconds="${1:-60}"
build="${BUILD_DIR:-build-fuzz}"
CC=clang CXX=clang++ cmake -S . -B "$build" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DERGC_FUZZ=ON \
  -DERGC_BUILD_TESTS=OFF -DERGC_BUILD_BENCH=OFF >/dev/null
cmake --build "$build" -j2 --target erg_reader_fuzz erg_payload_fuzz
for target in erg_reader_fuzz erg_payload_fuzz; do
  corpus="$build/corpus_$target"
  mkdir -p "$corpus"
  cp tests/data/*.erg "$corpus/"
  echo "== $target for ${seconds}s"
  "$build/fuzz/$target" -max_total_time="$seconds" -max_len=4096 -rss_limit_mb=2048 \
    -malloc_limit_mb=512 -timeout=5 -print_final_stats=1 "$corpus" 2>&1 | tail -8
  test "${PIPESTATUS[0]}" -eq 0
done
