#!/usr/bin/python3
"""ctest FigureProgress: `swarmbox render DIR --plots` (and `swarmbox run --plots`) draws one progress
bar over the figures.

On a terminal (script(1) gives the command one) the bar ("figures [####...] 100.0%") is drawn
while the map and the two time series are written, and the "wrote" lines follow it; under -q
nothing is printed, and with stderr not a terminal no bar is drawn.

usage: figure_progress_test.py SWARMBOX_EXE. Exit 77 (skipped) without script(1), except under
CI=true.
"""
import os
import shlex
import shutil
import subprocess
import sys
import tempfile

SKIP = 77


def check(condition, message):
    if not condition:
        print("FAIL: " + message)
        sys.exit(1)
    print("ok: " + message)


def main():
    swarmbox = sys.argv[1]
    if not shutil.which("script"):
        print("script(1) not installed")
        sys.exit(1 if os.environ.get("CI") == "true" else SKIP)
    with tempfile.TemporaryDirectory() as work:
        run_dir = os.path.join(work, "fig2")
        subprocess.run([swarmbox, "run", "paper/fig2", "-o", run_dir, "--no-png", "-q"],
                       check=True)
        for quiet in (False, True):
            out = os.path.join(work, "map.png")
            command = [swarmbox, "render", run_dir, "-o", out, "--plots"] + (["-q"] if quiet else [])
            result = subprocess.run(["script", "-qec", shlex.join(command), "/dev/null"],
                                    capture_output=True)
            bar = b"figures [" in result.stdout and b"100.0%" in result.stdout
            check(result.returncode == 0 and os.path.exists(out) and bar != quiet,
                  "a progress bar over the figures on a terminal" +
                  (", none under -q" if quiet else ""))
            if not quiet:
                check(result.stdout.rfind(b"figures [") < result.stdout.find(b"wrote "),
                      "the wrote lines come after the bar")
            os.remove(out)
        result = subprocess.run([swarmbox, "render", run_dir, "-o", os.path.join(work, "m.png")],
                                capture_output=True)
        check(result.returncode == 0 and b"figures [" not in result.stderr,
              "no bar when stderr is not a terminal")
        # `run` draws the same bar over the figures it writes after the run's own bar.
        for quiet in (False, True):
            out = os.path.join(work, "ran" + ("q" if quiet else ""))
            command = [swarmbox, "run", "paper/fig2", "-o", out, "--plots"] + (["-q"] if quiet else [])
            result = subprocess.run(["script", "-qec", shlex.join(command), "/dev/null"],
                                    capture_output=True)
            bar = b"figures [" in result.stdout and b"100.0%" in result.stdout
            check(result.returncode == 0 and os.path.exists(os.path.join(out, "headings.png"))
                  and bar != quiet,
                  "run: a progress bar over its figures" + (", none under -q" if quiet else ""))


if __name__ == "__main__":
    main()
