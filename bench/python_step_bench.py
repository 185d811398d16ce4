#!/usr/bin/python3
"""Per-step cost of the Python Simulation against the same run inside C++ (docs/python.md).

    PYTHONPATH=build/python /usr/bin/python3 bench/python_step_bench.py [--robots 100 10000]

For each size: a formation-law (9) swarm on a random disk, kinematic backend, 4-nearest graph.
Prints wall ms per step of the C++ step loop (swarmbox.run's wall_seconds, the loop alone), of
Simulation.step() (the built-in law, one Python call per step), of Simulation.step(commands) with
a fixed (n, 2) array, and of observe(). Fastest of --repeats (least disturbed by other work).
"""
import argparse
import statistics
import tempfile
import time

import numpy as np

import swarmbox

SCENARIO = """name: bench-{n}
duration: {duration}
dt: 0.01
seed: 3
physics: kinematic
robots:
  generate: {{count: {n}, layout: random_disk, radius: {radius}, min_spacing: 1.0}}
graph: {{k_nearest: 4}}
controller: {{law: formation, c: 4.0}}
record: {{every: 0.1}}
"""


def per_step(fn, steps):
    start = time.perf_counter()
    fn()
    return 1e3 * (time.perf_counter() - start) / steps


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--robots", type=int, nargs="+", default=[100, 10000])
    parser.add_argument("--repeats", type=int, default=3)
    args = parser.parse_args()
    for n in args.robots:
        steps = 400 if n <= 1000 else 40
        radius = (4.0 * n / np.pi) ** 0.5
        with tempfile.NamedTemporaryFile("w", suffix=".yaml") as f:
            f.write(SCENARIO.format(n=n, duration=steps * 0.01, radius=radius))
            f.flush()
            rows = {"run (C++ loop)": [], "step()": [], "step(commands)": [], "observe()": []}
            for _ in range(args.repeats):
                rows["run (C++ loop)"].append(1e3 * swarmbox.run(f.name).wall_seconds / steps)
                sim = swarmbox.Simulation(f.name)
                rows["step()"].append(per_step(lambda: [sim.step() for _ in range(steps)], steps))
                sim = swarmbox.Simulation(f.name)
                commands = np.tile([0.1, 0.0], (n, 1))
                rows["step(commands)"].append(
                    per_step(lambda: [sim.step(commands) for _ in range(steps)], steps))
                sim = swarmbox.Simulation(f.name)
                rows["observe()"].append(per_step(lambda: [sim.observe() for _ in range(20)], 20))
        for name, values in rows.items():
            print(f"{n:6d} robots  {name:16s} {min(values):9.4f} ms/step "
                  f"(median {statistics.median(values):.4f}, max {max(values):.4f})")


if __name__ == "__main__":
    main()
