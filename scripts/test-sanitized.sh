#!/usr/bin/env bash
# The test suite a second time, built with AddressSanitizer and
# UndefinedBehaviorSanitizer (ERGC_SANITIZE=ON) in build-asan/; any report
# fails the run (UBSan does not recover, ASan aborts on the first error).
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build=${ERGC_ASAN_BUILD_DIR:-$root/build-asan}
# Built by clang, whose sanitizer builds of the CGAL translation units take
# half of GCC's time (repair/mesh_repair.cpp: 70 s against 139 s), which
# also proves the code on a second compiler; -g1 keeps the line tables
# sanitizer reports need and drops the variable records. ERGC_FUZZ adds
# libFuzzer's coverage to the readers alone, so fuzz/run.sh can run its
# targets from this build (BUILD_DIR=build-asan) instead of compiling them
# a second time.
CC=clang CXX=clang++ cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O2 -g1 -DNDEBUG" -DERGC_SANITIZE=ON -DERGC_FUZZ=ON \
  -DERGC_BUILD_BENCH=OFF -DERGC_INSTALL=OFF -DERGC_BUILD_PYTHON=OFF >/dev/null
cmake --build "$build" -j "$(nproc)" --target ergc ergc_tests
export ASAN_OPTIONS=${ASAN_OPTIONS:-abort_on_error=1:detect_leaks=1}
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}
# Every test runs; the corpus decode sweep decodes one slicing per mesh here
# (tests/helpers.h, kSanitizedBuild), which keeps the CI run under its 45
# minutes.
ctest --test-dir "$build" --output-on-failure -j "$(nproc)"
