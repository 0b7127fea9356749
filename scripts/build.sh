#!/usr/bin/env bash
# Installs what is missing, configures and builds everything into build/.
# Shared by the README's two commands.
set -euo pipefail
repo=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build_dir=${COSIM_BUILD_DIR:-$repo/build}
bash "$repo/scripts/setup-deps.sh"
# CI (CI=true) builds with the ci preset: warnings are errors.
preset=dev
[[ ${CI:-} == true ]] && preset=ci
if [[ ! -f "$build_dir/CMakeCache.txt" ]]; then
  cmake --preset "$preset" -S "$repo" -B "$build_dir" > "$repo/build.configure.log" 2>&1 \
    || { cat "$repo/build.configure.log" >&2; exit 1; }
  rm -f "$repo/build.configure.log"
fi
cmake --build "$build_dir" -j"$(nproc)"
