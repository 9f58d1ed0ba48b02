#!/usr/bin/env bash
# contrib/slurm/sweep.sbatch, tested two ways; both merge the parts and compare the merged
# sweep.csv with the unsharded sweep's, byte for byte; then remove one part, run it again as
# an array of that one task (as after a failed task), and merge and compare once more.
#
#   sweep_array_test.sh script FPISIM SBATCH   the script's own logic without Slurm: run as 4
#                                              array tasks numbered 0-3 would run it, and as
#                                              the array of only task 2
#   sweep_array_test.sh slurm FPISIM SBATCH    a single-node Slurm started here (munged,
#                                              slurmctld and slurmd for localhost, everything in
#                                              a temporary directory, stopped at the end),
#                                              the script submitted as an array of 4 tasks
#
# Exit status 77 (skipped) when Slurm or munge is not installed or the test is not root
# (slurmd starts jobs as their user).
set -euo pipefail
mode=$1
fpisim=$(realpath "$2")
sbatch_script=$(realpath "$3")
tasks=4
sweep=(--set duration_s=0.5 --sweep buffer_length=3:7:1 --sweep controller.lambda_a=0.5,0.9,1
       --sweep noise_amplitude=0,0.02)

work=$(mktemp -d "${TMPDIR:-/tmp}/fpi-slurm-test.XXXXXX")
pids=()
cleanup() {
  status=$?
  if [ ${#pids[@]} -gt 0 ]; then
    [ -n "${SLURM_CONF:-}" ] && scancel --full --quiet --user=root 2>/dev/null || true
    kill "${pids[@]}" 2>/dev/null || true
    for p in "${pids[@]}"; do
      for _ in $(seq 50); do kill -0 "$p" 2>/dev/null || break; sleep 0.1; done
      kill -9 "$p" 2>/dev/null || true
    done
  fi
  if [ $status -ne 0 ] && [ $status -ne 77 ]; then
    for log in "$work"/*.log "$work"/out/*; do
      [ -f "$log" ] && { echo "---- $log"; tail -n 30 "$log"; }
    done
  fi
  rm -rf "$work"
  exit $status
}
trap cleanup EXIT

"$fpisim" --headless "${sweep[@]}" --formats csv --out "$work/unsharded" >/dev/null

# As Slurm sets them for task ID of the array FIRST-LAST.
run_task() {  # ID FIRST LAST
  SLURM_ARRAY_TASK_ID=$1 SLURM_ARRAY_TASK_MIN=$2 SLURM_ARRAY_TASK_MAX=$3 SLURM_ARRAY_TASK_STEP=1 \
    SLURM_ARRAY_TASK_COUNT=$(($3 - $2 + 1)) FPISIM="$fpisim" bash "$sbatch_script" $tasks "$work/parts" "${sweep[@]}" \
    >/dev/null
}
merge_and_compare() {
  ls "$work/parts"
  rm -rf "$work/merged"
  "$fpisim" --merge-sweep "$work/parts" --formats csv --out "$work/merged"
  cmp "$work/unsharded/sweep.csv" "$work/merged/sweep.csv"
  echo "the merged sweep.csv of $tasks parts equals the unsharded one ($(($(wc -l <"$work/merged/sweep.csv") - 1)) rows)"
}
expect_parts() {
  local want="" k
  for k in $(seq 0 $((tasks - 1))); do want+="sweep.part-$k-of-$tasks.csv"$'\n'; done
  [ "$(ls "$work/parts")"$'\n' = "$want" ] || { echo "the parts are not those of $tasks tasks:"; ls "$work/parts"; exit 1; }
}

if [ "$mode" = script ]; then
  for id in $(seq 0 $((tasks - 1))); do run_task "$id" 0 $((tasks - 1)); done
  expect_parts
  merge_and_compare
  # A task that failed, run again alone: the array of index 2 only.
  rm "$work/parts/sweep.part-2-of-$tasks.csv"
  run_task 2 2 2
  expect_parts
  merge_and_compare
  # Refused: no N, an N that is not a number, a task beyond N.
  for bad in "x" "0" "-1"; do
    if SLURM_ARRAY_TASK_ID=0 FPISIM="$fpisim" bash "$sbatch_script" "$bad" "$work/bad" "${sweep[@]}" 2>"$work/err.log"; then
      echo "N = '$bad' was accepted"; exit 1
    fi
    grep -q "number of parts" "$work/err.log" || { cat "$work/err.log"; exit 1; }
  done
  if SLURM_ARRAY_TASK_ID=4 FPISIM="$fpisim" bash "$sbatch_script" $tasks "$work/bad" "${sweep[@]}" 2>"$work/err.log"; then
    echo "task 4 of 4 parts was accepted"; exit 1
  fi
  grep -q "not a part of 4" "$work/err.log" || { cat "$work/err.log"; exit 1; }
  [ ! -e "$work/bad" ] || { echo "a refused task wrote $work/bad"; exit 1; }
  exit 0
else
  for tool in munged slurmctld slurmd sbatch sinfo scancel; do
    command -v "$tool" >/dev/null || { echo "$tool is not installed (Debian: slurm-wlm, munge): skipped"; exit 77; }
  done
  [ "$(id -u)" -eq 0 ] || { echo "slurmd needs root: skipped"; exit 77; }
  chmod 755 "$work"  # munged wants its socket's directory searchable by all
  head -c 1024 /dev/urandom >"$work/munge.key"
  chmod 400 "$work/munge.key"
  # Every daemon in the foreground, a child of this script: none outlives it, even when killed.
  munged --foreground --socket="$work/munge.sock" --key-file="$work/munge.key" --pid-file="$work/munged.pid" \
    --log-file="$work/munged.log" --seed-file="$work/munge.seed" &
  pids+=($!)
  for _ in $(seq 100); do [ -S "$work/munge.sock" ] && break; sleep 0.1; done

  # Two free ports of the loopback interface for slurmctld and slurmd.
  read -r ctld_port slurmd_port < <("${PYTHON:-python3}" -c '
import socket
socks = [socket.socket() for _ in range(2)]
for s in socks: s.bind(("127.0.0.1", 0))
print(*[s.getsockname()[1] for s in socks])')
  mkdir -p "$work/state" "$work/spool" "$work/out"
  : >"$work/plugstack.conf"
  cat >"$work/slurm.conf" <<EOF
ClusterName=fpitest
SlurmctldHost=localhost
SlurmctldPort=$ctld_port
SlurmdPort=$slurmd_port
AuthType=auth/munge
CredType=cred/munge
AuthInfo=socket=$work/munge.sock
SlurmUser=root
SlurmdUser=root
StateSaveLocation=$work/state
SlurmdSpoolDir=$work/spool
SlurmctldPidFile=$work/slurmctld.pid
SlurmdPidFile=$work/slurmd.pid
SlurmctldLogFile=$work/slurmctld.log
SlurmdLogFile=$work/slurmd.log
PlugStackConfig=$work/plugstack.conf
MailProg=/bin/true
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
MpiDefault=none
SwitchType=switch/none
ReturnToService=2
NodeName=localhost NodeAddr=127.0.0.1 CPUs=$(nproc) State=UNKNOWN
PartitionName=test Nodes=localhost Default=YES MaxTime=INFINITE State=UP
EOF
  export SLURM_CONF="$work/slurm.conf"
  slurmctld -D -i -f "$SLURM_CONF" >"$work/slurmctld.out.log" 2>&1 &
  pids+=($!)
  slurmd -D -N localhost -f "$SLURM_CONF" >"$work/slurmd.out.log" 2>&1 &
  pids+=($!)
  for _ in $(seq 120); do
    [ "$(sinfo -h -n localhost -o %T 2>/dev/null)" = idle ] && break
    sleep 0.5
  done
  [ "$(sinfo -h -n localhost -o %T 2>/dev/null)" = idle ] || { echo "the node did not become idle"; sinfo || true; exit 1; }

  FPISIM="$fpisim" timeout 300 sbatch --wait --quiet --array=0-$((tasks - 1)) --chdir="$work" \
    --output="$work/out/task-%a.log" "$sbatch_script" $tasks "$work/parts" "${sweep[@]}"
  expect_parts
  merge_and_compare
  # A task that failed, submitted again alone: the array of index 2 only.
  rm "$work/parts/sweep.part-2-of-$tasks.csv"
  FPISIM="$fpisim" timeout 300 sbatch --wait --quiet --array=2 --chdir="$work" \
    --output="$work/out/rerun-%a.log" "$sbatch_script" $tasks "$work/parts" "${sweep[@]}"
  expect_parts
  merge_and_compare
fi
