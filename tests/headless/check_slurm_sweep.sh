#!/usr/bin/env bash
# tools/slurm-sweep.sh on a real Slurm: starts a private one-node Slurm (munged, slurmctld,
# slurmd) in a scratch folder, with its own munge key and socket, its own slurm.conf and two free
# ports, so it cannot reach or disturb another Slurm on the machine; submits a small arm-2016
# sweep through the script (a job array and a dependent collect job) and checks the collected
# runs.csv and summary.csv equal the in-process sweep's, wall time left out. The daemons this
# script started are stopped on every exit, a failed one too.
# Exit 77 (skipped): not root, slurm-wlm or munge not installed, the arm data absent, or the
# daemons cannot start here (their logs are printed).
# Usage: check_slurm_sweep.sh CLI SHARED_DIR TOOLS_DIR
set -euo pipefail
cli=$(realpath "$1") shared=$(realpath -m "$2") tools=$(realpath "$3")
arm="$shared/datasets/arm-2016"
# How long the daemons may take to come up, and the sweep to finish, in seconds.
start_limit=20 sweep_limit=40

skip() {
  echo "SKIP: $*"
  exit 77
}

for file in training.csv structure.txt dev.csv dev-structure.txt; do
  [ -f "$arm/$file" ] || skip "$arm/$file is absent (the arm data lives beside the repository)"
done
for program in munged munge slurmctld slurmd sbatch squeue scontrol scancel sinfo; do
  command -v "$program" > /dev/null ||
    skip "$program is not installed (apt-get install slurm-wlm munge; .ci/deps.sh does)"
done
[ "$(id -u)" -eq 0 ] || skip "slurmd must run as root to start jobs; this runs as $(id -un)"

# A Slurm job or shell around this test must not steer the private cluster's sbatch.
while read -r name; do unset "$name"; done < <(compgen -e | grep -E '^(SLURM|SBATCH|SALLOC|SRUN)_' || true)

work=$(mktemp -d "${TMPDIR:-/tmp}/cocotte-slurm.XXXXXX")
# munged wants every user to be able to reach its socket's folder.
chmod 755 "$work"
mkdir -m 700 "$work/munge"
mkdir -m 755 "$work/socket"
mkdir "$work/state" "$work/spool" "$work/log"
daemons=() daemon_names=()

stop() {
  local status=$?
  trap - EXIT
  if [ ${#daemons[@]} -gt 0 ]; then
    # Jobs still queued or running (a failed check) are cancelled first, so that no slurmstepd
    # outlives its slurmd.
    if timeout 5 scancel --quiet --user="$(id -un)" 2> /dev/null; then
      for _ in $(seq 10); do
        [ -z "$(timeout 5 squeue -h -o %i 2> /dev/null)" ] && break
        sleep 0.5
      done
    fi
    local pid
    for ((i = ${#daemons[@]} - 1; i >= 0; i--)); do
      pid=${daemons[i]}
      kill "$pid" 2> /dev/null || continue
      for _ in $(seq 20); do
        kill -0 "$pid" 2> /dev/null || break
        sleep 0.25
      done
      kill -KILL "$pid" 2> /dev/null || true
      wait "$pid" 2> /dev/null || true
    done
  fi
  rm -rf "$work"
  exit "$status"
}
trap stop EXIT
trap 'exit 130' INT TERM

# The daemons' log files, and what they printed (munged's log; a fatal error before a log is open).
show_logs() {
  local log
  for log in "$work"/log/*; do
    [ -s "$log" ] || continue
    echo "--- $log (last lines)"
    tail -n 15 "$log" || true
  done
}

cannot_start() {
  show_logs
  skip "a one-node Slurm could not start here: $*"
}

# A TCP port nothing listens on (on 127.0.0.1, where the daemons talk), not in `taken`.
free_port() {
  local taken=${1:-} port
  for _ in $(seq 100); do
    port=$((20000 + RANDOM % 40000))
    [ "$port" = "$taken" ] && continue
    if ! (exec 3<> "/dev/tcp/127.0.0.1/$port") 2> /dev/null; then
      echo "$port"
      return 0
    fi
  done
  return 1
}

# munge: a fresh key, and its own socket, which slurm.conf's AuthInfo names. In the foreground
# munged logs to stderr only.
socket="$work/socket/munge.socket"
head -c 128 /dev/urandom > "$work/munge/munge.key"
chmod 400 "$work/munge/munge.key"
munged --foreground --socket="$socket" --key-file="$work/munge/munge.key" \
  --pid-file="$work/munge/munged.pid" --seed-file="$work/munge/munged.seed" \
  > "$work/log/munged.out" 2>&1 &
daemons+=($!) daemon_names+=(munged)
for _ in $(seq $((start_limit * 4))); do
  [ -S "$socket" ] && break
  kill -0 "${daemons[0]}" 2> /dev/null || cannot_start "munged exited"
  sleep 0.25
done
munge --socket="$socket" --no-input > /dev/null 2>&1 || cannot_start "munged does not answer"

# One node: this host as slurmd sees it (CPUs, sockets, memory), reached on 127.0.0.1.
node=$(uname -n)
node=${node%%.*}
node_line=$(slurmd -C 2> /dev/null | head -n 1)
case "$node_line" in
  NodeName=*) ;;
  *) cannot_start "slurmd -C printed no node line" ;;
esac
controller_port=$(free_port) || cannot_start "no free TCP port"
node_port=$(free_port "$controller_port") || cannot_start "no free TCP port"
export SLURM_CONF="$work/slurm.conf"
cat > "$SLURM_CONF" << EOF
ClusterName=cocotte-test
SlurmctldHost=$node(127.0.0.1)
SlurmctldPort=$controller_port
SlurmdPort=$node_port
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
CredType=cred/munge
AuthInfo=socket=$socket
StateSaveLocation=$work/state
SlurmdSpoolDir=$work/spool
SlurmctldPidFile=$work/slurmctld.pid
SlurmdPidFile=$work/slurmd.pid
SlurmctldLogFile=$work/log/slurmctld.log
SlurmdLogFile=$work/log/slurmd.log
# No cgroups: a container may have none to give.
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
MpiDefault=none
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
ReturnToService=2
# A collect job whose array failed is cancelled rather than left pending for ever.
DependencyParameters=kill_invalid_depend
# Start the next tasks as soon as earlier ones end, not up to 3 s later (the default delay).
SchedulerParameters=batch_sched_delay=0
NodeName=$node NodeAddr=127.0.0.1 ${node_line#NodeName=* } State=UNKNOWN
PartitionName=sweep Nodes=$node Default=YES MaxTime=INFINITE State=UP
EOF

slurmctld -D -f "$SLURM_CONF" > "$work/log/slurmctld.out" 2>&1 &
daemons+=($!) daemon_names+=(slurmctld)
slurmd -D -f "$SLURM_CONF" -N "$node" > "$work/log/slurmd.out" 2>&1 &
daemons+=($!) daemon_names+=(slurmd)
state=""
for _ in $(seq $((start_limit * 2))); do
  for ((i = 0; i < ${#daemons[@]}; i++)); do
    kill -0 "${daemons[i]}" 2> /dev/null || cannot_start "${daemon_names[i]} exited"
  done
  state=$(sinfo -h -n "$node" -o %T 2> /dev/null || true)
  [ "$state" = "idle" ] && break
  sleep 0.5
done
[ "$state" = "idle" ] || cannot_start "node $node is '${state:-unknown}' after ${start_limit} s, not idle"
echo "private Slurm $(sinfo -V | cut -d' ' -f2) up: node $node, ports $controller_port and $node_port"

# The sweep: in-process, then as jobs through tools/slurm-sweep.sh.
options=(--data "$arm/training.csv" --structure "$arm/structure.txt" --test "$arm/dev.csv"
  --test-structure "$arm/dev-structure.txt" --points "50,100" --repeats 2 --seed 3
  --baseline nearest-neighbour)
runs=8 # (the default variant + 1 baseline) x 2 sizes x 2 repeats
for mode in inline emit; do
  case $mode in
    inline) arguments=(--jobs 2 -o "$work/inline") ;;
    emit) arguments=(--emit-jobs "$work/jobs.txt" -o "$work/slurm") ;;
  esac
  "$cli" sweep "${options[@]}" "${arguments[@]}" > /dev/null 2> "$work/$mode.log" || {
    echo "FAIL: cocotte sweep ${arguments[*]}:" >&2
    cat "$work/$mode.log" >&2
    exit 1
  }
done
submitted=$(cd "$work" && bash "$tools/slurm-sweep.sh" "$work/jobs.txt" "$work/slurm" --time=0:05:00)
echo "$submitted"
array_id=$(sed -n 's/^submitted array job \([0-9]*\) .*/\1/p' <<< "$submitted")
collect_id=$(sed -n 's/.* collect job \([0-9]*\) .*/\1/p' <<< "$submitted")
if [ -z "$array_id" ] || [ -z "$collect_id" ]; then
  echo "FAIL: no job ids in the script's output" >&2
  exit 1
fi
grep -q "($runs runs)" <<< "$submitted" || {
  echo "FAIL: expected an array of $runs runs" >&2
  exit 1
}

job_state() { scontrol show job "$1" -o 2> /dev/null | sed -n 's/.*JobState=\([A-Z_]*\).*/\1/p'; }
started=$SECONDS
collect_state=""
while [ $((SECONDS - started)) -lt $sweep_limit ]; do
  collect_state=$(job_state "$collect_id")
  case "$collect_state" in
    PENDING | CONFIGURING | RUNNING | COMPLETING | "") sleep 0.5 ;;
    *) break ;;
  esac
done
if [ "$collect_state" != "COMPLETED" ]; then
  echo "FAIL: collect job $collect_id is '${collect_state:-unknown}' after $((SECONDS - started)) s" >&2
  # Each task that did not complete, with the end of its output.
  scontrol show job "$array_id" -o |
    sed -n 's/.* ArrayTaskId=\([0-9]*\) .* JobState=\([A-Z_]*\) .*/\1 \2/p' |
    while read -r task task_state; do
      [ "$task_state" = "COMPLETED" ] && continue
      echo "--- array task $task: $task_state; $work/slurm/slurm/${array_id}_$task.out:"
      tail -n 5 "$work/slurm/slurm/${array_id}_$task.out" 2> /dev/null || true
    done >&2
  show_logs >&2
  exit 1
fi
echo "array and collect done $((SECONDS - started)) s after submission"

# Every task ran as a task of the array (its own log), and every task completed.
for ((task = 1; task <= runs; task++)); do
  [ -f "$work/slurm/slurm/${array_id}_${task}.out" ] || {
    echo "FAIL: no log of array task $task" >&2
    exit 1
  }
done
task_states=$(scontrol show job "$array_id" -o | sed -n 's/.*JobState=\([A-Z_]*\).*/\1/p' | sort | uniq -c)
[ "$(echo "$task_states" | awk '{print $1, $2}')" = "$runs COMPLETED" ] || {
  echo "FAIL: array task states: $task_states" >&2
  exit 1
}

# runs.csv without its last column (wall_seconds), summary.csv without its last two
# (wall_seconds_mean and wall_seconds_sd).
without_wall() { sed -E "s/(,[^,]*){$2}\$//" "$1"; }
check_same() {
  local file=$1 columns=$2
  head -n 1 "$work/inline/$file" | grep -q ",wall_seconds[a-z_]*\$" || {
    echo "FAIL: $file no longer ends with its wall-time column(s)" >&2
    exit 1
  }
  if ! diff <(without_wall "$work/inline/$file" "$columns") \
    <(without_wall "$work/slurm/$file" "$columns"); then
    echo "FAIL: the Slurm sweep's $file differs from the in-process one's (lines < in-process)" >&2
    exit 1
  fi
}
check_same runs.csv 1
check_same summary.csv 2
[ "$(wc -l < "$work/slurm/runs.csv")" -eq $((runs + 1)) ] || {
  echo "FAIL: runs.csv holds $(($(wc -l < "$work/slurm/runs.csv") - 1)) runs, not $runs" >&2
  exit 1
}
[ -f "$work/slurm/curves.png" ] || {
  echo "FAIL: the collect job wrote no curves.png" >&2
  exit 1
}
echo "the Slurm array's runs.csv ($runs runs) and summary.csv equal the in-process sweep's"
