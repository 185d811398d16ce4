#!/usr/bin/python3
"""Turn an obstacle course (scenarios/courses/) by a multiple of 90 degrees.

The start poses (explicit `robots.poses` or `robots.generate` center and heading), theta_d and
every obstacle generator's region are turned together about the origin, so the course is the same
kind of course in another frame: a held-out family for the frame-invariance claims. Only whole
quarter turns are allowed because a generator's region is an axis-aligned box; a quarter turn maps
it onto another axis-aligned box exactly. The obstacles drawn from a given seed differ from the
unturned course's (the generator draws in the new box), so compare pass rates over seeds, not runs.

  scripts/rotate-course.py scenarios/courses/ring12-course.yaml 90 /tmp/ring12-rot90.yaml
  scripts/course-pass.py build/app/swarmbox /tmp/ring12-rot90.yaml --seeds 100 -j 2 --set seed=3001
"""
import argparse
import math
import sys

import yaml


def fail(message):
    print(f"rotate-course: {message}", file=sys.stderr)
    sys.exit(2)


def degrees_of(value, where):
    if isinstance(value, str) and value.strip().endswith("deg"):
        try:
            return float(value.strip()[:-3])
        except ValueError:
            fail(f"{where}: '{value}' is not an angle")
    try:
        return math.degrees(float(value))
    except (TypeError, ValueError):
        fail(f"{where}: '{value}' is not an angle")


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("course", help="a course YAML file")
    ap.add_argument("degrees", type=float, help="90, 180 or 270 (any multiple of 90)")
    ap.add_argument("output", help="the turned course (a new file)")
    a = ap.parse_args()
    if a.degrees % 90 != 0:
        fail(f"degrees {a.degrees:g}: only multiples of 90 keep a generator's box region a box")
    try:
        with open(a.course) as f:
            d = yaml.safe_load(f)
    except OSError as e:
        fail(f"{a.course}: {e.strerror}")
    except yaml.YAMLError as e:
        fail(f"{a.course}: not YAML ({e})")
    if not isinstance(d, dict) or "robots" not in d or "controller" not in d:
        fail(f"{a.course}: not a scenario with robots and controller")

    quarter = int(a.degrees // 90) % 4
    c, s = [(1, 0), (0, 1), (-1, 0), (0, -1)][quarter]  # exact cos, sin

    def turn(x, y):
        return [c * x - s * y, s * x + c * y]

    r = d["robots"]
    if "poses" in r:
        r["poses"] = [turn(p[0], p[1]) + [f"{degrees_of(p[2], 'robots.poses') + a.degrees:g}deg"]
                      for p in r["poses"]]
    elif "generate" in r:
        g = r["generate"]
        g["center"] = turn(*g.get("center", [0.0, 0.0]))
        g["heading"] = f"{degrees_of(g.get('heading', 0), 'robots.generate.heading') + a.degrees:g}deg"
    else:
        fail(f"{a.course}: robots has neither poses nor generate")
    ctl = d["controller"]
    ctl["theta_d"] = f"{degrees_of(ctl.get('theta_d', 0), 'controller.theta_d') + a.degrees:g}deg"
    for i, o in enumerate(d.get("obstacles") or []):
        if "generate" not in o:
            fail(f"obstacles[{i}]: only generated obstacles are turned; this course lists shapes")
        x0, y0, x1, y1 = o["generate"]["region"]
        (ax, ay), (bx, by) = turn(x0, y0), turn(x1, y1)
        o["generate"]["region"] = [min(ax, bx), min(ay, by), max(ax, bx), max(ay, by)]
    if "arena" in d:
        fail(f"{a.course}: has an arena; turning its walls is not supported")
    d["name"] = f"{d.get('name', 'course')}-rot{int(a.degrees) % 360}"
    try:
        with open(a.output, "x") as f:
            yaml.safe_dump(d, f, sort_keys=False)
    except FileExistsError:
        fail(f"{a.output}: exists; give a new file")
    except OSError as e:
        fail(f"{a.output}: {e.strerror}")


if __name__ == "__main__":
    main()
