#!/bin/bash
# The Slurm job array for real: starts munged, slurmctld and slurmd on localhost (no
# systemd, no cgroups; everything in a temporary folder, ports of its own), submits a
# sweep as a 3-task array with scripts/slurm/sweep.sbatch, waits by polling squeue,
# merges the shards and compares with the same sweep run unsharded. The daemons are
# stopped by their pid files and the folder removed on any exit, failure included.
#
#   slurm_array_test.sh HRIBENCH SOURCE_DIR
#
# Fails (never skips) when Slurm or munge is missing or does not come up: a cluster test
# that passes without a cluster would prove nothing. Logs are printed on failure.
set -euo pipefail

hribench=$(realpath "$1")
src=$(realpath "$2")
sweep=$src/tests/sweep/data/small.yaml
tasks=3

fail() {
  echo "slurm_array_test: FAIL: $*" >&2
  exit 1
}
for tool in munged slurmctld slurmd sbatch squeue sinfo scontrol; do
  command -v "$tool" >/dev/null || fail "$tool not found; install slurmctld slurmd slurm-client munge (scripts/install-deps)"
done

work=$(mktemp -d "${TMPDIR:-/tmp}/hribench-slurm.XXXXXX")
# the munge and slurm users must reach their files
chmod 755 "$work"
started=()
cleanup() {
  local status=$?
  set +e
  for pidfile in "$work/slurmd.pid" "$work/slurmctld.pid" "$work/munge/munged.pid"; do
    [[ -s $pidfile ]] || continue
    pid=$(cat "$pidfile")
    kill "$pid" 2>/dev/null
    for _ in $(seq 50); do
      kill -0 "$pid" 2>/dev/null || break
      sleep 0.1
    done
    kill -9 "$pid" 2>/dev/null
  done
  if ((status != 0)); then
    for log in "$work"/*.log "$work"/munge/munged.log "$work"/out/slurm-*.out; do
      [[ -f $log ]] || continue
      echo "----- $log" >&2
      tail -n 40 "$log" >&2
    done
  fi
  rm -rf "$work"
  exit "$status"
}
trap cleanup EXIT
trap 'exit 130' INT TERM

# munge: its own key and socket; as the munge user when we are root (munged refuses root)
me=$(id -un)
mkdir -p "$work/munge" "$work/munge-run"
if [[ $(id -u) -eq 0 ]]; then
  id munge >/dev/null 2>&1 || fail "no munge user (install the munge package)"
  munge_user=munge
else
  munge_user=$me
fi
dd if=/dev/urandom of="$work/munge/munge.key" bs=1024 count=1 status=none
chown -R "$munge_user" "$work/munge" "$work/munge-run"
chmod 700 "$work/munge"
chmod 755 "$work/munge-run"
chmod 400 "$work/munge/munge.key"
# munged wants the socket's folder open to all, and its key's closed
socket=$work/munge-run/munge.socket
munged_args=(--socket="$socket" --key-file="$work/munge/munge.key"
  --pid-file="$work/munge/munged.pid" --log-file="$work/munge/munged.log"
  --seed-file="$work/munge/munged.seed")
if [[ $munge_user != "$me" ]]; then
  runuser -u "$munge_user" -- munged "${munged_args[@]}" || fail "munged did not start"
else
  munged "${munged_args[@]}" || fail "munged did not start"
fi

# ports of our own, away from a real cluster's 6817/6818
base=$((20000 + ($$ % 20000)))
host=$(hostname -s)
cpus=$(nproc)
mkdir -p "$work/state" "$work/spool" "$work/out"
cat >"$work/slurm.conf" <<CONF
ClusterName=hribenchci
SlurmctldHost=$host(127.0.0.1)
SlurmctldPort=$base
SlurmdPort=$((base + 1))
SlurmUser=$me
SlurmdUser=$me
AuthType=auth/munge
CredType=cred/munge
AuthInfo=socket=$socket
StateSaveLocation=$work/state
SlurmdSpoolDir=$work/spool
SlurmctldPidFile=$work/slurmctld.pid
SlurmdPidFile=$work/slurmd.pid
SlurmctldLogFile=$work/slurmctld.log
SlurmdLogFile=$work/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
JobCompType=jobcomp/none
MailProg=/bin/true
SchedulerType=sched/builtin
SchedulerParameters=batch_sched_delay=0,sched_min_interval=0
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
ReturnToService=2
MinJobAge=600
NodeName=$host NodeAddr=127.0.0.1 CPUs=$cpus State=UNKNOWN
PartitionName=ci Nodes=$host Default=YES MaxTime=INFINITE State=UP
CONF
export SLURM_CONF=$work/slurm.conf

slurmctld -i || fail "slurmctld did not start"
slurmd -N "$host" || fail "slurmd did not start"

# wait for the node to come up idle
for i in $(seq 100); do
  state=$(sinfo -h -n "$host" -o %t 2>/dev/null || true)
  [[ $state == idle ]] && break
  ((i == 100)) && fail "the node did not come up (state '${state}')"
  sleep 0.2
done

export HRIBENCH=$hribench
job=$(sbatch --parsable --array=1-$tasks --cpus-per-task=1 --chdir="$work/out" \
  --output="$work/out/slurm-%A_%a.out" "$src/scripts/slurm/sweep.sbatch" "$sweep" "$work/out") ||
  fail "sbatch refused the job"
job=${job%%;*}
echo "slurm_array_test: submitted array job $job ($tasks tasks)"

# squeue answers at once; sbatch --wait polls about every 10 s
for i in $(seq 600); do
  [[ -z $(squeue -h -j "$job" -o %i 2>/dev/null) ]] && break
  ((i == 600)) && fail "the array did not finish in 120 s"
  sleep 0.2
done
for k in $(seq $tasks); do
  info=$(scontrol show job "${job}_$k" 2>/dev/null || true)
  [[ $info == *"JobState=COMPLETED"* && $info == *"ExitCode=0:0"* ]] ||
    fail "task $k did not complete: $(echo "$info" | grep -o 'JobState=[A-Z]* .*ExitCode=[0-9:]*' || echo no record)"
done

"$hribench" merge "$work"/out/shard-*-of-$tasks --out "$work/merged"
"$hribench" sweep "$sweep" --out "$work/whole" --jobs 2 >/dev/null
for f in results.csv sweep.expanded.yaml report.md stats.csv paired.csv; do
  cmp "$work/whole/$f" "$work/merged/$f" || fail "merged $f differs from the unsharded sweep's"
done
rows=$(($(wc -l <"$work/merged/results.csv") - 1))
((rows == 36)) || fail "expected 36 runs, merged $rows"
echo "slurm_array_test: $tasks shards from Slurm merged into the unsharded results ($rows runs)"
