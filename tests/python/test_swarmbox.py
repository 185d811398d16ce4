"""The Python module (docs/python.md), run by ctest with PYTHONPATH at the built package."""
import json
import math
import os
import signal
import subprocess
import sys
import time

import numpy as np
import pytest

import swarmbox

HERE = os.path.dirname(os.path.abspath(__file__))
EXE = os.environ["SWARMBOX_EXE"]
FORMATION = os.path.join(HERE, "formation_box2d.yaml")
COLUMNS = ["t", "robot", "x", "y", "theta", "u", "omega", "mode", "u_cmd", "omega_cmd", "slip"]


def cli_run(tmp_path, scenario, *args):
    out = tmp_path / "cli"
    subprocess.run([EXE, "run", scenario, "-o", str(out), "--no-png", "-q", *args], check=True)
    summary = json.loads((out / "summary.json").read_text())
    with open(out / "trajectory.csv") as f:
        header = f.readline().strip().split(",")
    table = np.genfromtxt(out / "trajectory.csv", delimiter=",", skip_header=1, dtype=None,
                          encoding="utf-8")
    return summary, header, table


def test_run_matches_the_cli(tmp_path):
    result = swarmbox.run("paper/fig2")
    summary, header, table = cli_run(tmp_path, "paper/fig2")
    assert header == COLUMNS
    assert set(result.trajectory) == set(COLUMNS)
    assert result.metrics == summary["metrics"]
    assert result.law == summary["law"] == "rendezvous"
    rows = len(table)
    for k, name in enumerate(COLUMNS):
        column = result.trajectory[name]
        assert column.shape == (rows,)
        if name == "mode":
            expected = np.array([1 if row[k] == "avoid" else 0 for row in table])
            np.testing.assert_array_equal(column, expected)
        else:  # the CSV has fixed decimals
            np.testing.assert_allclose(column, [row[k] for row in table], rtol=0, atol=1e-6)


def test_set_and_physics_are_the_cli_options(tmp_path):
    default = swarmbox.run("paper/fig3")
    changed = swarmbox.run("paper/fig3", physics="kinematic", set={"controller.c": 4})
    summary, _, _ = cli_run(tmp_path, "paper/fig3", "--physics", "kinematic",
                            "--set", "controller.c=4")
    assert changed.metrics == summary["metrics"]
    assert changed.metrics != default.metrics


def test_bad_input_raises_with_the_cli_message(tmp_path):
    bad = tmp_path / "bad.yaml"
    text = open(FORMATION).read().replace("c: 8.0", "c: 8.0, gain_limt: 2")
    bad.write_text(text)
    with pytest.raises(swarmbox.InputError) as python_error:
        swarmbox.Simulation(str(bad))
    cli = subprocess.run([EXE, "check", str(bad)], capture_output=True, text=True)
    assert cli.returncode == 2
    message = str(python_error.value)
    assert f"{bad}:16:" in message and "gain_limit" in message  # file:line:col, closest name
    assert message in cli.stderr
    assert isinstance(python_error.value, ValueError)
    with pytest.raises(swarmbox.InputError, match="no such file"):
        swarmbox.run("paper/no_such_figure")
    sim = swarmbox.Simulation(FORMATION)
    with pytest.raises(swarmbox.InputError, match="commands"):
        sim.step(np.zeros((3, 2)))
    with pytest.raises(swarmbox.InputError, match="robot 2 is not finite"):
        sim.step(np.array([[0, 0], [0, 0], [np.nan, 0], [0, 0]]))
    assert sim.steps == 0  # refused commands do not step
    with pytest.raises(swarmbox.InputError, match="--set controller.c=-1"):
        swarmbox.run(FORMATION, set={"controller.c": -1})


def test_stepping_the_law_is_the_run():
    for scenario in ("paper/fig2", "paper/fig7"):  # kinematic; box2d with obstacles and sensor
        whole = swarmbox.run(scenario)
        sim = swarmbox.Simulation(scenario)
        steps = 0
        while not sim.done:
            sim.step()
            steps += 1
        assert steps == whole.steps and sim.time == pytest.approx(whole.steps * sim.dt)
        assert sim.metrics() == whole.metrics
        for name in COLUMNS:
            np.testing.assert_array_equal(sim.trajectory()[name], whole.trajectory[name])
        with pytest.raises(swarmbox.RuntimeFailure):
            sim.step()


def law9(obs):
    """Law (9) of the paper, as controllers/laws.cpp computes it, on the arrays of observe()."""
    nb = obs["neighbours"]
    offsets, pos, c = nb["offsets"], nb["position"], nb["c"]
    commands = np.zeros((len(obs["theta"]), 2))
    for i, (x, y) in enumerate(obs["position"]):
        theta = obs["theta"][i]
        t0, t1 = math.cos(theta), math.sin(theta)
        u = omega = 0.0
        for e in range(offsets[i], offsets[i + 1]):
            dx, dy = x - pos[e, 0], y - pos[e, 1]
            k_d = 1.0 - math.exp(c[e] - (dx * dx + dy * dy))
            phi = math.atan2(pos[e, 1] - y, pos[e, 0] - x)
            u -= (dx * t0 + dy * t1) * k_d
            omega -= theta - k_d * phi
        commands[i] = (u, omega)
    return commands


def test_a_python_law_9_drives_the_same_run():
    builtin = swarmbox.run(FORMATION)
    sim = swarmbox.Simulation(FORMATION)
    first = sim.observe()
    assert first["neighbours"]["offsets"].tolist() == [0, 3, 6, 9, 12]  # complete graph of 4
    np.testing.assert_array_equal(first["neighbours"]["c"], np.full(12, 8.0))
    np.testing.assert_array_equal(first["position"], sim.state()[:, :2])
    while not sim.done:
        sim.step(law9(sim.observe()))
    python = sim.trajectory()
    moved = np.abs(python["x"][-4:] - python["x"][:4]).max()
    assert moved > 0.5  # the law did drive them
    for name in ("x", "y", "theta", "u_cmd", "omega_cmd"):
        np.testing.assert_allclose(python[name], builtin.trajectory[name], rtol=0, atol=1e-9)
    assert sim.metrics()["formation_error"] == pytest.approx(builtin.metrics["formation_error"],
                                                             abs=1e-9)


def test_observe_gives_the_ray_scan_and_changes_nothing():
    sim = swarmbox.Simulation("paper/fig7")
    obs = sim.observe()
    n, beams = sim.robots, len(obs["ray_angles"])
    assert beams > 0 and obs["ranges"].shape == (n, beams)
    assert np.all(obs["ranges"] >= 0)
    probe = swarmbox.Simulation("paper/fig7")
    while not np.isfinite(probe.observe()["ranges"]).any():  # until some beam meets an obstacle
        probe.step()
    ranges = probe.observe()["ranges"]
    assert ranges[np.isfinite(ranges)].max() <= 3.0  # sensor.range
    plain = swarmbox.Simulation("paper/fig7")
    for _ in range(50):
        sim.observe()
        sim.step()
        plain.step()
    np.testing.assert_array_equal(sim.state(), plain.state())
    no_sensor = swarmbox.Simulation("paper/fig2").observe()
    assert no_sensor["ranges"].shape[0] == 0 and len(no_sensor["ray_angles"]) == 0
    assert no_sensor["robot_hits"].shape == no_sensor["ranges"].shape
    # fig7 (strategy paper) scans obstacles only: no beam is marked as meeting a robot.
    assert probe.observe()["robot_hits"].shape == ranges.shape
    assert not probe.observe()["robot_hits"].any()


def test_observe_marks_the_beams_that_meet_a_robot():
    # The ring at its start, 2 m apart, no obstacle within the 3 m range: every beam that hits
    # something hits a robot, and each robot sees its two ring neighbours.
    sim = swarmbox.Simulation("courses/ring12-course")
    obs = sim.observe()
    hits, ranges = obs["robot_hits"], obs["ranges"]
    assert hits.dtype == bool and hits.shape == ranges.shape == (12, 36)
    np.testing.assert_array_equal(hits, np.isfinite(ranges))
    assert hits.any(axis=1).all()
    # And names them: robot i's beams meet robot i + 1 (it hears) or i - 1 (hears it).
    ids = obs["robot_ids"]
    assert ids.shape == ranges.shape
    np.testing.assert_array_equal(ids >= 0, hits)
    for i in range(12):
        assert set(ids[i][ids[i] >= 0]) == {(i + 1) % 12, (i + 11) % 12}


def test_commands_replace_the_law():
    sim = swarmbox.Simulation("paper/fig2")
    start = sim.state()
    commands = np.tile([0.5, 0.0], (sim.robots, 1))  # straight ahead at 0.5 m/s
    for _ in range(100):
        sim.step(commands)
    end = sim.state()
    np.testing.assert_allclose(end[:, 2], start[:, 2], atol=1e-12)
    travelled = np.hypot(end[:, 0] - start[:, 0], end[:, 1] - start[:, 1])
    np.testing.assert_allclose(travelled, 0.5 * 100 * sim.dt, rtol=1e-9)
    assert sim.trajectory()["u_cmd"][-1] == 0.5


def test_ctrl_c_stops_a_long_run():
    code = ("import swarmbox; print('start', flush=True); "
            "swarmbox.run('paper/fig3', physics='kinematic', set={'duration': 100000})")
    child = subprocess.Popen([sys.executable, "-c", code], stdout=subprocess.PIPE,
                             stderr=subprocess.PIPE, text=True, env=os.environ.copy())
    try:
        assert child.stdout.readline().strip() == "start"
        time.sleep(1.0)
        child.send_signal(signal.SIGINT)
        _, stderr = child.communicate(timeout=60)
    finally:
        child.kill()  # (if it did not stop) never leave it running
    assert child.returncode != 0 and "KeyboardInterrupt" in stderr, stderr
