#!/usr/bin/env bash
# The decode-fidelity table of docs/performance.md: every closed corpus mesh in
# ../shared/meshes/{good,valid} encoded into .erg bytes at default settings,
# decoded from them and compared with the original (bench/decode_fidelity.cpp).
#   bench/decode_fidelity.sh [BUILD_DIR] [--exact]    (default: build; --exact:
#   the decoder alone, on the graph's contours without simplification or
#   quantization; the bytes column is then what the codec would store)
set -euo pipefail
cd "$(dirname "$0")/.."
build="${1:-build}"
shift || true
meshes="${ERGC_MESHES:-../shared/meshes}"
closed=$(awk -F'\t' 'NR > 1 && $9 == "yes" && ($13 == "good" || $13 == "valid") {print $1}' \
  "$meshes/MANIFEST.tsv")
files=()
for f in $closed; do files+=("$meshes/$f"); done
"$build/bin/ergc_decode_fidelity" "$@" "${files[@]}"
