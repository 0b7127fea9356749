#!/bin/sh
# scripts/slurm_array.sh on a real single-node Slurm (Debian's slurmctld,
# slurmd and munge), started here with a private configuration, ports and
# munge socket, and stopped at the end: the job array's merged reports equal
# the unsharded run's byte for byte. Skips (77) when Slurm is not installed,
# when not root (the daemons run as root), or when the cluster does not come
# up within a minute; cli.slurm_array_merge_equals_whole still checks the
# script against a stand-in sbatch then.
# Usage: check_slurm_single_node.sh COSIM SCENARIO SLURM_ARRAY_SH WORKDIR
set -u
cosim=$1 scenario=$2 script=$3 work=$4
stem=$(basename "$scenario" .yaml)
skip() { echo "SKIP: $*"; exit 77; }
fail() { echo "FAIL: $*"; [ -f "$work/slurmctld.log" ] && tail -n 5 "$work/slurmctld.log"; exit 1; }
for tool in slurmctld slurmd munged sbatch squeue sinfo; do
  command -v "$tool" > /dev/null || skip "no $tool (Debian's slurmctld, slurmd, slurm-client and munge)"
done
[ "$(id -u)" = 0 ] || skip "the single-node cluster runs its daemons as root"
[ -r /etc/munge/munge.key ] || skip "no /etc/munge/munge.key"

rm -rf "$work" && mkdir -p "$work/state" "$work/spool" "$work/expected" || exit 1
work=$(cd "$work" && pwd)
node=cosimnode
# Ports from the process id, so two checkouts on one machine do not meet.
port=$((20000 + $$ % 20000))
cat > "$work/slurm.conf" <<EOF
ClusterName=cosimtest
SlurmctldHost=$(hostname -s)(127.0.0.1)
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
CredType=cred/munge
AuthInfo=socket=$work/munge.socket
StateSaveLocation=$work/state
SlurmdSpoolDir=$work/spool
SlurmctldPidFile=$work/slurmctld.pid
SlurmdPidFile=$work/slurmd.pid
SlurmctldPort=$port
SlurmdPort=$((port + 1))
SlurmctldLogFile=$work/slurmctld.log
SlurmdLogFile=$work/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SchedulerType=sched/builtin
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
MpiDefault=none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
ReturnToService=2
NodeName=$node NodeAddr=127.0.0.1 NodeHostname=$(hostname -s) CPUs=$(nproc) State=UNKNOWN
PartitionName=cosim Nodes=$node Default=YES MaxTime=INFINITE State=UP
EOF
export SLURM_CONF="$work/slurm.conf"

stop() {
  for pid_file in "$work/slurmd.pid" "$work/slurmctld.pid" "$work/munged.pid"; do
    [ -f "$pid_file" ] && kill "$(cat "$pid_file")" 2> /dev/null
  done
}
trap stop EXIT
munged --force --socket="$work/munge.socket" --pid-file="$work/munged.pid" \
  --log-file="$work/munged.log" --seed-file="$work/munged.seed" || skip "munged did not start"
slurmctld -c || skip "slurmctld did not start"
slurmd -N "$node" || skip "slurmd did not start"
up=""
for _ in $(seq 60); do
  if sinfo -h -N -o %t 2> /dev/null | grep -q idle; then up=1; break; fi
  sleep 1
done
[ -n "$up" ] || skip "the single-node Slurm did not come up within a minute: $(sinfo 2>&1 | tail -n 1)"

# The reports name their files: the whole run writes where the array will.
(cd "$work" && "$cosim" run "$scenario" --out "$work/out" --quiet > /dev/null)
cp "$work/out/$stem.json" "$work/out/$stem.junit.xml" "$work/expected/" || fail "no reports from the whole run"
rm -rf "$work/out"
COSIM="$cosim" bash "$script" "$scenario" 3 "$work/out" > "$work/submit.log" 2>&1 ||
  fail "slurm_array.sh: $(cat "$work/submit.log")"
done_jobs=""
for _ in $(seq 240); do
  if [ -z "$(squeue -h -o %i 2> /dev/null)" ]; then done_jobs=1; break; fi
  sleep 1
done
[ -n "$done_jobs" ] || fail "the job array and merge did not finish within 4 minutes: $(squeue 2>&1)"
for f in "$stem.json" "$stem.junit.xml"; do
  [ -f "$work/out/$f" ] || fail "no $f from the merge job: $(cat "$work"/out/slurm-merge-*.log 2>/dev/null)"
  cmp "$work/expected/$f" "$work/out/$f" || fail "$f from the Slurm job array differs from the whole run's"
done
tasks=$(ls "$work"/out/slurm-*_*.log 2> /dev/null | wc -l)
[ "$tasks" = 3 ] || fail "expected 3 array task logs, found $tasks"
echo "PASS: 3 Slurm array tasks + the dependent merge on a single-node cluster = the whole run"
