#!/bin/sh
# Interrupts a long `cosim run` and checks what it leaves:
#   check_interrupt.sh COSIM SCENARIO OUT SIGNAL EXPECT_RC [cosim args...]
# The signal goes once the run is under way (its first CSV row is on disk,
# or after 1 s for a run without one); then: exit EXPECT_RC (128 + signal),
# the JSON and JUnit written with outcome `interrupted` for every run, every
# CSV ending in a whole row, no .partial file anywhere in OUT.
set -u
cosim=$1 scenario=$2 out=$3 signal=$4 expect_rc=$5
shift 5
fail() { echo "FAIL: $*" >&2; exit 1; }

rm -rf "$out"
"$cosim" run "$scenario" --out "$out" --quiet "$@" >"$out.stdout" 2>&1 &
pid=$!
# Wait for a CSV row (header + one line) in a partial file: the run has started.
tries=0
while :; do
  started=no
  for f in "$out"/*.csv.partial; do
    [ -f "$f" ] && [ "$(head -c 4096 "$f" | wc -l)" -ge 2 ] && started=yes
  done
  [ $started = yes ] && break
  tries=$((tries + 1))
  [ $tries -gt 600 ] && { kill -9 $pid; fail "no CSV row after 60 s"; }
  kill -0 $pid 2>/dev/null || { cat "$out.stdout"; fail "cosim ended before it was interrupted"; }
  sleep 0.1
done
start=$(date +%s)
kill -s "$signal" $pid
wait $pid
rc=$?
took=$(( $(date +%s) - start ))
cat "$out.stdout"
[ "$rc" = "$expect_rc" ] || fail "exit $rc, expected $expect_rc"
[ $took -le 10 ] || fail "took $took s to stop after the signal"

partials=$(find "$out" -name '*.partial')
[ -z "$partials" ] || fail "partial files left: $partials"
stem=$(basename "$scenario" .yaml)
json="$out/$stem.json"
junit="$out/$stem.junit.xml"
[ -f "$json" ] || fail "no $json"
[ -f "$junit" ] || fail "no $junit"
python3 -c 'import json, sys
d = json.load(open(sys.argv[1]))
outcomes = [r["outcome"] for r in d["runs"]]
assert outcomes and all(o == "interrupted" for o in outcomes), outcomes' "$json" || fail "$json: not valid JSON with every run interrupted"
grep -q '<error type="interrupted"' "$junit" || fail "$junit has no interrupted error"
for csv in "$out"/*.csv; do
  [ -f "$csv" ] || continue
  [ "$(tail -c 1 "$csv" | od -An -c | tr -d ' ')" = '\n' ] || fail "$csv does not end with a newline"
  python3 -c 'import sys
rows = open(sys.argv[1]).read().splitlines()
assert len(rows) >= 2, "no rows"
width = rows[0].count(",")
assert all(r.count(",") == width for r in rows[1:]), "a row is cut"
float(rows[-1].split(",")[0])' "$csv" || fail "$csv: a row is not whole"
done
echo "stopped by $signal in $took s, exit $rc"
