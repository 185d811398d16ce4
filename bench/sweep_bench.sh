#!/usr/bin/env bash
# Sweep throughput: the kinematic paper/fig3 sweep of the README (10 values of controller.u_d x
# --seeds N, 1,000 runs by default) at -j 1 and at -j 2 in turn, REPEATS pairs; prints per -j
# the median wall seconds, runs/s, the process CPU seconds (user + sys), and the -j 2 speed-up as
# the median of the pairs' ratios (a host whose speed drifts slows both sweeps of a pair alike).
# Also, from results.csv, the sum of the rows' wall_seconds (each run's own time, load to metrics)
# against the sweep's wall time: what the sweep adds around its runs (start-up, plan, plots).
#   bench/sweep_bench.sh [SWARMBOX_EXE] [SEEDS] [REPEATS]   # defaults: build/app/swarmbox 100 3
# Measure on a quiet machine: wall figures on a shared one say more about the others' load.
set -euo pipefail
cd "$(dirname "$0")/.."
exe=$(realpath "${1:-build/app/swarmbox}")
seeds=${2:-100}
repeats=${3:-3}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
export SWARMBOX_SCENARIOS="$PWD/scenarios"
runs=$((10 * seeds))
echo "sweep paper/fig3 --param controller.u_d=0.1:1:0.1 --seeds $seeds ($runs runs), $exe"
median() { printf '%s\n' "$@" | sort -g | awk '{ v[NR] = $1 } END { print v[int((NR + 1) / 2)] }'; }
# -j 1 and -j 2 run in turn (one of each per repeat), so a host whose speed drifts during the
# call slows both alike; the speed-up is taken pair by pair, then the median of the pairs.
declare -A walls cpus inside
ratios=()
for ((r = 0; r < repeats; ++r)); do
  for jobs in 1 2; do
    out="$work/j$jobs-$r"
    /usr/bin/time -f '%e %U %S' -o "$work/time" "$exe" sweep paper/fig3 \
      --param controller.u_d=0.1:1:0.1 --seeds "$seeds" -j "$jobs" -q -o "$out" 2>/dev/null
    read -r wall user sys <"$work/time"
    [[ $jobs == 1 ]] && wall_j1=$wall || wall_j2=$wall
    walls[$jobs]+="$wall "
    cpus[$jobs]+="$(awk -v u="$user" -v s="$sys" 'BEGIN { printf "%.2f", u + s }') "
    # Sum of the rows' wall_seconds (the column before status).
    inside[$jobs]+="$(awk -F, 'NR > 1 { s += $(NF - 2) } END { printf "%.2f", s }' "$out/results.csv") "
    rm -rf "$out"
  done
  ratios+=("$(awk -v a="$wall_j1" -v b="$wall_j2" 'BEGIN { printf "%.3f", a / b }')")
done
for jobs in 1 2; do
  # shellcheck disable=SC2086  # the lists are space-separated numbers
  w=$(median ${walls[$jobs]})
  # shellcheck disable=SC2086
  printf -- '-j %d: %s s wall (median of %d: %s), %s runs/s, %s s CPU, runs themselves %s s\n' \
    "$jobs" "$w" "$repeats" "${walls[$jobs]% }" \
    "$(awk -v n="$runs" -v w="$w" 'BEGIN { printf "%.1f", n / w }')" \
    "$(median ${cpus[$jobs]})" "$(median ${inside[$jobs]})"
done
printf -- '-j 2 speed-up: %.2fx, the median of %d pairs (-j 1 wall / -j 2 wall, each pair run in turn: %s)\n' \
  "$(median "${ratios[@]}")" "$repeats" "${ratios[*]}"
