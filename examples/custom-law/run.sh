#!/usr/bin/env bash
# examples/custom-law/run.sh PREFIX OUTDIR: configures this project against the swarmbox
# installed at PREFIX (`cmake --install build --prefix PREFIX`), builds my-swarmbox in
# OUTDIR/build, and runs scenario.yaml into OUTDIR (OUTDIR/summary.json, trajectory.csv, ...).
set -euo pipefail
prefix=$(realpath "${1:?usage: run.sh PREFIX OUTDIR}")
out=${2:?usage: run.sh PREFIX OUTDIR}
here=$(cd "$(dirname "$0")" && pwd)
mkdir -p "$out"
out=$(realpath "$out")
cmake -S "$here" -B "$out/build" -DCMAKE_PREFIX_PATH="$prefix" -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build "$out/build" -j 2 >/dev/null
"$out/build/my-swarmbox" run "$here/scenario.yaml" -o "$out" --no-png -q
echo "run.sh: $out/summary.json"
