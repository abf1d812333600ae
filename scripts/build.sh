#!/usr/bin/env bash
# Configures and builds ergc into build/ (or $ERGC_BUILD_DIR), Release.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build=${ERGC_BUILD_DIR:-$root/build}
cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=Release "$@" >/dev/null
cmake --build "$build" -j "$(nproc)"
