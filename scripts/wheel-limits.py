#!/usr/bin/python3
"""Does box2d fig3 reach the kinematic outcome under wheel limits? (docs/reproduction.md #10)

Runs paper/fig3 on box2d for every max_wheel_speed x robots.model.saturation x controller.form
and prints, per run, formation_error, heading_error, centroid_speed, robot_contacts and
whether it reached the kinematic outcome: summary.json's `converged` for formation_travel, i.e.
formation_error <= tolerance, heading_error <= 0.05 rad and the centroid speed within 5 % of
u_d at every sample from convergence_time to the end (docs/metrics.md).

  scripts/wheel-limits.py build/app/swarmbox
  scripts/wheel-limits.py build/app/swarmbox --speeds 1,2,5 --set duration=80
  scripts/wheel-limits.py build/app/swarmbox --rotations 20     # also 20 turned scenes each

With --rotations K each cell also runs K random turns of the scene (poses and theta_d, as
scripts/frame-rotation.py) and prints how many reached. Exit 0 whatever the outcome.
"""
import argparse
import math
import os
import random
import sys
import tempfile

from scene_turns import read_poses_and_theta_d, run, turned_sets


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("swarmbox")
    parser.add_argument("--scenario", default="paper/fig3")
    parser.add_argument("--speeds", default="1,1.5,2,3,5", help="max_wheel_speed values, m/s")
    parser.add_argument("--saturations", default="curvature,turn_first")
    parser.add_argument("--forms", default="printed,invariant")
    parser.add_argument("--rotations", type=int, default=0, help="random turns per cell")
    parser.add_argument("--seed", type=int, default=1, help="seed of the random turns")
    parser.add_argument("--set", action="append", default=[], help="extra --set for every run")
    args = parser.parse_args()
    exe = os.path.realpath(args.swarmbox)
    with tempfile.TemporaryDirectory() as work:
        run(exe, args.scenario, ["duration=0.01"], os.path.join(work, "base"))
        poses, theta_d = read_poses_and_theta_d(os.path.join(work, "base", "scenario.yaml"))
        rng = random.Random(args.seed)
        angles = [rng.uniform(0.0, 2 * math.pi) for _ in range(args.rotations)]
        for form in args.forms.split(","):
            for saturation in args.saturations.split(","):
                for speed in args.speeds.split(","):
                    sets = ["physics=box2d", f"robots.model.max_wheel_speed={speed}",
                            f"robots.model.saturation={saturation}", f"controller.form={form}"]
                    sets += args.set
                    m = run(exe, args.scenario, sets, os.path.join(work, "run"))["metrics"]
                    heading = m["heading_error"]
                    line = (f"form = {form:9s} saturation = {saturation:10s} max_wheel_speed = "
                            f"{float(speed):4.1f} m/s  formation_error = {m['formation_error']:.3g} m  "
                            f"heading_error = {heading:.3g} rad  centroid_speed = "
                            f"{m['centroid_speed']:.3f} m/s  robot_contacts = {m['robot_contacts']}  "
                            f"{'reached' if m['converged'] else 'NOT reached'}")
                    if angles:
                        reached = sum(
                            run(exe, args.scenario, sets + turned_sets(poses, theta_d, psi),
                                os.path.join(work, "turned"))["metrics"]["converged"] for psi in angles)
                        line += f"  turned: {reached} of {len(angles)} reached"
                    print(line)
                    sys.stdout.flush()


if __name__ == "__main__":
    main()
