#!/usr/bin/env bash
# The README's test command: install dependencies, build (native and the
# WebAssembly decoder), run the whole suite.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build=${ERGC_BUILD_DIR:-$root/build}
bash "$root/scripts/install-deps.sh"
bash "$root/scripts/build.sh"
bash "$root/scripts/build-web.sh"  # the WebAssembly decoder, for the web_decoder test
ctest --test-dir "$build" --output-on-failure -j "$(nproc)"
