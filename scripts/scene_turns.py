"""What scripts/frame-rotation.py and scripts/wheel-limits.py share: one swarmbox run, a resolved
scenario.yaml's poses and theta_d, and the --set list that turns a whole scene by an angle."""
import json
import math
import os
import re
import subprocess
import sys


def run(exe, scenario, sets, out):
    """`swarmbox run SCENARIO --set ... -o OUT` (no PNGs); returns OUT/summary.json as a dict."""
    command = [exe, "run", scenario, "--no-png", "-q", "-o", out]
    for s in sets:
        command += ["--set", s]
    subprocess.run(command, check=True)
    with open(os.path.join(out, "summary.json")) as f:
        return json.load(f)


def read_poses_and_theta_d(scenario_yaml):
    """Poses and theta_d (None for a law without one, e.g. rendezvous (6)) from a resolved
    scenario.yaml (angles in radians, one pose per line)."""
    poses, theta_d, in_poses = [], None, False
    for line in open(scenario_yaml):
        stripped = line.strip()
        if stripped.startswith("poses:"):
            in_poses = True
            continue
        if in_poses:
            m = re.match(r"- \[([^,]+), ([^,]+), ([^\]]+)\]", stripped)
            if m:
                poses.append(tuple(float(v) for v in m.groups()))
                continue
            in_poses = False
        m = re.match(r"theta_d: (\S+)", stripped)
        if m:
            theta_d = float(m.group(1))
    if not poses:
        sys.exit(f"{os.path.basename(sys.argv[0])}: cannot read poses from {scenario_yaml}")
    return poses, theta_d


def turned_sets(poses, theta_d, psi):
    """--set values turning the scene by psi about the origin: every pose and controller.theta_d
    (when the law has one)."""
    c, s = math.cos(psi), math.sin(psi)
    sets = []
    for i, (x, y, theta) in enumerate(poses):
        sets += [f"robots.poses.{i}.0={c * x - s * y!r}", f"robots.poses.{i}.1={s * x + c * y!r}",
                 f"robots.poses.{i}.2={theta + psi!r}"]
    return sets + ([] if theta_d is None else [f"controller.theta_d={theta_d + psi!r}"])
