#!/bin/sh
# A Monte Carlo run whole and as 4 shards through GNU parallel, then merged:
# the merged JSON, JUnit and the runs' CSVs are byte-identical to the whole
# run's; a worst run re-run alone (--mc-run N) reproduces its CSV and its
# metrics to the byte; a missing or doubled shard is invalid input (exit 2).
# Usage: check_mc_shards.sh COSIM SCENARIO WORKDIR. Exit 77 (skipped) without GNU parallel.
set -u
cosim=$1 scenario=$2 work=$3
stem=$(basename "$scenario" .yaml)
if ! parallel --version 2>/dev/null | grep -q "GNU parallel"; then
  echo "SKIP: no GNU parallel (apt-get install parallel)"
  exit 77
fi
fail() { echo "FAIL: $*"; exit 1; }
rm -rf "$work" && mkdir -p "$work/whole" "$work/sharded" || exit 1

# Each in its own directory with the same --out, so the paths in the reports agree.
(cd "$work/whole" && "$cosim" run "$scenario" --out out --plot --quiet --jobs 1 > log)
whole_rc=$?
(cd "$work/sharded" &&
   parallel --halt now,fail=1 "'$cosim'" run "'$scenario'" --out shards/{} --shard {}/4 --quiet --jobs 1 ::: 1 2 3 4 > log &&
   "$cosim" merge shards/1 shards/2 shards/3 shards/4 --out out --plot > merge.log)
merged_rc=$?
[ "$whole_rc" = "$merged_rc" ] || fail "exit codes differ: whole $whole_rc, merged $merged_rc"
[ "$whole_rc" -le 1 ] || fail "whole run exited $whole_rc"
for f in "$stem.json" "$stem.junit.xml"; do
  cmp "$work/whole/out/$f" "$work/sharded/out/$f" || fail "$f differs between the whole and the merged run"
done
csvs=0
for f in "$work/whole/out/$stem"-mc*.csv; do
  cmp "$f" "$work/sharded/out/$(basename "$f")" || fail "$(basename "$f") differs"
  csvs=$((csvs + 1))
done
[ "$csvs" -ge 8 ] || fail "expected at least 8 runs' CSVs, got $csvs"
# The histograms (with python3-matplotlib): the same PNGs from the same JSON.
pngs=0
for f in "$work/whole/out/$stem".hist-*.png; do
  [ -e "$f" ] || break
  cmp "$f" "$work/sharded/out/$(basename "$f")" || fail "$(basename "$f") differs"
  pngs=$((pngs + 1))
done
if python3 -c "import matplotlib" 2>/dev/null; then
  [ "$pngs" -ge 3 ] || fail "expected a histogram per metric, got $pngs PNGs"
fi
grep -q '"monte_carlo"' "$work/whole/out/$stem.json" || fail "no monte_carlo section in the JSON"

# The worst run of the first check that names one, alone.
worst=$(python3 -c "import json,sys; print([c for c in json.load(open(sys.argv[1]))['monte_carlo']['checks'] if c['worst_runs']][0]['worst_runs'][0]['run'])" \
        "$work/whole/out/$stem.json") || fail "no worst run in the JSON"
label=$(python3 -c "import json,sys; print(json.load(open(sys.argv[1]))['monte_carlo']['run_draws'][int(sys.argv[2])-1]['label'])" \
        "$work/whole/out/$stem.json" "$worst")
(cd "$work/whole" && "$cosim" run "$scenario" --mc-run "$worst" --out single --quiet > single.log) || fail "--mc-run $worst failed"
cmp "$work/whole/out/$stem-$label.csv" "$work/whole/single/$stem-$label.csv" || fail "--mc-run $worst: CSV differs"
python3 - "$work/whole/out/$stem.json" "$work/whole/single/$stem.json" "$label" <<'PY' || fail "--mc-run $worst: metrics differ"
import json, sys
whole, single, label = json.load(open(sys.argv[1])), json.load(open(sys.argv[2])), sys.argv[3]
a = [r for r in whole["runs"] if r["label"] == label][0]
b = single["runs"][0]
assert b["label"] == label, b["label"]
for key in ("metrics", "expectations", "outcome", "simulated_s"):
    assert json.dumps(a[key]) == json.dumps(b[key]), key
assert whole["monte_carlo"]["run_draws"][int(label[2:]) - 1] == single["monte_carlo"]["run_draws"][0]
PY
# Each run's metrics block, as text, from the files themselves (not re-serialised).
block() { awk -v l="\"label\": \"$2\"" 'index($0, l) {on = 1} on && /"metrics"/ {m = 1} on && m {print} on && m && /^      }/ {exit}' "$1"; }
[ -n "$(block "$work/whole/out/$stem.json" "$label")" ] || fail "no metrics block for $label"
[ "$(block "$work/whole/out/$stem.json" "$label")" = "$(block "$work/whole/single/$stem.json" "$label")" ] ||
  fail "--mc-run $worst: the metrics' text differs"

# Shards missing or twice: exit 2, one line.
(cd "$work/sharded" && "$cosim" merge shards/1 shards/2 shards/3 --out bad > /dev/null 2> err)
rc=$?
[ "$rc" = 2 ] && grep -q "shard 4 of 4" "$work/sharded/err" || fail "a missing shard: exit $rc, $(cat "$work/sharded/err")"
(cd "$work/sharded" && "$cosim" merge shards/1 shards/1 shards/2 shards/3 shards/4 --out bad > /dev/null 2> err)
rc=$?
[ "$rc" = 2 ] && grep -q "each shard once" "$work/sharded/err" || fail "a doubled shard: exit $rc, $(cat "$work/sharded/err")"
echo "PASS: $csvs runs, $pngs histograms, merged from 4 shards = whole; run $worst alone = run $worst"
