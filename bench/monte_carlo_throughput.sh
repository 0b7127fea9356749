#!/usr/bin/env bash
# Monte Carlo throughput on this machine's cores, as ratios of one run's time
# measured in the same script: N runs with --jobs 1, with --jobs 2, and as 4
# shards through GNU parallel plus `cosim merge`. "One run" is the median of
# the runs' own wall times in the --jobs 1 batch: a process run alone
# (--mc-run 1, also printed) is slower on a machine whose cores speed up under
# sustained load. The three reports must agree (modulo their output
# directory) or the script fails.
# Usage: bench/monte_carlo_throughput.sh COSIM SCENARIO RUNS [WORKDIR]
#   e.g. COSIM_FIRMWARE_DIR=build/firmware bench/monte_carlo_throughput.sh \
#        build/cosim/app/cosim scenarios/firmware/monte_carlo_rig.yaml 100
set -euo pipefail
cosim=$(realpath "$1") runs=$3 work=${4:-$(mktemp -d)}
stem=$(basename "$2" .yaml)
mkdir -p "$work" && cd "$work"
sed -E "s/^(  runs: )[0-9]+/\1$runs/" "$(realpath -m "$OLDPWD/$2")" > "$stem.yaml"
grep -q "^  runs: $runs\$" "$stem.yaml" || { echo "no monte_carlo runs: line in $2" >&2; exit 2; }
rm -rf one j1 j2 shards merged
now() { date +%s.%N; }
single=()
time_one() { local s; s=$(now); "$cosim" run "$stem.yaml" --mc-run 1 --out one --quiet > /dev/null; single+=("$(echo "$(now) - $s" | bc)"); }
timed() { local s; s=$(now); "$@" > /dev/null; echo "$(now) - $s" | bc; }
echo "load average before: $(cut -d' ' -f1-3 /proc/loadavg), $(nproc) cores"
time_one
s=$(now)
"$cosim" run "$stem.yaml" --out j1 --jobs 1 > j1.log || true
t_j1=$(echo "$(now) - $s" | bc)
time_one; t_j2=$(timed "$cosim" run "$stem.yaml" --out j2 --jobs 2 --quiet || true)
time_one
s=$(now)
parallel --halt now,fail=1 "$cosim" run "$stem.yaml" --out shards/{} --shard {}/4 --quiet --jobs 1 ::: 1 2 3 4 > /dev/null
"$cosim" merge shards/1 shards/2 shards/3 shards/4 --out merged > /dev/null || true
t_par=$(echo "$(now) - $s" | bc)
time_one
median() { sort -g | awk '{a[NR] = $1} END {print (a[int((NR + 1) / 2)] + a[int(NR / 2) + 1]) / 2}'; }
t1=$(awk '$1 == "wall" {print $2}' j1.log | median)
t_alone=$(printf '%s\n' "${single[@]}" | median)
for d in j2 merged; do
  for f in "$stem.json" "$stem.junit.xml"; do
    cmp -s <(sed "s#\"j1/#\"OUT/#" "j1/$f") <(sed "s#\"$d/#\"OUT/#" "$d/$f") || { echo "FAIL: $d/$f differs from j1/$f" >&2; exit 1; }
  done
done
report() { awk -v n="$runs" -v t="$2" -v t1="$t1" -v what="$1" \
  'BEGIN {printf "%-34s %7.2f s  %5.2f runs/s  %4.2fx one run back to back\n", what, t, n / t, n * t1 / t}'; }
echo "one run (median of the --jobs 1 runs' wall): ${t1} s; a process alone (--mc-run 1, median of ${#single[@]}): ${t_alone} s"
report "--jobs 1, $runs runs" "$t_j1"
report "--jobs 2, $runs runs" "$t_j2"
report "4 shards (parallel) + merge" "$t_par"
echo "reports of the three identical (modulo the output directory); load average after: $(cut -d' ' -f1-3 /proc/loadavg)"
