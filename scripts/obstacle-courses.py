#!/usr/bin/python3
"""Random obstacle courses for a travelling formation, written as explicit scenario files from
seeds, run with one swarmbox binary, and scored (docs/avoidance.md, docs/reproduction.md #10).

  scripts/obstacle-courses.py build/app/swarmbox --family fig3 --courses 100 [--strategy paper]

A course: the group starts near its formation, heading along theta_d, and a field of convex
obstacles (circles, boxes, convex polygons) lies across its path; the whole scene is turned by a
random angle. A course is PASSED when the run ends with 0 obstacle contacts, 0 robot contacts,
`converged` (formation, heading and centroid speed within tolerance, held to the end) and the
centroid past the far edge of the field. Families:
  fig3     the 4-robot group of paper/fig3 (ring, c = 8, u_d = 0.5), 3-5 obstacles of 0.4-2.5 m
  ring12   12 robots on a ring graph (c = 4), 4-7 obstacles of 0.4-2.5 m across an 11 m band
  heldout  the fig3 group (or ring12 with --robots 12) on a different generator: obstacles on a
           jittered lattice, polygons of 3-8 vertices, thin boxes, seeds from 10000, and the
           scene turned only by angles near the axes' diagonals and their mirror images
  corridor the 12-robot ring through a 9 m wide corridor of two walls and boxes inside an arena
Prints one line per course and the pass rate; --keep DIR keeps the scenario files and outputs.
"""
import argparse
import json
import math
import os
import random
import subprocess
import sys
import tempfile


def polygon(rng, center, size, vertices):
    """A convex polygon: `vertices` points on an ellipse of diameter `size`, in order."""
    step = 2 * math.pi / vertices  # jittered even spacing: no two vertices close together
    angles = [step * (i + rng.uniform(-0.3, 0.3)) for i in range(vertices)]
    a, b = size / 2, size / 2 * rng.uniform(0.5, 1.0)
    turn = rng.uniform(0, math.pi)
    points = []
    for t in angles:
        x, y = a * math.cos(t), b * math.sin(t)
        points.append((center[0] + x * math.cos(turn) - y * math.sin(turn),
                       center[1] + x * math.sin(turn) + y * math.cos(turn)))
    return points


def make_obstacle(rng, center, size, kind, thin=False):
    """(kind, data, bounding radius) in the course frame."""
    if kind == "circle":
        return ("circle", (center, size / 2), size / 2)
    if kind == "box":
        w = size
        h = size * (rng.uniform(0.15, 0.35) if thin else rng.uniform(0.4, 1.0))
        return ("box", (center, (w, h), rng.uniform(0, math.pi)), math.hypot(w, h) / 2)
    return ("polygon", polygon(rng, center, size, rng.randint(3, 8) if thin else 5), size / 2)


def field(rng, count, x_range, y_range, heldout):
    """Non-overlapping obstacles, bounding circles at least 1.2 m apart (a robot fits between)."""
    obstacles = []
    if heldout:  # a jittered lattice: columns along the path, rows across it
        cols = max(2, count // 2 + 1)
        rows = max(2, math.ceil(count / cols) + 1)
        cells = [(c, r) for c in range(cols) for r in range(rows)]
        rng.shuffle(cells)
        for c, r in cells:
            if len(obstacles) == count:
                break
            size = rng.uniform(0.4, 2.5)
            cx = x_range[0] + (c + 0.5) * (x_range[1] - x_range[0]) / cols + rng.uniform(-0.8, 0.8)
            cy = y_range[0] + (r + 0.5) * (y_range[1] - y_range[0]) / rows + rng.uniform(-0.8, 0.8)
            o = make_obstacle(rng, (cx, cy), size, rng.choice(["circle", "box", "polygon"]), True)
            if all(math.dist((cx, cy), p) >= o[2] + q + 1.2 for p, q in [(b[3], b[2]) for b in obstacles]):
                obstacles.append(o + ((cx, cy),))
        return obstacles
    tries = 0
    while len(obstacles) < count and tries < 10000:
        tries += 1
        size = rng.uniform(0.4, 2.5)
        c = (rng.uniform(*x_range), rng.uniform(*y_range))
        o = make_obstacle(rng, c, size, rng.choice(["circle", "box", "polygon"]))
        if all(math.dist(c, b[3]) >= o[2] + b[2] + 1.2 for b in obstacles):
            obstacles.append(o + (c,))
    return obstacles


def turn(p, psi):
    c, s = math.cos(psi), math.sin(psi)
    return (c * p[0] - s * p[1], s * p[0] + c * p[1])


def course(family, seed, robots):
    """(scenario text, travel direction psi, far edge of the field along it, m)."""
    heldout = family == "heldout"
    rng = random.Random(seed + (10000 if heldout else 0))
    if heldout:
        psi = rng.choice([1, 3, 5, 7]) * math.pi / 4 + rng.uniform(-0.3, 0.3)
        psi *= rng.choice([1, -1])
    elif family == "corridor":
        psi = 0.0  # the arena is axis-aligned: the corridor runs along x
    else:
        psi = rng.uniform(-math.pi, math.pi)
    ring12 = family in ("ring12", "corridor") or (heldout and robots == 12)
    if ring12:
        n, spacing, u_d = 12, 2.0, 0.5
        radius = spacing / (2 * math.sin(math.pi / n))
        start = [(radius * math.cos(2 * math.pi * i / n), radius * math.sin(2 * math.pi * i / n))
                 for i in range(n)]
        count = rng.randint(4, 7)
        x_range, y_range = (radius + 5, radius + 20), (-radius - 1.5, radius + 1.5)
    else:
        n, spacing, u_d = 4, math.sqrt(8.0), 0.5
        h = spacing / 2
        start = [(-h, -h), (h, -h), (h, h), (-h, h)]  # ring 0->1->2->3->0: the square's sides
        count = rng.randint(3, 5)
        x_range, y_range = (6.0, 20.0), (-3.0, 3.0)
    poses = []
    for x, y in start:
        x, y = x + rng.uniform(-0.3, 0.3), y + rng.uniform(-0.3, 0.3)
        px, py = turn((x, y), psi)
        poses.append((px, py, psi + rng.uniform(-0.3, 0.3)))
    lines = []
    far = 0.0
    if family == "corridor":
        # Two long walls 9 m apart across the whole way, two boxes in the corridor, an arena.
        width = 2 * radius + 1.2
        obstacles = []
        for sign in (1, -1):
            obstacles.append(("box", ((20.0, sign * (width / 2 + 0.5)), (50.0, 1.0), 0.0), 0, (0, 0)))
        obstacles.append(("box", ((radius + 9, 1.5), (1.2, 1.2), 0.4), 0, (0, 0)))
        obstacles.append(("circle", ((radius + 15, -1.8), 0.6), 0, (0, 0)))
        far = radius + 16
    else:
        obstacles = field(rng, count, x_range, y_range, heldout)
    for kind, data, bound, *_ in obstacles:
        if kind == "circle":
            (cx, cy), r = data
            x, y = turn((cx, cy), psi)
            lines.append(f"  - {{circle: {{center: [{x:.4f}, {y:.4f}], radius: {r:.4f}}}}}")
            far = max(far, cx + r) if family != "corridor" else far
        elif kind == "box":
            (cx, cy), (w, hh), a = data
            x, y = turn((cx, cy), psi)
            lines.append(f"  - {{box: {{center: [{x:.4f}, {y:.4f}], size: [{w:.4f}, {hh:.4f}], "
                         f"angle: {a + psi:.6f}}}}}")
            if family != "corridor":
                far = max(far, cx + math.hypot(w, hh) / 2)
        else:
            pts = [turn(p, psi) for p in data]
            lines.append("  - {polygon: [" + ", ".join(f"[{x:.4f}, {y:.4f}]" for x, y in pts) + "]}")
            far = max(far, max(p[0] for p in data))
    far_start = max(p[0] for p in start)
    duration = math.ceil((far + 8 - 0) / u_d / 10) * 10 + 30
    text = [f"name: course-{family}-{seed}", f"duration: {duration}", "dt: 0.01", f"seed: {seed}",
            "robots:", "  poses:"]
    text += [f"    - [{x:.4f}, {y:.4f}, {t:.6f}]" for x, y, t in poses]
    text += ["graph: ring", "controller:", "  law: formation_travel", f"  c: {spacing ** 2:.6f}",
             f"  u_d: {u_d}", f"  theta_d: {psi:.6f}"]
    text += ["avoidance: {}", "sensor: {rays: 36, range: 3.0}", "obstacles:"] + lines
    if family == "corridor":
        text += ["arena: {min: [-15, -15], max: [75, 15]}"]
    text += ["record: {every: 0.1}"]
    del far_start
    return "\n".join(text) + "\n", psi, far


def score(out, psi, far, robots):
    with open(os.path.join(out, "summary.json")) as f:
        m = json.load(f)["metrics"]
    last = {}
    with open(os.path.join(out, "trajectory.csv")) as f:
        next(f)
        for line in f:
            t, i, x, y = line.split(",")[:4]
            last[int(i)] = (float(x), float(y))
    cx = sum(p[0] for p in last.values()) / len(last)
    cy = sum(p[1] for p in last.values()) / len(last)
    along = cx * math.cos(psi) + cy * math.sin(psi)
    past = along > far
    ok = (m["obstacle_contacts"] == 0 and m["robot_contacts"] == 0 and m["converged"] and past)
    return ok, m, along


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawTextHelpFormatter)
    ap.add_argument("exe")
    ap.add_argument("--family", default="fig3", choices=["fig3", "ring12", "heldout", "corridor"])
    ap.add_argument("--courses", type=int, default=100)
    ap.add_argument("--first", type=int, default=1, help="first seed")
    ap.add_argument("--robots", type=int, default=4, choices=[4, 12], help="heldout: the group")
    ap.add_argument("--strategy", default=None, help="avoidance.strategy (default: the file's)")
    ap.add_argument("--physics", default=None, choices=["box2d", "kinematic"])
    ap.add_argument("--set", action="append", default=[], help="extra --set for every run")
    ap.add_argument("--keep", default=None, help="keep scenarios and outputs in this folder")
    ap.add_argument("--jobs", type=int, default=1)
    args = ap.parse_args()
    work = args.keep or tempfile.mkdtemp(prefix="courses-")
    os.makedirs(work, exist_ok=True)
    runs = []
    for seed in range(args.first, args.first + args.courses):
        text, psi, far = course(args.family, seed, args.robots)
        path = os.path.join(work, f"{args.family}-{seed}.yaml")
        with open(path, "w") as f:
            f.write(text)
        command = [args.exe, "run", path, "--no-png", "-q", "-o", os.path.join(work, f"{args.family}-{seed}")]
        if args.strategy:
            command += ["--set", f"avoidance.strategy={args.strategy}"]
        if args.physics:
            command += ["--physics", args.physics]
        for s in args.set:
            command += ["--set", s]
        runs.append((seed, psi, far, command))
    passed = 0
    fails = {"obstacle": 0, "robot": 0, "converged": 0, "past": 0}
    pending = []
    results = {}

    def finish(seed, psi, far, proc):
        if proc.wait() != 0:
            sys.exit(f"obstacle-courses.py: run of course {seed} failed: {proc.stderr.read()}")
        results[seed] = score(os.path.join(work, f"{args.family}-{seed}"), psi, far, args.robots)

    for seed, psi, far, command in runs:
        pending.append((seed, psi, far, subprocess.Popen(command, stderr=subprocess.PIPE, text=True)))
        while len(pending) >= args.jobs:
            finish(*pending.pop(0))
    while pending:
        finish(*pending.pop(0))
    for seed, psi, far, _ in runs:
        ok, m, along = results[seed]
        passed += ok
        fails["obstacle"] += m["obstacle_contacts"] > 0
        fails["robot"] += m["robot_contacts"] > 0
        fails["converged"] += not m["converged"]
        fails["past"] += along <= far
        print(f"{args.family} {seed:5d} {'pass' if ok else 'FAIL'} obstacle_contacts={m['obstacle_contacts']} "
              f"robot_contacts={m['robot_contacts']} converged={m['converged']} "
              f"heading_error={m['heading_error']:.3g} along={along:.1f} far={far:.1f}")
    print(f"{args.family}: {passed}/{len(runs)} passed ({100.0 * passed / len(runs):.0f} %); "
          f"failing: {fails['obstacle']} with obstacle contacts, {fails['robot']} with robot "
          f"contacts, {fails['converged']} not converged, {fails['past']} not past the field")


if __name__ == "__main__":
    main()
