#!/usr/bin/env bash
# ctest: the WebAssembly decoder (web/) against this build's ergc, in node
# (web/test/decode_test.mjs). Skips (exit 77) without node or without the
# built module (scripts/build-web.sh builds it; scripts/test.sh does so).
set -euo pipefail
ergc=$1
web_build=$2
source_dir=$3
if ! command -v node >/dev/null 2>&1; then
  echo "SKIP: node is not installed, the WebAssembly decoder cannot run"
  exit 77
fi
if [[ ! -f "$web_build/ergc_wasm.js" || ! -f "$web_build/ergc_decoder.js" ]]; then
  echo "SKIP: no WebAssembly decoder in $web_build (run scripts/build-web.sh)"
  exit 77
fi
node "$source_dir/web/test/decode_test.mjs" "$ergc" "$web_build" "$source_dir/tests/data"
