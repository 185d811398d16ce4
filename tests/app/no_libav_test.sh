#!/bin/sh
# A machine without the video encoder's libraries: swarmbox loads them only when the first MP4 is
# written, so a run works, and `render --video F.mp4` fails with one message that names the library
# and the package to install (and the GIF way out), exit code 1, and no MP4 file, half or whole.
#   no_libav_test.sh SWARMBOX_EXE NO_LIBAV_PRELOAD_SO
set -u
exe=$1 shim=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
# ASan (the sanitizer job) wants its runtime first in the library list; the shim goes before it.
export ASAN_OPTIONS="${ASAN_OPTIONS:-}:verify_asan_link_order=0"
fail() { echo "FAIL: $*"; exit 1; }
LD_PRELOAD=$shim "$exe" run paper/fig3 --set duration=4 -o "$work/run" --no-png -q ||
  fail "a run without --video needs no video library, yet it failed"
LD_PRELOAD=$shim "$exe" render "$work/run" --video "$work/run.mp4" 2>"$work/err"
code=$?
cat "$work/err"
[ "$code" -eq 1 ] || fail "exit code $code, expected 1"
grep -q 'cannot load libav' "$work/err" || fail "the message does not name the missing library"
grep -q 'install its package' "$work/err" || fail "the message does not say what to install"
grep -q 'FILE.gif' "$work/err" || fail "the message does not offer the GIF"
[ "$(wc -l <"$work/err")" -eq 1 ] || fail "more than one line on stderr"
[ ! -e "$work/run.mp4" ] || fail "an MP4 file was left behind"
ls "$work/run" | grep -q '\.tmp' && fail "a temporary file was left in the run folder"
# The same binary with its libraries does write the video (so the shim, not the binary, failed).
"$exe" render "$work/run" --video "$work/run.mp4" --width 320 --height 180 --fps 10 -q || fail "render --video failed with libav present"
[ -s "$work/run.mp4" ] || fail "no MP4 with libav present"
echo "ok"
