#!/usr/bin/python3
"""summary.json against docs/summary.schema.json, on real outputs of the swarmbox binary.

Runs every shipped scenario (scenarios/paper/*.yaml) on both backends, shortened to 20 s, plus a
one-robot run (min_separation is null there), and validates each summary.json against the
schema. Then checks that the runs covered both sides of every nullable key (so the schema's null
branches are exercised by real outputs, not only by hand) and that the schema rejects broken
copies of a real summary: a removed key, a mistyped value, an extra key.

  tests/docs/validate_summaries.py SWARMBOX_EXE            # the ctest SummaryJsonSchema
  tests/docs/validate_summaries.py --file out/x/summary.json [--file ...]   # check given files

Exit 0 = pass, 1 = fail, 77 = skipped (python3-jsonschema missing; with CI=true, as in
.ci/run, that is a failure: scripts/install-deps.sh installs it).
"""
import argparse
import copy
import glob
import json
import os
import subprocess
import sys
import tempfile

ROOT = os.path.realpath(os.path.join(os.path.dirname(__file__), "..", ".."))
SCHEMA = os.path.join(ROOT, "docs", "summary.schema.json")
NULLABLE = ("heading_error", "convergence_time", "min_separation", "heading_tolerance",
            "speed_tolerance")

try:
    import jsonschema
except ImportError:
    if os.environ.get("CI") == "true":
        print("summary schema test: FAIL (required under CI=true): python3-jsonschema is not "
              "installed (scripts/install-deps.sh installs it)")
        sys.exit(1)
    print("summary schema test: SKIP: python3-jsonschema is not installed "
          "(apt-get install python3-jsonschema, or scripts/install-deps.sh)")
    sys.exit(77)


def reject_constant(name):
    raise ValueError(f"{name} is not JSON")  # NaN, Infinity: json.load would accept them


def load_json(path):
    with open(path) as f:
        return json.load(f, parse_constant=reject_constant)


def problems(validator, document):
    return [f"{'/'.join(str(p) for p in e.absolute_path) or '(top)'}: {e.message}"
            for e in sorted(validator.iter_errors(document), key=lambda e: list(e.absolute_path))]


def run_cases(exe, work):
    """(name, summary) of every shipped scenario on both backends and a one-robot run."""
    scenarios = sorted(glob.glob(os.path.join(ROOT, "scenarios", "paper", "*.yaml")))
    if not scenarios:
        raise SystemExit("summary schema test: FAIL: no scenarios under scenarios/paper")
    cases = []
    for path in scenarios:
        for physics in ("kinematic", "box2d"):
            name = f"{os.path.basename(path)[:-5]}.{physics}"
            cases.append((name, path, ["--physics", physics, "--set", "duration=20"]))
    fig3 = os.path.join(ROOT, "scenarios", "paper", "fig3_formation_travel.yaml")
    cases.append(("one_robot.kinematic", fig3,
                  ["--set", "duration=1", "--set", "robots.poses=[[0, 0, 0]]"]))
    cases.append(("mixed_team.kinematic",
                  os.path.join(ROOT, "scenarios", "examples", "mixed_team.yaml"),
                  ["--physics", "kinematic", "--set", "duration=5"]))
    out = []
    for name, path, args in cases:
        folder = os.path.join(work, name)
        subprocess.run([exe, "run", path, "--no-png", "-q", "-o", folder] + args, check=True)
        out.append((name, load_json(os.path.join(folder, "summary.json"))))
    return out


def broken_copies(summary):
    """(what, document) pairs the schema must reject, made from one real summary."""
    def edit(what, change):
        doc = copy.deepcopy(summary)
        change(doc)
        return what, doc

    m = "metrics"
    return [
        edit("metrics.tolerance removed", lambda d: d[m].pop("tolerance")),
        edit("law removed", lambda d: d.pop("law")),
        edit("metrics removed", lambda d: d.pop(m)),
        edit("robot_contacts as a string", lambda d: d[m].update(robot_contacts="0")),
        edit("robot_contacts not whole", lambda d: d[m].update(robot_contacts=1.5)),
        edit("converged as a number", lambda d: d[m].update(converged=1)),
        edit("formation_error null", lambda d: d[m].update(formation_error=None)),
        edit("formation_error negative", lambda d: d[m].update(formation_error=-1.0)),
        edit("physics misspelt", lambda d: d.update(physics="box2D")),
        edit("seed as a string", lambda d: d.update(seed="1")),
        edit("an unknown metric", lambda d: d[m].update(settling_time=1.0)),
        edit("an unknown top-level key", lambda d: d.update(notes="x")),
        edit("metrics.formation_eror (mistyped key)",
             lambda d: d[m].update(formation_eror=d[m].pop("formation_error"))),
        edit("converged true with convergence_time null",
             lambda d: d[m].update(converged=True, convergence_time=None)),
        edit("converged false with a convergence_time",
             lambda d: d[m].update(converged=False, convergence_time=1.0)),
        edit("heading_error null for a law with a heading reference",
             lambda d: d[m].update(heading_error=None)),
        edit("heading_tolerance removed", lambda d: d[m].pop("heading_tolerance")),
        edit("speed_tolerance null beside a heading_tolerance",
             lambda d: d[m].update(speed_tolerance=None)),
        edit("heading_tolerance above pi", lambda d: d[m].update(heading_tolerance=4.0)),
    ]


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("swarmbox", nargs="?")
    parser.add_argument("--file", action="append", default=[], help="validate this file only")
    args = parser.parse_args()

    schema = load_json(SCHEMA)
    validator_class = jsonschema.validators.validator_for(schema)
    validator_class.check_schema(schema)
    validator = validator_class(schema)
    failures = []

    if args.file:
        for path in args.file:
            for p in problems(validator, load_json(path)):
                failures.append(f"{path}: {p}")
    else:
        if not args.swarmbox:
            parser.error("give SWARMBOX_EXE or --file")
        with tempfile.TemporaryDirectory() as work:
            summaries = run_cases(os.path.realpath(args.swarmbox), work)
        for name, summary in summaries:
            found = problems(validator, summary)
            failures += [f"{name}: {p}" for p in found]
            print(f"{name}: {'valid' if not found else 'INVALID'}")
        # The real outputs must have shown both sides of every nullable key and of converged.
        metrics = [s["metrics"] for _, s in summaries]
        for key in NULLABLE:
            for side, seen in (("null", any(x[key] is None for x in metrics)),
                               ("a number", any(x[key] is not None for x in metrics))):
                if not seen:
                    failures.append(f"coverage: no run wrote {key} as {side}")
        for value in (True, False):
            if not any(x["converged"] is value for x in metrics):
                failures.append(f"coverage: no run wrote converged = {str(value).lower()}")
        # The schema must reject broken copies of a real summary (formation_travel, converged).
        base = next((s for n, s in summaries if n == "fig3_formation_travel.kinematic"), None)
        if base is None or base["law"] != "formation_travel" or not base["metrics"]["converged"]:
            failures.append("no converged formation_travel summary to break")
        else:
            for what, document in broken_copies(base):
                rejected = bool(problems(validator, document))
                print(f"broken copy, {what}: {'rejected' if rejected else 'ACCEPTED'}")
                if not rejected:
                    failures.append(f"the schema accepts a summary with {what}")

        # Mixed robots: each robot's model and min_clearance, which the schema ties together.
        mixed = next((s for n, s in summaries if n == "mixed_team.kinematic"), None)
        if mixed is None or "robot_models" not in mixed:
            failures.append("no mixed-team summary with robot_models")
        elif len({r["radius"] for r in mixed["robot_models"]}) < 2:
            failures.append("the mixed-team summary lists one radius only")
        else:
            r = "robot_models"
            for what, change in (
                    ("min_clearance removed", lambda d: d["metrics"].pop("min_clearance")),
                    ("robot_models removed", lambda d: d.pop(r)),
                    ("a robot's radius removed", lambda d: d[r][0].pop("radius")),
                    ("a robot's mass as a string", lambda d: d[r][0].update(mass="4")),
                    ("a robot's group negative", lambda d: d[r][0].update(group=-1))):
                document = copy.deepcopy(mixed)
                change(document)
                rejected = bool(problems(validator, document))
                print(f"broken mixed copy, {what}: {'rejected' if rejected else 'ACCEPTED'}")
                if not rejected:
                    failures.append(f"the schema accepts a mixed summary with {what}")

    for f in failures:
        print(f"summary schema test: FAIL: {f}")
    if failures:
        sys.exit(1)
    print("summary schema test: PASS")


if __name__ == "__main__":
    main()
