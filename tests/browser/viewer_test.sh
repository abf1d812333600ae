#!/usr/bin/env bash
# ctest: the viewer (web/viewer/) in headless chromium (tests/browser/viewer_test.mjs).
#   viewer_test.sh glb|sketch ERGC_BINARY WEB_BUILD_DIR SOURCE_DIR
# Skips (exit 77) without node, chromium or tests/node_modules (npm ci in
# tests/), and in sketch mode without the WebAssembly decoder's build
# (scripts/build-web.sh).
set -euo pipefail
mode=$1
ergc=$2
web_build=$3
source_dir=$4
modules="$source_dir/tests/node_modules"
if ! command -v node >/dev/null 2>&1; then
  echo "SKIP: node is not installed"
  exit 77
fi
if [[ ! -x "${ERGC_CHROMIUM:-/usr/bin/chromium}" ]]; then
  echo "SKIP: no chromium at ${ERGC_CHROMIUM:-/usr/bin/chromium} (apt-get install chromium, or set ERGC_CHROMIUM)"
  exit 77
fi
if [[ ! -d "$modules/puppeteer-core" || ! -d "$modules/three" ]]; then
  echo "SKIP: puppeteer-core or three is not installed (run 'npm ci' in tests/)"
  exit 77
fi
if [[ "$mode" == sketch && ! -f "$web_build/ergc_decoder.js" ]]; then
  echo "SKIP: no WebAssembly decoder in $web_build (run scripts/build-web.sh), so no .erg can be decoded in the page"
  exit 77
fi
node --test-reporter=tap "$source_dir/tests/browser/viewer_test.mjs" "$mode" "$ergc" "$web_build" "$source_dir"
