#!/usr/bin/env bash
# The test suite a second time, built with AddressSanitizer and
# UndefinedBehaviorSanitizer (ERGC_SANITIZE=ON) in build-asan/; any report
# fails the run (UBSan does not recover, ASan aborts on the first error).
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build=${ERGC_ASAN_BUILD_DIR:-$root/build-asan}
cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DERGC_SANITIZE=ON \
  -DERGC_BUILD_BENCH=OFF >/dev/null
cmake --build "$build" -j "$(nproc)" --target ergc ergc_tests
export ASAN_OPTIONS=${ASAN_OPTIONS:-abort_on_error=1:detect_leaks=1}
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}
# The three slowest corpus decodes (box, counter, fertility_loop3: 1-2 min
# each under ASan, 230 s together on 2 cores) run in the Release suite only,
# which keeps the CI run under its 30 minutes; every other case runs here.
ctest --test-dir "$build" --output-on-failure -j "$(nproc)" \
  -E 'DecodeCorpus\..*/(valid_box_STL|valid_counter_unitsmm_STL|good_fertility_loop3_ply) '

