#!/usr/bin/env bash
# Renders every kind of figure swarmbox draws with one binary, so that two binaries (before and
# after a change to render/) can be compared byte for byte:
#   trajectory.png, formation_error.png and headings.png of every shipped scenario (`run --plots`),
#   the same redrawn by `swarmbox render --plots` at another size, and a sweep's heatmap (two swept
#   keys) and line plots (one swept key).
#   scripts/figure-fingerprint.sh build/app/swarmbox /tmp/png-before   # old tree
#   scripts/figure-fingerprint.sh build/app/swarmbox /tmp/png-after    # new tree
#   diff -r /tmp/png-before /tmp/png-after && echo identical
# Runs are shortened (duration) to keep this under a minute; the figures still show every element.
set -euo pipefail
exe=$(realpath "${1:?usage: figure-fingerprint.sh SWARMBOX_EXE OUTDIR}")
out=$(realpath -m "${2:?usage: figure-fingerprint.sh SWARMBOX_EXE OUTDIR}")
cd "$(dirname "$0")/.."
mkdir -p "$out"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
export SWARMBOX_SCENARIOS="$PWD/scenarios"
for f in scenarios/paper/*.yaml; do
  name=$(basename "$f" .yaml)
  duration=20
  [ "$name" = fig7_obstacles ] && duration=60
  "$exe" run "$f" --set duration=$duration --plots -q -o "$work/$name"
  for png in trajectory formation_error headings; do cp "$work/$name/$png.png" "$out/$name.run.$png.png"; done
  "$exe" render "$work/$name" --plots --width 800 --height 700 -o "$work/$name/small.png" >/dev/null
  for png in small formation_error headings; do cp "$work/$name/$png.png" "$out/$name.render.$png.png"; done
done
# Many robots: the legend becomes a colour bar of robot ids (box2d: obstacles and an arena).
for name in swarm300_box2d swarm300_knearest; do
  "$exe" run "tests/data/fingerprint/$name.yaml" --set duration=3 --plots -q -o "$work/$name"
  for png in trajectory formation_error headings; do cp "$work/$name/$png.png" "$out/$name.run.$png.png"; done
done
# A heatmap (two numeric keys) and line plots (one key), default metrics and one more.
"$exe" sweep scenarios/paper/fig3_formation_travel.yaml --set duration=10 -q -j 2 \
  --param controller.c=4,8 --param controller.u_d=0.25:0.75:0.25 --seeds 2 \
  --plot formation_error --plot convergence_time --plot centroid_speed -o "$work/heatmap" >/dev/null
"$exe" sweep scenarios/paper/fig3_formation_travel.yaml --set duration=10 -q -j 2 \
  --param controller.u_d=0.1:0.5:0.2 --seeds 3 -o "$work/line" >/dev/null
# Means that span more than a factor of 100: a logarithmic colour bar with minor ticks.
"$exe" sweep scenarios/paper/fig3_formation_travel.yaml --set duration=30 -q -j 2 \
  --param controller.c=2,8 --param controller.u_d=0.25,0.5 --plot formation_error -o "$work/logheatmap" >/dev/null
for d in heatmap line logheatmap; do
  for png in "$work/$d"/plot_*.png; do cp "$png" "$out/sweep.$d.$(basename "$png")"; done
done
ls "$out" | wc -l
