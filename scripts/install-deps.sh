#!/usr/bin/env bash
# Installs ergc's build and test dependencies from Debian's packages.
# Idempotent: packages already present are skipped, and apt is not touched at
# all when nothing is missing.
set -euo pipefail

packages=(
  build-essential cmake pkg-config
  libopenmesh-dev   # half-edge mesh (used where mutable connectivity is needed)
  libcgal-dev libgmp-dev libmpfr-dev libboost-dev  # CGAL and its number types
  libeigen3-dev     # CGAL hole fairing (sparse solver)
  libdraco-dev draco  # Draco library and draco_encoder (benchmarks)
  libtinygltf-dev nlohmann-json3-dev  # glTF/GLB I/O and JSON output
  libmeshoptimizer-dev  # EXT_meshopt_compression glTF input (gltfpack -c/-cc): its own decoders
  libcli11-dev      # command line parsing
  libgtest-dev libgmock-dev libbenchmark-dev  # tests and benchmarks
  zlib1g-dev        # transparent .gz input
  time              # peak memory in the benchmarks (/usr/bin/time)
  clang libclang-rt-14-dev  # libFuzzer and sanitizer runtimes
  pybind11-dev python3-dev python3-numpy python3-pytest  # Python module (python/), its tests
  python3-matplotlib  # bench/plot_rate_distortion.py (the rate-distortion SVG)
  chromium          # headless browser for the three.js loading tests (puppeteer-core drives it)
  emscripten node-acorn  # the WebAssembly decoder (web/); emcc needs acorn on NODE_PATH
)

missing=()
for pkg in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$pkg" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$pkg")
  fi
done

# From npm, pinned by tests/package-lock.json: the Khronos glTF validator for
# the test suite, gltfpack for the peer benchmark (bench/rate_distortion.sh)
# and the meshopt test files, three.js and puppeteer-core for the browser
# tests (puppeteer-core 24: version 25 on needs Node.js 22, the machine has 20);
# skipped when all are in node_modules or npm is missing (the tests that need
# them then report themselves skipped).
tests_dir="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)/tests"
npm_packages=(gltf-validator gltfpack three puppeteer-core)
npm_missing=0
for pkg in "${npm_packages[@]}"; do
  [[ -d "$tests_dir/node_modules/$pkg" ]] || npm_missing=1
done
if ((npm_missing)); then
  if command -v npm >/dev/null 2>&1; then
    echo "install-deps: npm ci in tests/ (${npm_packages[*]})"
    (cd "$tests_dir" && npm ci --no-audit --no-fund --loglevel=error)
  else
    echo "install-deps: npm not found; the glTF validator test will be skipped"
  fi
fi

if ((${#missing[@]} == 0)); then
  echo "install-deps: all ${#packages[@]} packages present"
  exit 0
fi

echo "install-deps: installing ${missing[*]}"
sudo_cmd=()
if [[ $(id -u) -ne 0 ]]; then sudo_cmd=(sudo); fi
export DEBIAN_FRONTEND=noninteractive
"${sudo_cmd[@]}" apt-get update -q
"${sudo_cmd[@]}" apt-get install -y -q --no-install-recommends "${missing[@]}"
