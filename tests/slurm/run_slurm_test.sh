#!/usr/bin/env bash
# A sweep split over a real Slurm job array must equal the same sweep run in one piece.
#
# Starts a private one-node Slurm cluster on this machine (no systemd: munged as user munge,
# slurmctld and slurmd in the foreground, every state file in a temporary folder), submits a
# 3-shard job array, kills shard 2 mid-run (scancel -s KILL) and resubmits it (every task passes
# --resume), merges the shards with `swarmbox sweep --merge`, and compares the merged results.csv
# run by run with an unsharded sweep. Then runs the job script of docs/sweeps.md (the one the
# README shows) with a shard that fails twice (full disk, then interrupted) and checks that it
# requeues itself and that its merge equals the same unsharded sweep. Stops the daemons it
# started, by pid, on every exit. Every wait is bounded.
#
#   tests/slurm/run_slurm_test.sh [path/to/swarmbox]
#
# Exit 0 = pass, 1 = fail, 77 = skipped (Slurm/munge not installed or not root; with
# SWARMBOX_REQUIRE_SLURM=1, as in CI, those fail). Installs nothing: `SWARMBOX_WITH_SLURM=1
# scripts/install-deps.sh` does.
set -euo pipefail

exe=$(readlink -f "${1:-build/app/swarmbox}")
skip() {
  # CI sets SWARMBOX_REQUIRE_SLURM=1: there a missing Slurm is a failure, not a skip.
  if [ "${SWARMBOX_REQUIRE_SLURM:-0}" = 1 ]; then echo "slurm test: FAIL (required): $*"; exit 1; fi
  echo "slurm test: SKIP: $*"; exit 77
}
fail() { echo "slurm test: FAIL: $*" >&2; exit 1; }
log() { echo "slurm test: $*"; }

for tool in munged mungekey slurmctld slurmd sbatch sinfo scontrol setpriv; do
  command -v "$tool" >/dev/null || skip "$tool not installed (SWARMBOX_WITH_SLURM=1 scripts/install-deps.sh)"
done
[ "$(id -u)" -eq 0 ] || skip "needs root (SlurmUser=root, munged started as user munge)"
[ -x "$exe" ] || fail "no swarmbox binary at $exe"

# 24 runs of 1000 s, 8 per shard: a shard runs for seconds, long enough to be killed mid-run.
sweep_args=(paper/fig3 --set physics=kinematic --set duration=1000 --param controller.c=4,8
  --param controller.u_d=0.25:0.75:0.25 --seeds 4 -q)
total=24
per_shard=8

work=$(mktemp -d /tmp/swarmbox-slurm.XXXXXX)
chmod 0711 "$work"  # munged (user munge) must reach its own folder inside
pids=()
cleanup() {
  local status=$?
  set +e
  for ((i = ${#pids[@]} - 1; i >= 0; i--)); do kill -TERM "${pids[i]}" 2>/dev/null; done
  for pid in "${pids[@]}"; do
    for _ in $(seq 50); do kill -0 "$pid" 2>/dev/null || break; sleep 0.1; done
    kill -KILL "$pid" 2>/dev/null
    wait "$pid" 2>/dev/null
  done
  if [ "$status" -ne 0 ] && [ "$status" -ne 77 ]; then
    for f in "$work"/*.log "$work"/shard-*.out; do
      [ -f "$f" ] && { echo "---- $f"; tail -n 30 "$f"; }
    done
  fi
  rm -rf "$work"
  exit "$status"
}
trap cleanup EXIT

# Can this binary sweep at all (simulation core and scenario present)?
if ! probe=$("$exe" sweep "${sweep_args[@]}" -j 1 -o "$work/probe" 2>&1); then
  case "$probe" in
    *) fail "swarmbox sweep failed: $probe" ;;
  esac
fi

# 1. munge: the key (created if missing) and a private munged, run as user munge.
key=/etc/munge/munge.key
if [ ! -s "$key" ]; then
  log "creating $key"
  mkdir -p /etc/munge
  mungekey --create --keyfile="$key"
  chown munge:munge /etc/munge "$key"
  chmod 0700 /etc/munge
  chmod 0400 "$key"
fi
mkdir -p "$work/munge"
chown munge:munge "$work/munge"
chmod 0711 "$work/munge"  # clients need to reach the socket
socket="$work/munge/munge.socket"
setpriv --reuid=munge --regid=munge --init-groups \
  munged --foreground --force --socket="$socket" --key-file="$key" \
  --log-file="$work/munge/munged.log" --pid-file="$work/munge/munged.pid" \
  --seed-file="$work/munge/munged.seed" >"$work/munged.out" 2>&1 &
pids+=($!)
for _ in $(seq 100); do [ -S "$socket" ] && break; sleep 0.1; done
[ -S "$socket" ] || fail "munged did not create $socket within 10 s"

# 2. slurm.conf for this host, private ports and state folders.
host=$(hostname -s)
memory=$(free -m | awk '/^Mem:/ {print int($2 * 0.9)}')
mkdir -p "$work/state" "$work/spool"
export SLURM_CONF="$work/slurm.conf"
cat >"$SLURM_CONF" <<EOF
ClusterName=swarmbox-ci
SlurmctldHost=$host
SlurmUser=root
SlurmdUser=root
SlurmctldPort=16817
SlurmdPort=16818
AuthType=auth/munge
CredType=cred/munge
AuthInfo=socket=$socket
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
SchedulerType=sched/backfill
MpiDefault=none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
ReturnToService=2
StateSaveLocation=$work/state
SlurmdSpoolDir=$work/spool
SlurmctldPidFile=$work/slurmctld.pid
SlurmdPidFile=$work/slurmd.pid
SlurmctldLogFile=$work/slurmctld.log
SlurmdLogFile=$work/slurmd.log
NodeName=$host CPUs=2 RealMemory=$memory State=UNKNOWN
PartitionName=swarmbox Nodes=$host Default=YES MaxTime=30 State=UP
EOF

slurmctld -D -c -f "$SLURM_CONF" >"$work/slurmctld.out" 2>&1 &
pids+=($!)
slurmd -D -f "$SLURM_CONF" >"$work/slurmd.out" 2>&1 &
pids+=($!)

state=""
for _ in $(seq 120); do
  state=$(timeout 5 sinfo -h -n "$host" -o %t 2>/dev/null || true)
  [ "$state" = idle ] && break
  case "$state" in
    down*|drain*) timeout 5 scontrol update nodename="$host" state=resume >/dev/null 2>&1 || true ;;
  esac
  sleep 0.5
done
[ "$state" = idle ] || fail "node $host not idle within 60 s (sinfo says '${state:-nothing}')"
log "one-node cluster up on $host"

# 3. The same sweep as a 3-task job array, one shard per task. Every task passes --resume (as the
#    README's script does), so a resubmitted task keeps the rows its killed predecessor finished.
cat >"$work/shard.sbatch" <<EOF
#!/usr/bin/env bash
#SBATCH --job-name=swarmbox-sweep
#SBATCH --cpus-per-task=1
#SBATCH --time=10
#SBATCH --output=$work/shard-%a-%j.out
set -euo pipefail
exec "$exe" sweep $(printf '%q ' "${sweep_args[@]}") -j 1 --resume \\
  --shard "\$SLURM_ARRAY_TASK_ID/3" -o "$work/shards/\$SLURM_ARRAY_TASK_ID"
EOF
job=$(timeout 30 sbatch --parsable --array=1-3 --chdir="$work" "$work/shard.sbatch") \
  || fail "sbatch of the job array failed"
job=${job%%;*}
log "job array $job submitted"
# 3a. Shard 2 is killed mid-run (scancel -s KILL: as abrupt as a lost node) once it has a row.
rows_of() { if [ -f "$1/results.csv" ]; then echo $(($(wc -l <"$1/results.csv") - 1)); else echo 0; fi; }
for _ in $(seq 600); do [ "$(rows_of "$work/shards/2")" -ge 1 ] && break; sleep 0.1; done
[ "$(rows_of "$work/shards/2")" -ge 1 ] || fail "shard 2 wrote no row within 60 s"
timeout 10 scancel -s KILL "${job}_2" || fail "scancel of shard 2 failed"
array_running() { [ -n "$(timeout 5 squeue -h -j "$job" -o %i 2>/dev/null)" ]; }
for _ in $(seq 600); do array_running || break; sleep 0.1; done
! array_running || fail "job array $job did not end within 60 s"
killed_rows=$(rows_of "$work/shards/2")
[ "$killed_rows" -lt "$per_shard" ] \
  || fail "shard 2 finished ($killed_rows rows) before it was killed: the test proves nothing"
log "shard 2 killed after $killed_rows of $per_shard runs"
# 3b. Resubmitted, it runs only its missing runs.
timeout 300 sbatch --wait --array=2 --chdir="$work" "$work/shard.sbatch" \
  || fail "the resubmitted shard 2 failed or timed out (sbatch --wait)"
[ "$(rows_of "$work/shards/2")" -eq "$per_shard" ] \
  || fail "resubmitted shard 2 has $(rows_of "$work/shards/2") rows, expected $per_shard"
log "job array done (shard 2 killed and resubmitted with --resume)"
# 4. Merge, and compare with the unsharded sweep run by run (wall_seconds aside).
"$exe" sweep --merge "$work/shards/1" "$work/shards/2" "$work/shards/3" -o "$work/merged" -q
"$exe" sweep "${sweep_args[@]}" -j 2 -o "$work/whole"

comparable() {  # results.csv without its wall_seconds column, sorted by run id
  awk -F, 'NR == 1 { for (i = 1; i <= NF; i++) if ($i == "wall_seconds") wall = i; next }
           { line = ""; for (i = 1; i <= NF; i++) if (i != wall) line = line (i > 1 ? "," : "") $i; print line }' \
    "$1/results.csv" | sort
}
comparable "$work/merged" >"$work/merged.rows"
comparable "$work/whole" >"$work/whole.rows"
rows=$(wc -l <"$work/merged.rows")
[ "$rows" -eq "$total" ] || fail "merged results.csv has $rows rows, expected $total"
ok=$(grep -c ',ok,$' "$work/merged.rows" || true)
[ "$ok" -eq "$total" ] || fail "only $ok of $total merged rows are ok"
diff -u "$work/whole.rows" "$work/merged.rows" || fail "merged shards differ from the unsharded sweep"
log "3 Slurm shards, one killed mid-run and resubmitted, merged = unsharded sweep ($total runs)"

# 5. The documented job script itself (docs/sweeps.md, the block after "requeues itself:"), run
#    as written except for the sweep it runs and where it writes. Shard 2's first attempt meets a
#    full disk (a 1 KB file-size limit: swarmbox exits 1), its second is interrupted after two
#    rows (SIGINT: exit 130); the script must requeue it both times (scontrol requeue), the third
#    attempt must resume, and the merge must equal the unsharded sweep. The README shows the same
#    script: its exit-status handling must be the same lines.
docs_script() {  # the ```sh block that follows the line ending in "requeues itself:"
  awk 'found && /^```sh$/ { inside = 1; next } inside && /^```$/ { exit }
       inside { print } /requeues itself:$/ { found = 1 }' "$1"
}
status_lines() { sed -n '/^ *status=\$?$/,/^ *exit "\$status"$/{s/^ *//;p}'; }
docs_script docs/sweeps.md >"$work/documented.sbatch"
grep -q 'scontrol requeue' "$work/documented.sbatch" \
  || fail "no job script with 'scontrol requeue' found in docs/sweeps.md"
diff <(status_lines <"$work/documented.sbatch") <(status_lines <README.md) >/dev/null \
  || fail "README.md's job script handles a shard's exit status differently from docs/sweeps.md's"
# Substitute exact documented strings; a docs change that breaks a substitution fails the test.
substitute() {
  grep -qF -- "$1" "$work/requeue.sbatch" || fail "docs/sweeps.md's job script no longer has: $1"
  FROM="$1" TO="$2" perl -0pi -e 's/\Q$ENV{FROM}\E/$ENV{TO}/g' "$work/requeue.sbatch"
}
cp "$work/documented.sbatch" "$work/requeue.sbatch"
substitute 'swarmbox sweep paper/fig3 --param controller.c=2:16:2 --param controller.u_d=0.1:1:0.1 --seeds 10' \
  "$(printf '%q ' "$exe" sweep "${sweep_args[@]}")"
substitute '-j "$SLURM_CPUS_PER_TASK"' '-j 1'
substitute '/8" --resume' '/3" --resume'
substitute '"sweeps/fig3/shard-' "\"$work/requeue/shard-"
substitute 'set -uo pipefail' "set -uo pipefail
# test only: shard 2's first attempt meets a full disk, its second is interrupted after two rows
if [ \"\$SLURM_ARRAY_TASK_ID\" -eq 2 ]; then
  case \"\${SLURM_RESTART_COUNT:-0}\" in
    0) trap '' XFSZ; ulimit -f 1 ;;
    1) (out=$work/requeue/shard-2/results.csv
        for _ in \$(seq 1200); do
          [ -f \"\$out\" ] && [ \"\$(wc -l <\"\$out\")\" -ge 3 ] && break; sleep 0.05
        done
        pkill -INT -f -- '-o $work/requeue/shard-2') & ;;
  esac
fi"
job=$(timeout 30 sbatch --parsable --array=1-3 --cpus-per-task=1 --time=10 --chdir="$work" \
  --open-mode=append --output="$work/requeue-%a-%j.out" "$work/requeue.sbatch") \
  || fail "sbatch of the documented script failed"
job=${job%%;*}
log "documented job script submitted as array $job"
restarts() { timeout 5 scontrol show job "${job}_2" 2>/dev/null | grep -o 'Restarts=[0-9]*' | cut -d= -f2; }
done_rows() { rows_of "$work/requeue/shard-$1"; }
# Slurm holds a requeued job for about two minutes (its BeginTime) before it may start again; the
# test lifts that hold whenever shard 2 waits on it, to keep CI short (a user's array just waits).
# Lifting it only once per restart count raced the requeue: the count can rise before Slurm sets
# the new BeginTime, so the lift came first and the hold stayed (CI once took 192 s here, not 40).
begin_held() {
  timeout 5 squeue -h -j "${job}_2" -t PENDING -o %r 2>/dev/null | grep -q BeginTime
}
seen_restarts=0
rows_at_restart=()
for _ in $(seq 360); do  # bounded: 180 s
  seen=$(restarts)
  if [ "${seen:-0}" -gt "$seen_restarts" ]; then
    rows_at_restart+=("$(done_rows 2)")
    seen_restarts=$seen
  fi
  if [ "$seen_restarts" -gt 0 ] && begin_held; then
    timeout 5 scontrol update JobId="${job}_2" StartTime=now >/dev/null 2>&1 \
      && log "lifted shard 2's BeginTime hold (restart $seen_restarts)"
  fi
  [ "$(done_rows 1)" -eq "$per_shard" ] && [ "$(done_rows 2)" -eq "$per_shard" ] \
    && [ "$(done_rows 3)" -eq "$per_shard" ] && ! array_running && break
  sleep 0.5
done
! array_running || fail "documented job array $job did not end within 180 s (shard 2 restarts: $(restarts))"
[ "$(restarts)" = 2 ] || fail "shard 2 was requeued $(restarts) times, expected twice"
grep -q 'File too large' "$work"/requeue-2-*.out \
  || fail "shard 2's first attempt did not fail on the file size limit"
grep -q 'interrupted after' "$work"/requeue-2-*.out \
  || fail "shard 2's second attempt was not interrupted"
[ "${rows_at_restart[1]:-$per_shard}" -ge 1 ] && [ "${rows_at_restart[1]:-$per_shard}" -lt "$per_shard" ] \
  || fail "shard 2's second attempt stopped after ${rows_at_restart[1]:-?} rows: the resume proves nothing"
for shard in 1 2 3; do
  [ "$(done_rows "$shard")" -eq "$per_shard" ] \
    || fail "shard $shard has $(done_rows "$shard") of $per_shard rows"
done
log "documented script: shard 2 requeued itself after a full disk (0 rows) and after an interrupt (${rows_at_restart[1]} rows), then resumed"
"$exe" sweep --merge "$work"/requeue/shard-{1,2,3} -o "$work/requeue-merged" -q
comparable "$work/requeue-merged" >"$work/requeue-merged.rows"
diff -u "$work/whole.rows" "$work/requeue-merged.rows" \
  || fail "the requeued shards' merge differs from the unsharded sweep"
log "PASS: both merges (a shard killed and resubmitted; the documented script requeueing a failed shard) = the unsharded sweep ($total runs)"
