#!/usr/bin/env bash
# ctest: one of web/test's node scripts against this build's ergc:
#   node_test.sh SCRIPT ERGC WEB_BUILD_DIR SOURCE_DIR
# Skips (exit 77) without node or without the built module
# (scripts/build-web.sh builds it; scripts/test.sh does so); the script may
# skip too (loader_plugin_test.mjs without chromium or tests/node_modules).
set -euo pipefail
script=$1
ergc=$2
web_build=$3
source_dir=$4
if ! command -v node >/dev/null 2>&1; then
  echo "SKIP: node is not installed, the WebAssembly decoder cannot run"
  exit 77
fi
if [[ ! -f "$web_build/ergc_wasm.js" || ! -f "$web_build/ergc_decoder.js" ]]; then
  echo "SKIP: no WebAssembly decoder in $web_build (run scripts/build-web.sh)"
  exit 77
fi
case $script in
  decode_test.mjs) exec node "$source_dir/web/test/$script" "$ergc" "$web_build" "$source_dir/tests/data" ;;
  *) exec node "$source_dir/web/test/$script" "$ergc" "$web_build" "$source_dir" ;;
esac
