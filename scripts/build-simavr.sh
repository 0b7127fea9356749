#!/usr/bin/env bash
# Fetches Debian's simavr source package, verifies it, applies our patch
# series and builds the core library only (libsimavr.a).
#
# usage: build-simavr.sh WORK_DIR PATCH_DIR [EXTRA_CFLAGS]
#
# EXTRA_CFLAGS are appended to the compiler flags (e.g. -fsanitize=address,undefined
# for a sanitized library); give each flag set its own WORK_DIR.
#
# Everything lives under WORK_DIR (inside the build tree):
#   download/  the .dsc and tarballs (kept: a rebuild never fetches again)
#   apt/       a private apt configuration (the system's is left untouched)
#   src/       the unpacked, patched source (recreated when the stamp changes)
#   install/   lib/libsimavr.a, include/simavr/*.h, stamp
# The stamp hashes this script, the build flags and every patch, so a change
# to any of them re-extracts a pristine tree and re-applies the series.
set -euo pipefail

work_dir=$(realpath -m "$1")
patch_dir=$(realpath "$2")
package=simavr
version=1.6+dfsg-3
dsc="${package}_${version}.dsc"
extra_cflags="${3:-}"
cflags="-O3 -g0 -fPIC -std=gnu99 -Wall -Wno-unused-parameter -Wno-unused-result -Wno-missing-field-initializers -Wno-sign-compare -Wno-misleading-indentation${extra_cflags:+ $extra_cflags}"

download_dir="$work_dir/download"
install_dir="$work_dir/install"
mkdir -p "$download_dir" "$install_dir"

log() { echo "simavr: $*"; }
die() { echo "simavr: error: $*" >&2; exit 1; }

# --- 1. private apt configuration with deb-src entries derived from the
#        machine's own sources (one-line and deb822 formats) ---------------
derive_deb_src() {
  local f
  for f in /etc/apt/sources.list /etc/apt/sources.list.d/*.list; do
    [[ -f "$f" ]] || continue
    awk '$1 == "deb" { $1 = "deb-src"; print }' "$f"
  done
  for f in /etc/apt/sources.list.d/*.sources; do
    [[ -f "$f" ]] || continue
    awk '
      function flush() {
        if (types ~ /(^| )deb( |$)/ && uris != "" && suites != "") {
          n = split(uris, u, " "); m = split(suites, s, " ")
          for (i = 1; i <= n; i++) for (j = 1; j <= m; j++) {
            opt = (signed != "") ? "[signed-by=" signed "] " : ""
            print "deb-src " opt u[i] " " s[j] " " comps
          }
        }
        types = uris = suites = comps = signed = ""
      }
      /^[ \t]*#/ { next }
      /^[ \t]*$/ { flush(); next }
      { key = $1; sub(/:$/, "", key); $1 = ""; sub(/^ +/, "")
        if (key == "Types") types = $0
        else if (key == "URIs") uris = $0
        else if (key == "Suites") suites = $0
        else if (key == "Components") comps = $0
        else if (key == "Signed-By") signed = $0 }
      END { flush() }' "$f"
  done
}

fetch_source() {
  local apt_dir="$work_dir/apt"
  mkdir -p "$apt_dir/lists/partial" "$apt_dir/cache/archives/partial" "$apt_dir/etc"
  derive_deb_src | sort -u > "$apt_dir/etc/sources.list"
  [[ -s "$apt_dir/etc/sources.list" ]] || die "no 'deb' entries in /etc/apt/sources.list{,.d} to derive a deb-src entry from"
  local opts=(
    -o "Dir::Etc::SourceList=$apt_dir/etc/sources.list"
    -o "Dir::Etc::SourceParts=$apt_dir/etc/none.d"
    -o "Dir::State::Lists=$apt_dir/lists"
    -o "Dir::Cache=$apt_dir/cache"
    -o "APT::Sandbox::User=root"
    -o "Debug::NoLocking=1"
  )
  log "fetching source package $package=$version"
  apt-get "${opts[@]}" -qq update || die "apt-get update with the derived deb-src entries failed"
  (cd "$download_dir" && apt-get "${opts[@]}" -qq source --download-only "$package=$version") \
    || die "apt-get source $package=$version failed"
}

[[ -f "$download_dir/$dsc" ]] || fetch_source

# --- 2. verify every file the .dsc lists against its SHA-256 --------------
verify_dsc() {
  local listed=0 sum size name
  while read -r sum size name; do
    [[ -f "$download_dir/$name" ]] || die "$name listed in $dsc is missing"
    [[ "$(sha256sum "$download_dir/$name" | cut -d' ' -f1)" == "$sum" ]] \
      || die "$name: SHA-256 does not match $dsc"
    listed=$((listed + 1))
  done < <(awk '/^Checksums-Sha256:/ {on = 1; next} /^[^ ]/ {on = 0} on && NF == 3 {print}' "$download_dir/$dsc")
  [[ $listed -ge 2 ]] || die "$dsc lists no SHA-256 checksums"
}
verify_dsc

# --- 3. extract, patch, build (skipped when the stamp matches) ------------
patch_stream() {
  local p
  for p in "$patch_dir"/*.patch; do
    if [[ -f "$p" ]]; then basename "$p"; cat "$p"; fi
  done
}
stamp=$( { cat "$0"; echo "${CC:-cc} $cflags"; patch_stream; } | sha256sum | cut -d' ' -f1)
if [[ -f "$install_dir/stamp" && "$(cat "$install_dir/stamp")" == "$stamp" && -f "$install_dir/lib/libsimavr.a" ]]; then
  exit 0
fi

src_dir="$work_dir/src"
rm -rf "$src_dir" "$install_dir"
mkdir -p "$install_dir/lib" "$install_dir/include/simavr/avr"
log "extracting $dsc"
dpkg-source --no-check -q -x "$download_dir/$dsc" "$src_dir" >/dev/null 2>&1 || die "dpkg-source -x $dsc failed"

for p in "$patch_dir"/*.patch; do
  [[ -f "$p" ]] || continue
  log "applying $(basename "$p")"
  patch -d "$src_dir" -p1 --batch --forward --quiet < "$p" || die "patch $(basename "$p") does not apply"
done

log "building libsimavr.a ($cflags)"
jobs=$(nproc 2>/dev/null || echo 2)
make -C "$src_dir/simavr" -j"$jobs" RELEASE=1 CC="${CC:-cc}" CFLAGS="$cflags" \
  "obj-$(${CC:-cc} -dumpmachine)/libsimavr.a" > "$work_dir/build.log" 2>&1 \
  || { tail -30 "$work_dir/build.log" >&2; die "make failed (log: $work_dir/build.log)"; }

cp "$src_dir/simavr/obj-$(${CC:-cc} -dumpmachine)/libsimavr.a" "$install_dir/lib/"
cp "$src_dir"/simavr/sim/*.h "$src_dir"/simavr/sim_core_*.h "$install_dir/include/simavr/"
cp "$src_dir"/simavr/sim/avr/*.h "$install_dir/include/simavr/avr/"
echo "$stamp" > "$install_dir/stamp"
log "built $(du -k "$install_dir/lib/libsimavr.a" | cut -f1) KiB"
