#!/usr/bin/python3
"""Prints the measurements docs/reproduction.md quotes, each with the swarmbox command behind it.

  scripts/reproduction-numbers.py build/app/swarmbox            # all findings (a few seconds)
  scripts/reproduction-numbers.py build/app/swarmbox 3 6b       # only these

Finding 9 (frame dependence) has its own script: scripts/frame-rotation.py.
"""
import csv
import json
import math
import os
import shlex
import subprocess
import sys
import tempfile

ROOT = os.path.realpath(os.path.join(os.path.dirname(__file__), ".."))
WORK = tempfile.mkdtemp(prefix="swarmbox-repro-")
EXE = None
counter = 0


def run(scenario, *sets, physics=None):
    """Runs `swarmbox run`; returns (summary, samples) where samples[k] = list of row dicts."""
    global counter
    counter += 1
    out = os.path.join(WORK, f"run{counter}")
    command = ["swarmbox", "run", scenario] + (["--physics", physics] if physics else [])
    for s in sets:
        command += ["--set", s]
    print("  $ " + " ".join(shlex.quote(c) for c in command))
    env = dict(os.environ, SWARMBOX_SCENARIOS=os.path.join(ROOT, "scenarios"))
    subprocess.run([EXE] + command[1:] + ["--no-png", "-q", "-o", out], check=True, env=env)
    summary = json.load(open(os.path.join(out, "summary.json")))
    samples, current = [], None
    for row in csv.DictReader(open(os.path.join(out, "trajectory.csv"))):
        if row["t"] != current:
            samples.append([])
            current = row["t"]
        samples[-1].append(row)
    return summary, samples


def xy(row):
    return float(row["x"]), float(row["y"])


def dist(a, b):
    return math.hypot(a[0] - b[0], a[1] - b[1])


def metrics(summary, *keys):
    m = summary["metrics"]
    return ", ".join(f"{k} = {fmt(m[k])}" for k in keys)


def fmt(v):
    if v is None:
        return "null"
    if isinstance(v, bool):
        return str(v).lower()
    if isinstance(v, int):
        return str(v)
    return f"{v:.4g}"


def ring_edges(sample):
    p = [xy(r) for r in sample]
    return [dist(p[i], p[(i + 1) % len(p)]) for i in range(len(p))]


def spread(sample):
    xs = [float(r["x"]) for r in sample]
    ys = [float(r["y"]) for r in sample]
    return max(xs) - min(xs), max(ys) - min(ys)


def along_45(sample):
    return sum((float(r["x"]) + float(r["y"])) / math.sqrt(2) for r in sample) / len(sample)


def f1():
    s, traj = run("paper/fig2")
    final = traj[-1]
    centre = (sum(xy(r)[0] for r in final) / 4, sum(xy(r)[1] for r in final) / 4)
    print(f"  atan2: {metrics(s, 'formation_error', 'converged', 'convergence_time')}; meeting "
          f"point ({centre[0]:.3f}, {centre[1]:.3f}), {dist(centre, (2.75, -1.75)):.2f} m from the "
          f"initial centroid (2.75, -1.75)")
    s, traj = run("paper/fig2", "controller.bearing=arctan", "duration=20")
    dx, dy = spread(traj[-1])
    print(f"  arctan: final x-spread {dx:.3f} m, y-spread {dy:.3f} m; "
          f"{metrics(s, 'formation_error', 'converged')}")


def f2():
    for sets in ((), ("controller.c=4",),
                 ("graph={edges: [[0, 1, 2], [1, 2, 3], [2, 3, 2], [3, 0, 3]]}",)):
        s, traj = run("paper/fig3", *sets)
        edges = ", ".join(f"{e:.4f}" for e in ring_edges(traj[-1]))
        print(f"  final ring edges {edges} m; {metrics(s, 'formation_error', 'tolerance')}")


def f3():
    for sign in ("corrected", "printed"):
        s, traj = run("paper/fig3", f"controller.theta_d_sign={sign}")
        print(f"  {sign}: {metrics(s, 'centroid_speed', 'heading_error', 'formation_error', 'converged')}")


def f4():
    env = dict(os.environ, SWARMBOX_SCENARIOS=os.path.join(ROOT, "scenarios"))
    command = ["swarmbox", "check", "paper/fig2", "--set", "controller.law=formation"]
    print("  $ " + " ".join(command))
    check = subprocess.run([EXE] + command[1:], capture_output=True, text=True, env=env)
    for line in (check.stdout + check.stderr).splitlines():
        if "complete graph" in line:
            print("    " + line.strip())
    s, traj = run("paper/fig2", "controller.law=formation", "controller.c=8", "duration=40")
    print(f"  complete graph: {metrics(s, 'formation_error', 'converged')}")
    s, traj = run("paper/fig2", "controller.law=formation", "controller.c=8", "duration=40",
                  "graph=ring")
    print(f"  ring: {metrics(s, 'formation_error', 'converged', 'convergence_time')}")


def f5():
    s, traj = run("paper/fig5")
    final = traj[-1]
    edges = ", ".join(f"{e:.4f}" for e in ring_edges(final))
    p = [xy(r) for r in final]
    diameter = max(dist(a, b) for a in p for b in p)
    print(f"  graph: sides {edges} m, group diameter {diameter:.3f} m; "
          f"{metrics(s, 'formation_error', 'converged')}")
    s, traj = run("paper/fig5", "controller.sensing=nearest")
    p = [xy(r) for r in traj[-1]]
    nearest = [min((j for j in range(4) if j != i), key=lambda j: dist(p[i], p[j])) for i in range(4)]
    mutual = sum(nearest[nearest[i]] == i for i in range(4))
    diameter = max(dist(a, b) for a in p for b in p)
    gaps = ", ".join(f"{dist(p[i], p[nearest[i]]):.4f}" for i in range(4))
    print(f"  nearest: nearest robot of each {nearest}, distances {gaps} m, {mutual} of 4 mutual, "
          f"group diameter {diameter:.2f} m; {metrics(s, 'formation_error', 'converged')}")


def fig7_line(label, sets):
    s, traj = run("paper/fig7", *sets)
    beyond_circle = along_45(traj[-1]) - (11.52 + 18.42) / math.sqrt(2)
    print(f"  {label}: {metrics(s, 'avoidance_switches', 'converged', 'convergence_time', 'obstacle_contacts', 'centroid_speed')}; "
          f"final centroid {beyond_circle:+.1f} m along 45deg from the circle's centre")
    return s, traj


def f6():
    fig7_line("default (min_dwell 0.5 s)", ())
    fig7_line("pure switch", ("avoidance.min_dwell=0", "avoidance.r_exit="))


def f6b():
    s, traj = fig7_line("alpha heading_to_obstacle", ("avoidance.alpha=heading_to_obstacle",))
    avoid = [float(r["u"]) for sample in traj for r in sample if r["mode"] == "avoid"]
    reversing = sum(u < 0 for u in avoid)
    print(f"    avoid-mode samples: {len(avoid)}, with u < 0 (reversing): {reversing}")
    s, traj = run("paper/fig7")
    avoid = [float(r["u"]) for sample in traj for r in sample if r["mode"] == "avoid"]
    print(f"  default obstacle_to_heading: avoid-mode samples {len(avoid)}, with u < 0: "
          f"{sum(u < 0 for u in avoid)}")


def f7():
    for gap in (0.01, 0.45):
        kd = 1 - math.exp(8 - gap ** 2)
        print(f"  k_d of two robots {gap} m apart with c = 8: 1 - exp(8 - {gap ** 2:.4g}) = {kd:.1f}")
    cases = (("0.01", "kinematic", ()), ("0.45", "kinematic", ()),
             ("0.45", "kinematic", ("controller.gain_limit=10",)), ("0.45", "box2d", ()))
    for gap, physics, extra in cases:
        two = f"robots.poses=[[0, 0, 0], [{gap}, 0, 3.141592653589793]]"
        s, traj = run("paper/fig2", "controller.law=formation", "controller.c=8", "duration=5",
                      "record.every=0.01", two, *extra, physics=physics)
        rows = [r for sample in traj for r in sample]
        u_cmd = max(abs(float(r["u_cmd"])) for r in rows)
        u = max(abs(float(r["u"])) for r in rows)
        print(f"  {gap} m, {physics} {' '.join(extra)}: largest |u_cmd| {u_cmd:.3g} m/s, largest "
              f"|u| {u:.3g} m/s (every 0.01 s); "
              f"{metrics(s, 'formation_error', 'max_slip', 'skid_events')}")


def f8():
    s, traj = run("paper/fig3")
    base = [xy(r) for r in traj[-1]]
    print(f"  fig3: robot 0 final theta {float(traj[-1][0]['theta']):.6f} rad; "
          f"{metrics(s, 'formation_error', 'heading_error')}")
    s, traj = run("paper/fig3", "robots.poses.0.2=405deg")
    moved = max(dist(a, xy(r)) for a, r in zip(base, traj[-1]))
    turned = float(traj[-1][0]["theta"]) - math.radians(405)
    print(f"  robot 0 at 405deg (the same pose): it turns {math.degrees(turned):.1f} deg in all; "
          f"final positions differ by up to {moved:.2f} m; {metrics(s, 'formation_error', 'heading_error')}")


FINDINGS = {"1": f1, "2": f2, "3": f3, "4": f4, "5": f5, "6": f6, "6b": f6b, "7": f7, "8": f8}


def main():
    global EXE
    if len(sys.argv) < 2:
        sys.exit(__doc__)
    EXE = os.path.realpath(sys.argv[1])
    chosen = sys.argv[2:] or list(FINDINGS)
    for key in chosen:
        print(f"#{key}")
        FINDINGS[key]()


if __name__ == "__main__":
    main()
