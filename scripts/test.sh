#!/usr/bin/env bash
# The README's second command: build everything, then run the whole test
# suite twice over: the sanitizer build (clang, ASan + UBSan + LSan, simavr
# included: the engine, scenario, CLI and bridge tests, the fuzzers for
# COSIM_FUZZ_SECONDS each) and then every test on the release build.
set -euo pipefail
repo=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build_dir=${COSIM_BUILD_DIR:-$repo/build}
asan_dir=${COSIM_ASAN_BUILD_DIR:-$repo/build-asan}
fuzz_seconds=${COSIM_FUZZ_SECONDS:-60}
bash "$repo/scripts/build.sh"
if [[ ! -f "$asan_dir/CMakeCache.txt" ]]; then
  cmake --preset asan -S "$repo" -B "$asan_dir" -DCOSIM_FUZZ_SECONDS="$fuzz_seconds" > "$repo/build-asan.configure.log" 2>&1 \
    || { cat "$repo/build-asan.configure.log" >&2; exit 1; }
  rm -f "$repo/build-asan.configure.log"
fi
cmake --build "$asan_dir" -j"$(nproc)"
# halt_on_error: the first report fails the test; detect_leaks: LSan at exit.
export ASAN_OPTIONS=${ASAN_OPTIONS:-halt_on_error=1:detect_leaks=1:abort_on_error=0}
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-halt_on_error=1:print_stacktrace=1}
ctest --test-dir "$asan_dir" -j"$(nproc)" --output-on-failure --timeout 900
unset ASAN_OPTIONS UBSAN_OPTIONS
ctest --test-dir "$build_dir" -j"$(nproc)" --output-on-failure --timeout 600
