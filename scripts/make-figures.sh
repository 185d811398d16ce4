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
# The run in motion (docs/render.md): Fig. 7 as a GIF, and a screenshot of its replay page at
# t = 48 s, zoomed to the group, robot 2's readout shown (Debian's chromium, headless; skipped
# with a note when it is not installed).
"$exe" run paper/fig7 -o "$work/fig7-motion" --no-png -q
"$exe" render "$work/fig7-motion" --video docs/fig7.gif --width 800 --height 600 -q
echo docs/fig7.gif
"$exe" render "$work/fig7-motion" --html "$work/fig7-replay.html" -q
if command -v chromium >/dev/null; then
  chromium --headless --no-sandbox --disable-gpu --disable-quic --no-first-run \
    --disable-background-networking --disable-component-update --disable-sync \
    --user-data-dir="$work/chromium" --window-size=1200,760 --hide-scrollbars \
    --screenshot=docs/replay.png "file://$work/fig7-replay.html#t=48&view=2,10,22,26&robot=2" 2>/dev/null
  echo docs/replay.png
else
  echo "make-figures: chromium not installed, docs/replay.png not redrawn" >&2
fi
