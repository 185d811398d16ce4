#!/usr/bin/python3
"""Pass rate of an obstacle course over seeds (scenarios/courses/, obstacles: - generate).

Runs `swarmbox sweep SCENARIO --seeds N --save-runs` (each seed another generated field) and
counts a run as passed when all four hold:
  - no obstacle contact and no robot contact (summary.json obstacle_contacts, robot_contacts);
  - `converged` (for formation_travel: formation, heading and centroid speed within their
    tolerances from convergence_time to the end, docs/metrics.md);
  - past the field: the final centroid lies beyond every obstacle along theta_d (its projection
    on (cos theta_d, sin theta_d) exceeds that of every obstacle point).
Prints one line per run and the totals, with how many runs failed each condition.
With --explain, a failed run's line also says what kind of failure it is, from trajectory.csv:
  - `held`: a robot held at an obstacle: in mode avoid for at least half of the last 20 s and
    moved less than 2 m in them (its id, where, how far behind the centroid along theta_d, that
    share, and its mean u_cmd there);
  - `stall`: the group's centroid moved less than 1 m in the last 20 s;
  - `other`: neither (e.g. a folded ring travelling on, or converging too late).
--keep DIR keeps the sweep (DIR/runs/<id>/ has each run's files).

  scripts/course-pass.py build/app/swarmbox courses/fig3-course --seeds 100 -j 2
  scripts/course-pass.py build/app/swarmbox courses/ring12-course --seeds 20 --set seed=1001 --explain

Exit 0 whatever the outcome (1 when the sweep itself fails).
"""
import argparse
import csv
import math
import os
import re
import subprocess
import sys
import tempfile

NUMBER = r"-?[0-9]+(?:\.[0-9]*)?(?:[eE][+-]?[0-9]+)?"


def field_reach(scenario_yaml, theta_d):
    """The largest projection of any obstacle point on the direction theta_d (None: none)."""
    ux, uy = math.cos(theta_d), math.sin(theta_d)
    reach = None

    def seen(value):
        nonlocal reach
        reach = value if reach is None else max(reach, value)

    in_obstacles = False
    for line in open(scenario_yaml):
        if line.startswith("obstacles:"):
            in_obstacles = True
            continue
        if in_obstacles and not line.startswith(" "):
            break
        if not in_obstacles or not line.strip().startswith("- {"):
            continue
        numbers = [float(x) for x in re.findall(NUMBER, line.split("{", 1)[1])]
        if "{circle:" in line:
            cx, cy, r = numbers[:3]
            seen(cx * ux + cy * uy + r)
        elif "{box:" in line:
            cx, cy, w, h, a = numbers[:5]
            c, s = math.cos(a), math.sin(a)
            for sx, sy in ((1, 1), (1, -1), (-1, 1), (-1, -1)):
                x = cx + c * sx * w / 2 - s * sy * h / 2
                y = cy + s * sx * w / 2 + c * sy * h / 2
                seen(x * ux + y * uy)
        elif "{polygon:" in line:
            for x, y in zip(numbers[0::2], numbers[1::2]):
                seen(x * ux + y * uy)
    return reach


def theta_d_of(scenario_yaml):
    for line in open(scenario_yaml):
        match = re.match(r"\s+theta_d:\s*(" + NUMBER + ")", line)
        if match:
            return float(match.group(1))
    return 0.0


def final_centroid(trajectory_csv):
    rows = list(csv.DictReader(open(trajectory_csv)))
    last_t = rows[-1]["t"]
    last = [r for r in rows if r["t"] == last_t]
    return (sum(float(r["x"]) for r in last) / len(last), sum(float(r["y"]) for r in last) / len(last))


def explain(trajectory_csv, theta_d):
    """What kind of failure a run is (see the module doc)."""
    rows = list(csv.DictReader(open(trajectory_csv)))
    t_end = float(rows[-1]["t"])
    ux, uy = math.cos(theta_d), math.sin(theta_d)
    final = {}
    for r in rows:
        if r["t"] == rows[-1]["t"]:
            final[int(r["robot"])] = (float(r["x"]), float(r["y"]))
    count = len(final)
    cx = sum(p[0] for p in final.values()) / count
    cy = sum(p[1] for p in final.values()) / count
    start = {}
    for r in rows:
        if float(r["t"]) >= t_end - 20.0 - 1e-9:
            start.setdefault(int(r["robot"]), (float(r["x"]), float(r["y"])))
    sx = sum(p[0] for p in start.values()) / len(start)
    sy = sum(p[1] for p in start.values()) / len(start)
    parts = []
    for i, (x, y) in sorted(final.items()):
        late = [r for r in rows if int(r["robot"]) == i and float(r["t"]) >= t_end - 20.0]
        avoid = sum(r["mode"] == "avoid" for r in late) / max(1, len(late))
        moved = math.hypot(x - start[i][0], y - start[i][1])
        if avoid < 0.5 or moved > 2.0:
            continue
        behind = (cx - x) * ux + (cy - y) * uy
        u_cmd = sum(float(r["u_cmd"]) for r in late) / max(1, len(late))
        parts.append(f"robot {i} at ({x:.1f}, {y:.1f}) {behind:.1f} m behind the centroid, "
                     f"avoid {avoid:.0%}, moved {moved:.2f} m, u_cmd {u_cmd:.2f}")
    if parts:
        return "held: " + "; ".join(parts)
    if math.hypot(cx - sx, cy - sy) < 1.0:
        return f"stall: centroid at ({cx:.1f}, {cy:.1f}) moved {math.hypot(cx - sx, cy - sy):.2f} m in 20 s"
    return "other"


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("swarmbox")
    parser.add_argument("scenario")
    parser.add_argument("--seeds", type=int, default=20)
    parser.add_argument("-j", type=int, default=2)
    parser.add_argument("--set", action="append", default=[], help="KEY=VALUE, repeatable")
    parser.add_argument("--quiet", action="store_true", help="totals only")
    parser.add_argument("--explain", action="store_true", help="say what kind each failure is")
    parser.add_argument("--keep", metavar="DIR", help="keep the sweep in DIR (a new directory)")
    args = parser.parse_args()
    with tempfile.TemporaryDirectory() as work:
        out = args.keep if args.keep else os.path.join(work, "sweep")
        command = [args.swarmbox, "sweep", args.scenario, "--seeds", str(args.seeds), "-j",
                   str(args.j), "--save-runs", "-q", "-o", out]
        for value in args.set:
            command += ["--set", value]
        done = subprocess.run(command, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
        if done.returncode != 0:
            sys.stderr.write(done.stderr)
            return 1
        rows = sorted(csv.DictReader(open(os.path.join(out, "results.csv"))),
                      key=lambda r: int(r["seed"]))
        failed = {"contact": 0, "converged": 0, "past": 0, "error": 0}
        passed = 0
        for row in rows:
            if row["status"] != "ok":
                failed["error"] += 1
                print(f"seed {row['seed']}: {row['status']} {row['error']}")
                continue
            run = os.path.join(out, "runs", row["run_id"])
            scenario = os.path.join(run, "scenario.yaml")
            theta_d = theta_d_of(scenario)
            reach = field_reach(scenario, theta_d)
            cx, cy = final_centroid(os.path.join(run, "trajectory.csv"))
            along = cx * math.cos(theta_d) + cy * math.sin(theta_d)
            contact = int(float(row["robot_contacts"])) + int(float(row["obstacle_contacts"])) > 0
            converged = row["converged"] == "1"
            past = reach is None or along > reach
            failed["contact"] += contact
            failed["converged"] += not converged
            failed["past"] += not past
            ok = not contact and converged and past
            passed += ok
            if not args.quiet:
                print(f"seed {row['seed']}: {'pass' if ok else 'FAIL'}  robot_contacts "
                      f"{row['robot_contacts']} obstacle_contacts {row['obstacle_contacts']} "
                      f"converged {row['converged']} centroid {along:.1f} m along theta_d, "
                      f"field to {reach if reach is None else round(reach, 1)} m"
                      + ("" if ok or not args.explain else
                         "  [" + explain(os.path.join(run, "trajectory.csv"), theta_d)
                         + "]"))
        print(f"{args.scenario}: {passed}/{len(rows)} passed; failed: contacts {failed['contact']}, "
              f"not converged {failed['converged']}, not past the field {failed['past']}, "
              f"run errors {failed['error']}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
