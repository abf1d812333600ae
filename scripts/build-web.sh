#!/usr/bin/env bash
# Builds the WebAssembly decoder (web/) with Debian's emscripten into
# build/web (or $ERGC_WEB_BUILD_DIR, else $ERGC_BUILD_DIR/web, where the native
# build's web_decoder test looks): ergc_decoder.js and the module it
# loads, ergc_wasm.js with its ergc_wasm.wasm. Extra arguments go to the configure
# step, e.g. -DCMAKE_CXX_COMPILER_LAUNCHER=ccache.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build=${ERGC_WEB_BUILD_DIR:-${ERGC_BUILD_DIR:-$root/build}/web}
if ! command -v emcmake >/dev/null 2>&1; then
  echo "build-web: emcmake not found (scripts/install-deps.sh installs emscripten)" >&2
  exit 1
fi
emcmake cmake -S "$root" -B "$build" -DERGC_WEB=ON -DCMAKE_BUILD_TYPE=Release "$@" >/dev/null
cmake --build "$build" -j "$(nproc)"
