#!/usr/bin/python3
"""Fig. 3's formation against range noise, message loss and delay (docs/noise.md, findings in
docs/reproduction.md #12): three `swarmbox sweep`s of paper/fig3 over seeds, their plots copied to
docs/noise_*.png, and per grid point the mean final formation error with its 95 % confidence
interval over seeds (Student t), the fraction of seeds that converged with its 95 % Wilson
interval, the fraction whose formation is held (final formation error below HELD m; fig3's
spacing is 2.83 m) and the mean convergence time.

  scripts/noise-findings.py build/app/swarmbox [SEEDS] [-j N]     # 20 seeds: about 3 min on 2 cores

Delay alone is deterministic (every seed gives the same run), so the delay sweep adds a small
range noise (0.01 m) for the seeds to differ: the confidence is over that noise.
"""
import csv
import math
import os
import shutil
import subprocess
import sys
import tempfile

HELD = 1.0  # m
ROOT = os.path.realpath(os.path.join(os.path.dirname(__file__), ".."))

# name, swept key and values, extra --sets
SWEEPS = [
    ("range", "noise.range_std=0:0.3:0.02", []),
    ("dropout", "comm.dropout=0:0.95:0.05", []),
    ("delay", "comm.delay=0:1:0.01", ["noise.range_std=0.01"]),
]

# two-sided 97.5 % Student t quantiles by degrees of freedom
T975 = {1: 12.706, 2: 4.303, 3: 3.182, 4: 2.776, 5: 2.571, 6: 2.447, 7: 2.365, 8: 2.306,
        9: 2.262, 10: 2.228, 11: 2.201, 12: 2.179, 14: 2.145, 19: 2.093, 29: 2.045}


def t975(df):
    keys = sorted(k for k in T975 if k <= df)
    return T975[keys[-1]] if keys else T975[1]


def wilson(k, n, z=1.96):
    if n == 0:
        return (float("nan"), float("nan"))
    p = k / n
    centre = (p + z * z / (2 * n)) / (1 + z * z / n)
    half = z * math.sqrt(p * (1 - p) / n + z * z / (4 * n * n)) / (1 + z * z / n)
    return (max(0.0, centre - half), min(1.0, centre + half))


def sweep(exe, name, param, sets, seeds, jobs, work):
    out = os.path.join(work, name)
    command = [exe, "sweep", "paper/fig3", "--param", param, "--seeds", str(seeds), "-j", jobs,
               "-q", "-o", out, "--plot", "formation_error", "--plot", "convergence_time"]
    for s in sets:
        command += ["--set", s]
    shown = " ".join(["swarmbox"] + command[1:command.index("-o")] +
                     [x for s in sets for x in ("--set", s)])
    print(f"\n### {name}: `{shown}`\n", flush=True)
    subprocess.run(command, check=True, cwd=ROOT)
    for metric in ("formation_error", "convergence_time"):
        shutil.copy(os.path.join(out, f"plot_{metric}.png"),
                    os.path.join(ROOT, "docs", f"noise_{name}_{metric}.png"))
    key = param.split("=")[0]
    points = {}
    with open(os.path.join(out, "results.csv"), newline="") as f:
        for row in csv.DictReader(f):
            if row["status"] != "ok":
                raise SystemExit(f"{name}: run {row['run_id']} failed: {row['error']}")
            points.setdefault(float(row[key]), []).append(row)
    print(f"| {key} | final formation_error, m: mean ± 95 % CI | converged (95 % Wilson) | "
          f"held, error < {HELD:g} m (95 % Wilson) | mean convergence_time, s |")
    print("|---|---|---|---|---|")
    lost = None
    broken = None
    for value in sorted(points):
        rows = points[value]
        errors = [float(r["formation_error"]) for r in rows]
        n = len(errors)
        mean = sum(errors) / n
        sd = math.sqrt(sum((e - mean) ** 2 for e in errors) / (n - 1)) if n > 1 else 0.0
        half = t975(n - 1) * sd / math.sqrt(n) if n > 1 else 0.0
        converged = [r for r in rows if r["converged"] == "1"]
        lo, hi = wilson(len(converged), n)
        times = [float(r["convergence_time"]) for r in converged if r["convergence_time"]]
        time_text = f"{sum(times) / len(times):.2f}" if times else "–"
        held = [e for e in errors if e < HELD]
        hlo, hhi = wilson(len(held), n)
        print(f"| {value:g} | {mean:.4g} ± {half:.2g} | {len(converged)}/{n} [{lo:.2f}, {hi:.2f}] | "
              f"{len(held)}/{n} [{hlo:.2f}, {hhi:.2f}] | {time_text} |")
        if lost is None and len(converged) * 2 < n:
            lost = value
        if broken is None and len(held) * 2 < n:
            broken = value
    # Per seed: the first swept value from which that seed never holds the formation again.
    by_seed = {}
    for value in sorted(points):
        for r in points[value]:
            by_seed.setdefault(r["seed"], []).append((value, float(r["formation_error"]) < HELD))
    thresholds = []
    for seed, held_at in by_seed.items():
        at = None
        for value, held in held_at:
            if held:
                at = None
            elif at is None:
                at = value
        if at is not None:
            thresholds.append(at)
    if len(thresholds) == len(by_seed) and len(thresholds) > 1:
        n = len(thresholds)
        mean = sum(thresholds) / n
        sd = math.sqrt(sum((t - mean) ** 2 for t in thresholds) / (n - 1))
        step = sorted(points)[1] - sorted(points)[0]
        if min(thresholds) == max(thresholds):
            print(f"\nPer seed, the {key} from which the formation stays lost: {mean:g} for every "
                  f"one of the {n} seeds (grid step {step:g})")
        else:
            print(f"\nPer seed, the {key} from which the formation stays lost: min "
                  f"{min(thresholds):g}, max {max(thresholds):g}, mean {mean:.4g} ± "
                  f"{t975(n - 1) * sd / math.sqrt(n):.2g} (95 % CI over {n} seeds; grid step {step:g})")
    for what, at in (("converge", lost), (f"hold the formation (error < {HELD:g} m)", broken)):
        if at is not None:
            print(f"\nFirst {key} at which fewer than half the seeds {what}: {at:g}")
        else:
            print(f"\nEvery {key} swept: at least half the seeds {what}")


def main():
    args = sys.argv[1:]
    if not args:
        raise SystemExit(__doc__)
    exe = os.path.realpath(args[0])
    jobs = "2"
    if "-j" in args:
        jobs = args[args.index("-j") + 1]
        del args[args.index("-j"):args.index("-j") + 2]
    seeds = int(args[1]) if len(args) > 1 else 20
    work = tempfile.mkdtemp(prefix="swarmbox-noise-")
    try:
        for name, param, sets in SWEEPS:
            sweep(exe, name, param, sets, seeds, jobs, work)
    finally:
        shutil.rmtree(work, ignore_errors=True)


if __name__ == "__main__":
    main()
