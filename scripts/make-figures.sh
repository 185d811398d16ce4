#!/usr/bin/env bash
# Regenerates the README's figures (docs/*.png) from the shipped paper scenarios:
#   scripts/make-figures.sh            (after scripts/build.sh)
set -euo pipefail
cd "$(dirname "$0")/.."
exe=build/app/swarmbox
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
mkdir -p docs
for name in fig2 fig3 fig5 fig7; do
  [ -f scenarios/paper/${name}_*.yaml ] 2>/dev/null || ls scenarios/paper/${name}_*.yaml >/dev/null
  "$exe" run "paper/$name" -o "$work/$name" --no-png -q
  "$exe" render "$work/$name" -o "docs/$name.png" --width 800 --height 600 >/dev/null
  echo "docs/$name.png"
done
# The same Fig. 3 group on the Box2D backend, for comparison with the ideal model.
"$exe" run paper/fig3 --physics box2d -o "$work/fig3-box2d" --no-png -q
"$exe" render "$work/fig3-box2d" -o docs/fig3_box2d.png --width 800 --height 600 >/dev/null
echo docs/fig3_box2d.png
