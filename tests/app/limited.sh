#!/bin/sh
# Runs a command under resource limits, as a full disk or a small machine
# would impose them:  limited.sh -f 16 -v 1000000 -- command args...
# (-f: file size in 1 KiB blocks, a write past it fails with EFBIG instead
# of killing the process; -v: address space in KiB).
while [ "$1" != "--" ]; do
  ulimit "$1" "$2" || exit 99
  shift 2
done
shift
trap '' XFSZ
exec "$@"
