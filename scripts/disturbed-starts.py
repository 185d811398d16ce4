#!/usr/bin/python3
"""Law (11) from disturbed starts, no obstacles: does each run return to the formation on heading?

Writes N scenarios of the Fig. 3 group (4 robots, ring graph: robot i hears i + 1 mod 4,
c = 8, u_d = 0.5 m/s, theta_d uniform in [0, 2 pi)), each started in one of four disturbed
states, in turn by index (seed k uses Random(seed_base + k), so a run is reproducible):
  - random:    positions uniform in a 10 m square about the origin (at least 0.6 m apart),
               headings uniform;
  - folded:    the stalled shape of docs/reproduction.md #14, a rhombus with every ring edge at
               sqrt(c) folded until two opposite robots are 0.7 to 1.6 m apart, headings up to
               2.5 rad off theta_d;
  - reversed:  the formation's square, every heading theta_d + pi +- 0.3 rad;
  - perturbed: the square, positions moved by N(0, 0.7 m) each axis, headings up to pi off;
the scene (poses and theta_d) turned by a random angle. Runs each with `swarmbox run` for
--duration s for every --forms value and prints, per form, how many runs ended `converged`
(summary.json: formation, heading and centroid speed within their tolerances from
convergence_time to the end, docs/metrics.md) and how many had robot contacts.

  scripts/disturbed-starts.py build/app/swarmbox --count 100 --forms invariant,bounded
  scripts/disturbed-starts.py build/app/swarmbox --count 100 --physics box2d --avoidance

Exit 0 whatever the outcome (1 when a run fails).
"""
import argparse
import concurrent.futures
import json
import math
import os
import random
import subprocess
import sys
import tempfile

KINDS = ["random", "folded", "reversed", "perturbed"]
SIDE = math.sqrt(8.0)  # c = 8


def start(kind, rng):
    """Poses [(x, y, theta)] with theta_d = 0 (the caller turns the scene)."""
    square = [(-SIDE / 2, -SIDE / 2), (SIDE / 2, -SIDE / 2), (SIDE / 2, SIDE / 2), (-SIDE / 2, SIDE / 2)]
    if kind == "random":
        points = []
        while len(points) < 4:
            p = (rng.uniform(-5, 5), rng.uniform(-5, 5))
            if all(math.dist(p, q) >= 0.6 for q in points):
                points.append(p)
        return [(x, y, rng.uniform(-math.pi, math.pi)) for x, y in points]
    if kind == "folded":
        q = rng.uniform(0.7, 1.6)  # short diagonal, robots 0 and 2
        p = 2 * math.sqrt(SIDE * SIDE - (q / 2) ** 2)  # long diagonal, robots 1 and 3
        a = rng.uniform(-math.pi, math.pi)  # the rhombus's orientation
        c, s = math.cos(a), math.sin(a)
        local = [(-q / 2, 0), (0, -p / 2), (q / 2, 0), (0, p / 2)]
        return [(c * x - s * y, s * x + c * y, rng.uniform(-2.5, 2.5)) for x, y in local]
    if kind == "reversed":
        return [(x, y, math.pi + rng.uniform(-0.3, 0.3)) for x, y in square]
    return [(x + rng.gauss(0, 0.7), y + rng.gauss(0, 0.7), rng.uniform(-math.pi, math.pi))
            for x, y in square]


def scenario_text(k, kind, poses, theta_d, duration, avoidance):
    lines = [f"name: disturbed-{k}-{kind}", f"duration: {duration}", "dt: 0.01", "seed: 1",
             "robots:", "  poses:"]
    lines += [f"    - [{x!r}, {y!r}, {t!r}]" for x, y, t in poses]
    lines += ["graph: ring", "controller:", "  law: formation_travel", "  c: 8.0", "  u_d: 0.5",
              f"  theta_d: {theta_d!r}"]
    if avoidance:
        lines.append("avoidance: {}")
    lines.append("record: {every: 0.5}")
    return "\n".join(lines) + "\n"


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("swarmbox")
    parser.add_argument("--count", type=int, default=40, help="starts (default 40, 10 of each kind)")
    parser.add_argument("--seed-base", type=int, default=1)
    parser.add_argument("--physics", default="kinematic", choices=["kinematic", "box2d"])
    parser.add_argument("--duration", type=float, default=60.0)
    parser.add_argument("--forms", default="invariant,bounded")
    parser.add_argument("--avoidance", action="store_true", help="add `avoidance: {}` (default strategy)")
    parser.add_argument("--set", action="append", default=[], help="extra --set for every run")
    parser.add_argument("-j", type=int, default=2)
    parser.add_argument("--quiet", action="store_true", help="totals only")
    parser.add_argument("--keep", help="write the scenarios and runs into this folder (else a temporary one)")
    args = parser.parse_args()
    exe = os.path.realpath(args.swarmbox)
    forms = args.forms.split(",")
    with tempfile.TemporaryDirectory() as temporary:
        work = args.keep or temporary
        os.makedirs(work, exist_ok=True)
        jobs = []
        for k in range(args.count):
            rng = random.Random(args.seed_base + k)
            kind = KINDS[k % len(KINDS)]
            poses = start(kind, rng)
            psi = rng.uniform(0, 2 * math.pi)  # the scene's turn = theta_d
            c, s = math.cos(psi), math.sin(psi)
            turned = [(c * x - s * y, s * x + c * y, t + psi) for x, y, t in poses]
            path = os.path.join(work, f"s{k}.yaml")
            with open(path, "w") as f:
                f.write(scenario_text(k, kind, turned, psi, args.duration, args.avoidance))
            for form in forms:
                jobs.append((k, kind, form, path, os.path.join(work, f"s{k}-{form}")))

        def run(job):
            k, kind, form, path, out = job
            command = [exe, "run", path, "--no-png", "-q", "-o", out, "--set",
                       f"physics={args.physics}", "--set", f"controller.form={form}"]
            for value in args.set:
                command += ["--set", value]
            done = subprocess.run(command, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
            if done.returncode != 0:
                return job, None, done.stderr
            with open(os.path.join(out, "summary.json")) as f:
                return job, json.load(f)["metrics"], ""

        with concurrent.futures.ThreadPoolExecutor(args.j) as pool:
            results = list(pool.map(run, jobs))
        failed = False
        totals = {form: {kind: [0, 0, 0] for kind in KINDS} for form in forms}  # converged, contacts, runs
        for (k, kind, form, _, _), m, error in results:
            if m is None:
                failed = True
                print(f"start {k} ({kind}) form {form}: run failed: {error.strip()}")
                continue
            t = totals[form][kind]
            t[0] += bool(m["converged"])
            t[1] += m["robot_contacts"] > 0
            t[2] += 1
            if not args.quiet:
                print(f"start {k:3d} {kind:9s} form {form:9s} converged {int(bool(m['converged']))} "
                      f"formation_error {m['formation_error']:.3g} m heading_error "
                      f"{m['heading_error']:.3g} rad centroid_speed {m['centroid_speed']:.3f} m/s "
                      f"robot_contacts {m['robot_contacts']}")
        for form in forms:
            per_kind = ", ".join(f"{kind} {t[0]}/{t[2]}" for kind, t in totals[form].items())
            converged = sum(t[0] for t in totals[form].values())
            runs = sum(t[2] for t in totals[form].values())
            contacts = sum(t[1] for t in totals[form].values())
            print(f"form {form}: {converged}/{runs} converged on heading at u_d ({per_kind}); "
                  f"{contacts} runs with robot contacts; {args.physics}, {args.duration:g} s"
                  f"{', avoidance: {}' if args.avoidance else ''}")
        return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
