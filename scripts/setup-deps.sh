#!/usr/bin/env bash
# Installs the Debian packages the project builds with; prints nothing and
# touches nothing when they are all present already.
set -euo pipefail

packages=(
  cmake ninja-build pkg-config g++ make patch xz-utils dpkg-dev
  clang libfuzzer-14-dev
  gcc-avr avr-libc binutils-avr arduino-core-avr
  libelf-dev zlib1g-dev libeigen3-dev libboost-dev libboost-random-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  libyaml-cpp-dev libcli11-dev
  python3 python3-matplotlib ffmpeg gdb-avr
  chromium chromium-driver   # the live view's browser test (tests/live)
  parallel  # the sharded Monte Carlo test (tests/app: GNU parallel over 4 shards)
  slurmctld slurmd slurm-client  # the Slurm job-array test on a single-node cluster (tests/app)
)

missing=()
for p in "${packages[@]}"; do
  status=$(dpkg-query -W -f='${Status}' "$p" 2>/dev/null || true)
  [[ "$status" == "install ok installed" ]] || missing+=("$p")
done
[[ ${#missing[@]} -eq 0 ]] && exit 0

if [[ $(id -u) -ne 0 ]]; then
  echo "setup-deps: missing Debian packages (run as root to install): ${missing[*]}" >&2
  exit 1
fi
echo "setup-deps: installing ${missing[*]}"
export DEBIAN_FRONTEND=noninteractive
apt-get update -qq
apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
