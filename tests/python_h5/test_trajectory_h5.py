"""trajectory.h5 read from Python in one call with h5py, without swarmbox (docs/formats.md).

Run by the ctest TrajectoryHdf5Python with Debian's /usr/bin/python3 (python3-h5py, numpy)."""
import json
import os
import subprocess

import h5py
import numpy as np

EXE = os.environ["SWARMBOX_EXE"]
SCENARIO = """name: knn
duration: 2
dt: 0.01
physics: kinematic
seed: 3
robots:
  generate: {count: 12, layout: random_disk, radius: 3}
graph: {k_nearest: 3}
controller: {law: formation, c: 1}
record: {every: 0.1}
"""


def run(tmp_path, name, *args):
    (tmp_path / "knn.yaml").write_text(SCENARIO)
    out = tmp_path / name
    subprocess.run([EXE, "run", str(tmp_path / "knn.yaml"), "-o", str(out), "--no-png", "-q",
                    *args], check=True)
    return out


def test_one_call_reads_every_column_as_the_csv_has_it(tmp_path):
    h5 = run(tmp_path, "h5", "--set", "record.format=hdf5")
    csv = run(tmp_path, "csv")
    # The one call: every dataset as a numpy array.
    data = {k: v[()] for k, v in h5py.File(h5 / "trajectory.h5", "r").items()}
    table = np.loadtxt(csv / "trajectory.csv", delimiter=",", skiprows=1,
                       usecols=(0, 1, 2, 3, 4, 5, 6, 8, 9, 10))
    k, n = data["x"].shape
    assert (k, n) == (21, 12)
    assert table.shape[0] == k * n
    np.testing.assert_array_equal(data["time"], table[::n, 0])
    for column, c in (("x", 2), ("y", 3), ("theta", 4), ("u", 5), ("omega", 6), ("u_cmd", 7),
                      ("omega_cmd", 8), ("slip", 9)):
        # The same 1e-6 grid as the CSV's six decimals (to the last bits of the double).
        np.testing.assert_allclose(data[column], table[:, c].reshape(k, n), rtol=0, atol=1e-12)
    modes = np.genfromtxt(csv / "trajectory.csv", delimiter=",", skip_header=1, usecols=(7,),
                          dtype=str)
    np.testing.assert_array_equal(data["mode"], (modes == "avoid").reshape(k, n))
    assert data["mode"].dtype == np.uint8
    np.testing.assert_array_equal(data["robot_ids"], np.arange(12))
    # Each robot hears its 3 nearest at every sample: CSR rows of (from, to).
    offsets, edges = data["edge_offsets"], data["edges"]
    assert offsets.shape == (k + 1,) and offsets[0] == 0 and offsets[-1] == len(edges)
    np.testing.assert_array_equal(np.diff(offsets), np.full(k, 12 * 3))
    last = edges[offsets[-2]:offsets[-1]]
    x, y = data["x"][-1], data["y"][-1]
    for i in range(12):
        heard = sorted(last[last[:, 0] == i, 1])
        d = np.hypot(x - x[i], y - y[i])
        d[i] = np.inf
        assert heard == sorted(np.argsort(d)[:3])
    summary = json.loads((h5 / "summary.json").read_text())
    assert data["formation_error"][-1] == summary["metrics"]["formation_error"]
    attrs = h5py.File(h5 / "trajectory.h5", "r").attrs
    assert attrs["schema_version"] == 1 and attrs["scenario"] == "knn"
    assert attrs["scenario_robots"] == 12 and attrs["graph"] == "k_nearest"


def test_a_subset_records_only_its_robots(tmp_path):
    h5 = run(tmp_path, "some", "--set", "record.format=hdf5", "--set", "record.robots=[1, 4, 7]")
    full = run(tmp_path, "all", "--set", "record.format=hdf5")
    some = h5py.File(h5 / "trajectory.h5", "r")
    every = h5py.File(full / "trajectory.h5", "r")
    np.testing.assert_array_equal(some["robot_ids"][()], [1, 4, 7])
    np.testing.assert_allclose(some["x"][()], every["x"][()][:, [1, 4, 7]], rtol=0, atol=1e-12)
    # The formation error is still over all robots; the edges are those of the recorded robots.
    np.testing.assert_array_equal(some["formation_error"][()], every["formation_error"][()])
    assert set(some["edges"][()][:, 0]) == {1, 4, 7}
