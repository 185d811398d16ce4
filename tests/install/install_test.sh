#!/usr/bin/env bash
# `cmake --install` into a temporary prefix, moved after installing (so nothing can come from
# the source or build tree by a compiled-in path), then: the installed binary finds the
# installed scenarios from its own location, SWARMBOX_SCENARIOS overrides them, the worked
# example (examples/custom-law/run.sh) builds against the install and its law works with run,
# check (typo -> file:line:col and the closest name), render and sweep --param, and the
# installed Python package imports from PREFIX/lib/python3.X/dist-packages.
#   tests/install/install_test.sh BUILD_DIR SOURCE_DIR
set -euo pipefail
build=$(realpath "${1:?usage: install_test.sh BUILD_DIR SOURCE_DIR}")
src=$(realpath "${2:?usage: install_test.sh BUILD_DIR SOURCE_DIR}")
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
fail() { echo "install test: FAIL: $*" >&2; exit 1; }
unset SWARMBOX_SCENARIOS
# Where the Python package goes under a prefix; for /usr/local, python3 must look there.
pydir=$(/usr/bin/python3 -c 'import sys; print("lib/python%d.%d/dist-packages" % sys.version_info[:2])')
/usr/bin/python3 -c "import sys; assert '/usr/local/$pydir' in sys.path, sys.path" ||
  fail "/usr/bin/python3 does not look in /usr/local/$pydir"

cmake --install "$build" --prefix "$work/installed" >/dev/null
mv "$work/installed" "$work/prefix"
P=$work/prefix
for f in bin/swarmbox lib/libswarmbox.so lib/cmake/swarmbox/swarmbox-config.cmake \
  lib/cmake/swarmbox/swarmbox-config-version.cmake lib/cmake/swarmbox/swarmbox-targets.cmake \
  include/swarmbox/controllers/controller.hpp include/swarmbox/app/swarmbox.hpp \
  include/swarmbox/sim/run/simulation.hpp share/swarmbox/scenarios/paper/fig3_formation_travel.yaml \
  share/doc/swarmbox/README.md share/doc/swarmbox/cli.md share/doc/swarmbox/cpp-law.md \
  share/doc/swarmbox/python.md $pydir/swarmbox/__init__.py; do
  [ -e "$P/$f" ] || fail "$f was not installed"
done
ls "$P/$pydir"/swarmbox/_swarmbox*.so >/dev/null || fail "no Python extension"

# A scenario only the installed folder has shows which folder the binary reads.
cp "$P/share/swarmbox/scenarios/paper/fig2_rendezvous.yaml" \
  "$P/share/swarmbox/scenarios/paper/onlyinstalled_copy.yaml"
cd "$work"
"$P/bin/swarmbox" list >list.txt
grep -q '^paper/onlyinstalled ' list.txt || fail "installed binary does not list its scenarios"
grep -q '^paper/fig3 ' list.txt || fail "installed binary misses paper/fig3"
"$P/bin/swarmbox" run paper/onlyinstalled -o run1 --no-png -q
[ -s run1/summary.json ] || fail "no summary.json from the installed binary"
mkdir -p mine/own
cp "$P/share/swarmbox/scenarios/paper/fig2_rendezvous.yaml" mine/own/thing.yaml
SWARMBOX_SCENARIOS=$work/mine "$P/bin/swarmbox" list >list2.txt
grep -q '^own/thing ' list2.txt || fail "SWARMBOX_SCENARIOS was not used"
if grep -q '^paper/fig3 ' list2.txt; then fail "SWARMBOX_SCENARIOS did not replace the folder"; fi

# The worked example, against the install.
"$src/examples/custom-law/run.sh" "$P" "$work/example" >/dev/null
/usr/bin/python3 - "$work/example/summary.json" <<'PY' || fail "example summary.json"
import json, sys
s = json.load(open(sys.argv[1]))
assert s["law"] == "pursuit" and s["robots"] == 6, s
assert s["metrics"]["heading_error"] is None, s["metrics"]  # the law has no heading reference
PY
my=$work/example/build/my-swarmbox
scenario=$src/examples/custom-law/scenario.yaml
"$my" check "$scenario" >/dev/null || fail "my-swarmbox check"
sed 's/turn_gain: 2.0/turn_gian: 2.0/' "$scenario" >typo.yaml
set +e
"$my" check typo.yaml 2>typo.err
rc=$?
set -e
[ "$rc" = 2 ] || fail "typo in a parameter of the user's law: exit $rc, expected 2"
grep -q 'typo.yaml:22:3' typo.err && grep -q 'turn_gain' typo.err ||
  fail "typo message lacks file:line:col or the closest name: $(cat typo.err)"
"$my" render "$work/example" -o "$work/example/again.png" -q || fail "my-swarmbox render"
[ -s "$work/example/again.png" ] || fail "render wrote no image"
"$my" sweep "$scenario" --param controller.speed=1,2 --set duration=2 -o sweep -q -j 2 ||
  fail "my-swarmbox sweep"
[ "$(tail -n +2 sweep/results.csv | wc -l)" = 2 ] || fail "sweep: expected 2 runs in results.csv"
/usr/bin/python3 - sweep/sweep.json <<'PY' || fail "sweep replay commands do not name my-swarmbox"
import json, sys
runs = json.load(open(sys.argv[1]))["runs"]
assert all(r["replay"].startswith("my-swarmbox run ") for r in runs), runs[0]["replay"]
PY

# The installed Python package, its scenarios found from its own location.
PYTHONPATH=$P/$pydir /usr/bin/python3 - "$P" <<'PY' || fail "installed Python"
import os, sys
import swarmbox
assert swarmbox.__file__.startswith(sys.argv[1]), swarmbox.__file__
assert os.path.samefile(swarmbox.scenario_dir(), sys.argv[1] + "/share/swarmbox/scenarios")
r = swarmbox.run("paper/onlyinstalled")
assert r.law == "rendezvous" and len(r.trajectory["x"]) > 0
PY
echo "install test: OK"
