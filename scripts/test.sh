#!/usr/bin/env bash
# The README's second command: build everything, then run the whole test
# suite: the sanitizer build (ASan + UBSan + LSan, simavr included: the
# emulator, engine, scenario, CLI and bridge tests), the fuzzers (clang,
# COSIM_FUZZ_SECONDS each) and, last, every test on the release build.
set -euo pipefail
repo=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build_dir=${COSIM_BUILD_DIR:-$repo/build}
asan_dir=${COSIM_ASAN_BUILD_DIR:-$repo/build-asan}
fuzz_dir=${COSIM_FUZZ_BUILD_DIR:-$repo/build-fuzz}
fuzz_seconds=${COSIM_FUZZ_SECONDS:-60}
bash "$repo/scripts/build.sh"

# Configures a preset into its directory once (the log only on failure).
configure() {
  local preset=$1 dir=$2 log="$repo/build-$1.configure.log"
  shift 2
  if [[ ! -f "$dir/CMakeCache.txt" ]]; then
    cmake --preset "$preset" -S "$repo" -B "$dir" "$@" > "$log" 2>&1 || { cat "$log" >&2; exit 1; }
    rm -f "$log"
  fi
}
configure asan "$asan_dir"
configure fuzz "$fuzz_dir" -DCOSIM_FUZZ_SECONDS="$fuzz_seconds"
cmake --build "$asan_dir" -j"$(nproc)"
# Only the fuzz executables: the fuzz build runs nothing else.
cmake --build "$fuzz_dir" -j"$(nproc)" --target cosim_fuzz_targets

# The first report fails the test; LSan checks every process at exit.
export ASAN_OPTIONS=${ASAN_OPTIONS:-halt_on_error=1:detect_leaks=1}
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-halt_on_error=1:print_stacktrace=1}
ctest --test-dir "$asan_dir" -j"$(nproc)" --output-on-failure --timeout 900
ctest --test-dir "$fuzz_dir" -j"$(nproc)" --output-on-failure --timeout 900
grep -h "^fuzz [a-z_]*: " "$fuzz_dir/Testing/Temporary/LastTest.log" || true  # executions and corpus per target
unset ASAN_OPTIONS UBSAN_OPTIONS
ctest --test-dir "$build_dir" -j"$(nproc)" --output-on-failure --timeout 600
