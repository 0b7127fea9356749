#!/bin/sh
# scripts/slurm_array.sh against a stand-in `sbatch` that runs each array task
# (SLURM_ARRAY_TASK_ID) and the merge here, in order: the merged reports equal
# the unsharded run's byte for byte; --dry-run prints both sbatch commands.
# Usage: check_slurm_array.sh COSIM SCENARIO SLURM_ARRAY_SH WORKDIR
set -u
cosim=$1 scenario=$2 script=$3 work=$4
stem=$(basename "$scenario" .yaml)
fail() { echo "FAIL: $*"; exit 1; }
rm -rf "$work" && mkdir -p "$work/bin" "$work/expected" || exit 1
work=$(cd "$work" && pwd)
cat > "$work/bin/sbatch" <<'SH'
#!/bin/sh
array="" dir=. wrap=""
for a in "$@"; do
  case $a in
    --array=*) array=${a#--array=} ;;
    --chdir=*) dir=${a#--chdir=} ;;
    --wrap=*) wrap=${a#--wrap=} ;;
  esac
done
if [ -n "$array" ]; then
  for id in $(seq "${array%-*}" "${array#*-}"); do
    (cd "$dir" && SLURM_ARRAY_TASK_ID=$id sh -c "$wrap") > /dev/null || exit 1
  done
else
  (cd "$dir" && sh -c "$wrap") > /dev/null || exit 1
fi
echo 4242
SH
chmod +x "$work/bin/sbatch"

(cd "$work" && "$cosim" run "$scenario" --out "$work/out" --quiet > /dev/null)
cp "$work/out/$stem.json" "$work/out/$stem.junit.xml" "$work/expected/" || fail "no reports from the whole run"
rm -rf "$work/out"
PATH="$work/bin:$PATH" COSIM="$cosim" bash "$script" "$scenario" 3 "$work/out" > "$work/submit.log" 2>&1 ||
  fail "slurm_array.sh: $(cat "$work/submit.log")"
for f in "$stem.json" "$stem.junit.xml"; do
  cmp "$work/expected/$f" "$work/out/$f" || fail "$f from the job array differs from the whole run's"
done
dry=$(COSIM="$cosim" bash "$script" "$scenario" 3 "$work/dry" --dry-run) || fail "--dry-run failed"
echo "$dry" | grep -q -- "--array=1-3" || fail "--dry-run: no --array=1-3 in: $dry"
echo "$dry" | grep -q -- "--dependency=afterany:JOBID" || fail "--dry-run: no dependent merge in: $dry"
bash "$script" "$scenario" 0 "$work/bad" > /dev/null 2>&1 && fail "0 shards accepted"
echo "PASS: 3 array tasks + merge = the whole run"
