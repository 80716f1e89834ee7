#!/usr/bin/env bash
# Runs a small fleet through a real batch engine and checks that the merged table equals
# the one of a single unsharded run, and that the worn joints are flagged.
#
#   tests/fleet/engine_test.sh FRICTUNE [slurm|parallel|auto]
#
# slurm: starts a private single-node Slurm cluster on this machine (munged, slurmctld and
#   slurmd on localhost, all state in a temporary folder; needs root and Debian's
#   slurm-wlm and munge), submits the fleet as a job array with sbatch --array and
#   --shard auto, merges, and stops every daemon it started.
# parallel: the same shards through GNU parallel.
# auto (the default): slurm when it can run here, else parallel.
set -euo pipefail

frictune=$(realpath "$1")
engine=${2:-${FRICTUNE_FLEET_ENGINE:-auto}}
shards=4
joints=24
work=$(mktemp -d "${TMPDIR:-/tmp}/frictune_fleet_engine.XXXXXX")
daemons=()

cleanup() {
  local pid
  for pid in "${daemons[@]}"; do kill "$pid" 2>/dev/null || true; done
  for pid in "${daemons[@]}"; do
    for _ in $(seq 50); do kill -0 "$pid" 2>/dev/null || break; sleep 0.1; done
    kill -9 "$pid" 2>/dev/null || true
  done
  [ -n "${FRICTUNE_KEEP_ENGINE_FOLDER:-}" ] || rm -rf "$work"
}
trap cleanup EXIT

fail() {
  echo "engine test: $*" >&2
  exit 1
}

slurm_available() {
  [ "$(id -u)" -eq 0 ] && command -v sbatch >/dev/null && command -v slurmctld >/dev/null &&
    command -v slurmd >/dev/null && command -v munged >/dev/null
}

if [ "$engine" = auto ]; then
  if slurm_available; then engine=slurm; else engine=parallel; fi
fi

# The fleet: last year's logs identified into references, this year's logs with every
# fourth joint worn (Coulomb and viscous terms 25 % up).
cd "$work"
mkdir before now
echo "joint,data" >before.csv
echo "joint,data,reference,robot" >now.csv
for j in $(seq 0 $((joints - 1))); do
  id=$(printf 'j%03d' "$j")
  scale=$(awk -v j="$j" 'BEGIN { printf "%.4f", 0.8 + 0.4 * ((j * 37) % 100) / 100 }')
  wear=1.0
  [ $((j % 4)) -eq 0 ] && wear=1.25
  awk -v s="$scale" -v w="$wear" 'BEGIN {
    printf "{\"Fc_pos\": %.6f, \"Fs_pos\": %.6f, \"vs_pos\": 0.366, \"sigma_pos\": %.6f,", \
      7.2401 * s, 6.0127 * s, 0.9460 * s
    printf " \"Fc_neg\": %.6f, \"Fs_neg\": %.6f, \"vs_neg\": 1.2681, \"sigma_neg\": %.6f}\n", \
      0.3102 * s, 6.2149 * s, 1.7982 * s }' >"before/$id.json"
  awk -v s="$scale" -v w="$wear" 'BEGIN {
    printf "{\"Fc_pos\": %.6f, \"Fs_pos\": %.6f, \"vs_pos\": 0.366, \"sigma_pos\": %.6f,", \
      7.2401 * s * w, 6.0127 * s, 0.9460 * s * w
    printf " \"Fc_neg\": %.6f, \"Fs_neg\": %.6f, \"vs_neg\": 1.2681, \"sigma_neg\": %.6f}\n", \
      0.3102 * s * w, 6.2149 * s, 1.7982 * s * w }' >"now/$id.json"
  "$frictune" generate --params "before/$id.json" --noise 0.02 --seed $((1000 + j)) \
    -o "before/$id.csv" >/dev/null
  "$frictune" generate --params "now/$id.json" --noise 0.02 --seed $((5000 + j)) \
    -o "now/$id.csv" >/dev/null
  echo "$id,before/$id.csv" >>before.csv
  echo "$id,now/$id.csv,references/$id.json,r$((j / 6))" >>now.csv
done
"$frictune" batch before.csv --out references --method separable --quiet >/dev/null

start_slurm() {
  local node port
  node=$(hostname -s)
  port=$((20000 + $$ % 20000))
  mkdir -p munge state spool logs
  dd if=/dev/urandom of=munge/munge.key bs=1024 count=1 status=none
  chmod 400 munge/munge.key
  munged --force --foreground --key-file="$work/munge/munge.key" \
    --socket="$work/munge/munge.socket" --pid-file="$work/munge/munged.pid" \
    --log-file="$work/munge/munged.log" --seed-file="$work/munge/munged.seed" \
    >>logs/daemons.log 2>&1 &
  daemons+=($!)
  cat >slurm.conf <<CONF
ClusterName=frictune-fleet-test
SlurmctldHost=$node(127.0.0.1)
SlurmUser=root
SlurmdUser=root
SlurmctldPort=$port
SlurmdPort=$((port + 1))
AuthType=auth/munge
AuthInfo=socket=$work/munge/munge.socket
CredType=cred/munge
StateSaveLocation=$work/state
SlurmdSpoolDir=$work/spool
SlurmctldPidFile=$work/state/slurmctld.pid
SlurmdPidFile=$work/spool/slurmd.pid
SlurmctldLogFile=$work/logs/slurmctld.log
SlurmdLogFile=$work/logs/slurmd.log
MailProg=/bin/true
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SchedulerType=sched/builtin
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
MpiDefault=none
ReturnToService=2
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
NodeName=$node NodeAddr=127.0.0.1 CPUs=$(nproc) State=UNKNOWN
PartitionName=fleet Nodes=$node Default=YES MaxTime=INFINITE State=UP
CONF
  export SLURM_CONF=$work/slurm.conf
  for _ in $(seq 50); do [ -S munge/munge.socket ] && break; sleep 0.1; done
  slurmctld -D -i >>logs/daemons.log 2>&1 &
  daemons+=($!)
  slurmd -D >>logs/daemons.log 2>&1 &
  daemons+=($!)
  for _ in $(seq 300); do
    [ "$(sinfo -h -o %T 2>/dev/null)" = idle ] && return 0
    sleep 0.1
  done
  cat logs/daemons.log logs/slurmctld.log logs/slurmd.log >&2 || true
  fail "the single-node Slurm did not come up (logs above)"
}

if [ "$engine" = slurm ]; then
  start_slurm
  cat >fleet.sbatch <<JOB
#!/bin/bash
#SBATCH --job-name=frictune-fleet
#SBATCH --array=0-$((shards - 1))
#SBATCH --cpus-per-task=1
#SBATCH --output=$work/logs/fleet_%A_%a.out
echo "array job \$SLURM_ARRAY_JOB_ID task \$SLURM_ARRAY_TASK_ID (IDs \$SLURM_ARRAY_TASK_MIN-\$SLURM_ARRAY_TASK_MAX) on \$(hostname)"
"$frictune" batch "$work/now.csv" --out "$work/sharded" --shard auto --jobs 1 \\
  --method separable
JOB
  echo "single-node Slurm: $(sinfo --version), node $(sinfo -h -o '%N %c CPUs %T')"
  sbatch --wait fleet.sbatch
  for log in logs/fleet_*.out; do echo "== $log"; cat "$log"; done
elif [ "$engine" = parallel ]; then
  command -v parallel >/dev/null || fail "GNU parallel is not installed (scripts/setup)"
  parallel --will-cite --halt now,fail=1 -j "$shards" \
    "$frictune" batch now.csv --out sharded --shard {}/"$shards" --jobs 1 --method separable \
    ::: $(seq 0 $((shards - 1)))
else
  fail "unknown engine '$engine' (expected slurm, parallel or auto)"
fi

"$frictune" batch now.csv --out whole --method separable --quiet >/dev/null
"$frictune" merge sharded --json sharded.json --csv sharded.csv
"$frictune" merge whole --json whole.json --csv whole.csv >/dev/null
cmp sharded.json whole.json || fail "$engine: the sharded merge differs from the unsharded one"
cmp sharded.csv whole.csv || fail "$engine: the sharded CSV differs from the unsharded one"
flagged=$(grep -c '^j[0-9]*,true,' sharded.csv || true)
worn_flagged=$(awk -F, '/^j[0-9]+,true,/ { if (substr($1, 2) % 4 == 0) n++ } END { print n + 0 }' sharded.csv)
[ "$worn_flagged" -eq $((joints / 4)) ] || fail "$engine: $worn_flagged of $((joints / 4)) worn joints flagged"
[ "$flagged" -eq "$worn_flagged" ] || fail "$engine: $((flagged - worn_flagged)) unworn joints flagged"
echo "engine test ($engine): $joints joints in $shards shards merged to the unsharded table; $worn_flagged of $((joints / 4)) worn joints flagged, none of the others"
