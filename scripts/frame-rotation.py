#!/usr/bin/python3
"""Does a law's outcome depend on the world frame? (docs/reproduction.md #9)

Turns a whole scenario by an angle psi about the origin -- every pose (x, y rotated, theta + psi)
and controller.theta_d + psi -- runs it, and counts the runs that end in the formation on
heading: formation_error <= tolerance and heading_error < 0.05 rad (summary.json); for the
rendezvous law (6), which has no theta_d, the runs that report `converged` (gathered within the
rendezvous tolerance). A law that does not depend on the frame gives the same verdict for every psi.

  scripts/frame-rotation.py build/app/swarmbox                       # paper/fig3, 30 random psi
  scripts/frame-rotation.py build/app/swarmbox --count 60 --seed 2 --physics box2d
  scripts/frame-rotation.py build/app/swarmbox --grid 36             # psi = k * 10deg
  scripts/frame-rotation.py build/app/swarmbox --count 100 --forms printed,invariant
  scripts/frame-rotation.py build/app/swarmbox --scenario paper/fig2 --count 100 --forms printed,invariant

--forms runs every psi once per `controller.form` (paper/fig3 pins `printed`) and also reports,
per form, how far each run's final positions, turned back by -psi, lie from the psi = 0 run's
(0 for a frame-invariant law, up to rounding).

Prints one line per psi and a closing count per form; exit 0 whatever the count.
"""
import argparse
import math
import os
import random
import sys
import tempfile

from scene_turns import read_poses_and_theta_d, run, turned_sets

HEADING_LIMIT = 0.05  # rad


def final_positions(out):
    """{robot: (x, y)} at the last sample of a run's trajectory.csv."""
    last = {}
    with open(os.path.join(out, "trajectory.csv")) as f:
        next(f)
        for line in f:
            t, robot, x, y = line.split(",")[:4]
            last[int(robot)] = (float(t), float(x), float(y))
    end = max(v[0] for v in last.values())
    return {i: (x, y) for i, (t, x, y) in last.items() if t == end}


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("swarmbox")
    parser.add_argument("--scenario", default="paper/fig3")
    parser.add_argument("--physics", default="kinematic", choices=["kinematic", "box2d"])
    parser.add_argument("--count", type=int, default=30, help="random angles (default 30)")
    parser.add_argument("--seed", type=int, default=1, help="seed of the random angles")
    parser.add_argument("--grid", type=int, help="instead: psi = k * 2pi/GRID, k = 0..GRID-1")
    parser.add_argument("--set", action="append", default=[], help="extra --set for every run")
    parser.add_argument("--forms", help="comma-separated controller.form values to run each psi with")
    args = parser.parse_args()
    forms = args.forms.split(",") if args.forms else [None]

    exe = os.path.realpath(args.swarmbox)
    base_sets = [f"physics={args.physics}"] + args.set
    with tempfile.TemporaryDirectory() as work:
        run(exe, args.scenario, base_sets + ["duration=0.01"], os.path.join(work, "base"))
        poses, theta_d = read_poses_and_theta_d(os.path.join(work, "base", "scenario.yaml"))
        if args.grid:
            angles = [2 * math.pi * k / args.grid for k in range(args.grid)]
        else:
            rng = random.Random(args.seed)
            angles = [rng.uniform(0.0, 2 * math.pi) for _ in range(args.count)]
        reached = {form: 0 for form in forms}
        contacts = {form: 0 for form in forms}
        deviation = {form: 0.0 for form in forms}
        reference = {}
        for form in forms:  # psi = 0 of each form: what a turned run must equal, turned back
            sets = base_sets + ([f"controller.form={form}"] if form else [])
            out = os.path.join(work, f"ref-{form}")
            run(exe, args.scenario, sets, out)
            reference[form] = final_positions(out)
        for k, psi in enumerate(angles):
            c, s = math.cos(psi), math.sin(psi)
            sets = base_sets + turned_sets(poses, theta_d, psi)
            for form in forms:
                out = os.path.join(work, f"psi{k}-{form}")
                m = run(exe, args.scenario, sets + ([f"controller.form={form}"] if form else []), out)["metrics"]
                heading = m["heading_error"]
                if theta_d is None:  # rendezvous (6): no heading to reach; `converged` = gathered
                    ok = m["converged"]
                else:
                    ok = m["formation_error"] <= m["tolerance"] and heading is not None and heading < HEADING_LIMIT
                reached[form] += ok
                contacts[form] += m["robot_contacts"] > 0
                worst = 0.0
                for i, (x, y) in final_positions(out).items():
                    bx, by = c * x + s * y, -s * x + c * y  # turned back by -psi
                    rx, ry = reference[form][i]
                    worst = max(worst, math.hypot(bx - rx, by - ry))
                deviation[form] = max(deviation[form], worst)
                label = f"  form = {form:9s}" if form else ""
                print(f"psi = {math.degrees(psi):7.2f} deg{label}  formation_error = {m['formation_error']:.3g} m"
                      f"  heading_error = {'null' if heading is None else format(heading, '.3g')} rad"
                      f"  turned back: {worst:.3g} m from psi = 0  {'reached' if ok else 'NOT reached'}")
                sys.stdout.flush()
        for form in forms:
            label = f" with controller.form = {form}" if form else ""
            verdict = ("gathered (summary.json: converged)" if theta_d is None else
                       f"reached the formation on heading (formation_error <= tolerance, heading_error < {HEADING_LIMIT} rad)")
            print(f"{reached[form]} of {len(angles)} rotations {verdict}, "
                  f"{args.scenario} on {args.physics}{label}; {contacts[form]} runs with robot contacts; "
                  f"final positions turned back lie up to {deviation[form]:.3g} m from the psi = 0 run's")


if __name__ == "__main__":
    main()
