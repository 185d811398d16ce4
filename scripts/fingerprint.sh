#!/usr/bin/env bash
# Runs every shipped scenario (on both backends) and the generated swarms of tests/data/fingerprint
# with one swarmbox binary and keeps trajectory.csv and summary.json (minus wall_seconds and
# real_time_factor, which are timings), so that two binaries can be compared byte for byte:
#   scripts/fingerprint.sh build/app/swarmbox /tmp/before   # on the old tree
#   scripts/fingerprint.sh build/app/swarmbox /tmp/after    # on the new tree
#   diff -r /tmp/before /tmp/after && echo identical
set -euo pipefail
exe=$(realpath "${1:?usage: fingerprint.sh SWARMBOX_EXE OUTDIR}")
out=${2:?usage: fingerprint.sh SWARMBOX_EXE OUTDIR}
cd "$(dirname "$0")/.."
mkdir -p "$out"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
run() {  # run NAME SCENARIO [ARGS...]
  local name=$1 scenario=$2
  shift 2
  SWARMBOX_SCENARIOS="$PWD/scenarios" "$exe" run "$scenario" -o "$work/$name" --no-png -q "$@"
  cp "$work/$name/trajectory.csv" "$out/$name.trajectory.csv"
  grep -v -e '"wall_seconds"' -e '"real_time_factor"' "$work/$name/summary.json" >"$out/$name.summary.json"
  echo "$name"
}
for f in scenarios/paper/*.yaml; do
  base=$(basename "$f" .yaml)
  run "$base.kinematic" "$f" --physics kinematic
  run "$base.box2d" "$f" --physics box2d
done
run fig3.knearest scenarios/paper/fig3_formation_travel.yaml --set graph.k_nearest=1
run fig5.nearest scenarios/paper/fig5_invariant.yaml --set controller.sensing=nearest
for f in tests/data/fingerprint/*.yaml; do
  run "$(basename "$f" .yaml)" "$f"
done
