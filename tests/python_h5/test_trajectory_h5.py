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
    n, k = data["x"].shape  # [N, K]: robot i's series is data["x"][i]
    assert (n, k) == (12, 21)
    assert table.shape[0] == k * n
    np.testing.assert_array_equal(data["time"], table[::n, 0])
    for column, c in (("x", 2), ("y", 3), ("theta", 4), ("u", 5), ("omega", 6), ("u_cmd", 7),
                      ("omega_cmd", 8), ("slip", 9)):
        # float32 of the CSV's six-decimal values: within half a float32 step (< 5e-7 below 16).
        assert data[column].dtype == np.float32
        np.testing.assert_allclose(data[column], table[:, c].reshape(k, n).T, rtol=0, atol=5e-7)
        # ... and exactly the CSV's value once put back on its 1e-6 grid.
        np.testing.assert_array_equal(np.round(data[column].astype(float) * 1e6) / 1e6,
                                      table[:, c].reshape(k, n).T)
    modes = np.genfromtxt(csv / "trajectory.csv", delimiter=",", skip_header=1, usecols=(7,),
                          dtype=str)
    np.testing.assert_array_equal(data["mode"], (modes == "avoid").reshape(k, n).T)
    assert data["mode"].dtype == np.uint8
    np.testing.assert_array_equal(data["robot_ids"], np.arange(12))
    # Each robot hears its 3 nearest at every sample: CSR rows of (from, to).
    offsets, edges = data["edge_offsets"], data["edges"]
    assert offsets.shape == (k + 1,) and offsets[0] == 0 and offsets[-1] == len(edges)
    np.testing.assert_array_equal(np.diff(offsets), np.full(k, 12 * 3))
    last = edges[offsets[-2]:offsets[-1]]
    x, y = data["x"][:, -1].astype(float), data["y"][:, -1].astype(float)
    for i in range(12):
        heard = sorted(last[last[:, 0] == i, 1])
        d = np.hypot(x - x[i], y - y[i])
        d[i] = np.inf
        assert heard == sorted(np.argsort(d)[:3])
    summary = json.loads((h5 / "summary.json").read_text())
    assert data["formation_error"][-1] == summary["metrics"]["formation_error"]
    attrs = h5py.File(h5 / "trajectory.h5", "r").attrs
    assert attrs["schema_version"] == 2 and attrs["scenario"] == "knn"
    # Compressed with what libhdf5 and h5py decode without plugins, each chunk checksummed.
    for column in ("x", "y", "theta", "u", "omega", "u_cmd", "omega_cmd", "slip", "mode"):
        d = h5py.File(h5 / "trajectory.h5", "r")[column]
        assert (d.compression, d.shuffle, d.fletcher32) == ("gzip", True, True), column
    assert attrs["scenario_robots"] == 12 and attrs["graph"] == "k_nearest"


def test_a_subset_records_only_its_robots(tmp_path):
    h5 = run(tmp_path, "some", "--set", "record.format=hdf5", "--set", "record.robots=[1, 4, 7]")
    full = run(tmp_path, "all", "--set", "record.format=hdf5")
    some = h5py.File(h5 / "trajectory.h5", "r")
    every = h5py.File(full / "trajectory.h5", "r")
    np.testing.assert_array_equal(some["robot_ids"][()], [1, 4, 7])
    np.testing.assert_array_equal(some["x"][()], every["x"][()][[1, 4, 7]])
    # The formation error is still over all robots; the edges are those of the recorded robots.
    np.testing.assert_array_equal(some["formation_error"][()], every["formation_error"][()])
    assert set(some["edges"][()][:, 0]) == {1, 4, 7}


def test_a_schema_1_file_still_renders(tmp_path):
    """trajectory.h5 as swarmbox wrote it before schema 2 ([K, N] float64, scale-offset to the 1e-6
    grid), made here from a CSV run's trajectory.csv: render draws the same pixels from it."""
    csv = run(tmp_path, "csv")
    subprocess.run([EXE, "render", str(csv), "-q"], check=True)
    reference = (csv / "trajectory.png").read_bytes()
    table = np.loadtxt(csv / "trajectory.csv", delimiter=",", skiprows=1,
                       usecols=(0, 1, 2, 3, 4, 5, 6, 8, 9, 10))
    modes = np.genfromtxt(csv / "trajectory.csv", delimiter=",", skip_header=1, usecols=(7,),
                          dtype=str)
    n = 12
    k = table.shape[0] // n
    with h5py.File(csv / "trajectory.h5", "w") as f:
        f.attrs["schema_version"] = 1
        f.attrs["scenario"] = "knn"
        f.attrs["scenario_robots"] = n
        f.attrs["graph"] = "k_nearest"
        f.attrs["format"] = "swarmbox trajectory"
        f["time"] = table[::n, 0]
        f["robot_ids"] = np.arange(n, dtype=np.int32)
        for column, c in (("x", 2), ("y", 3), ("theta", 4), ("u", 5), ("omega", 6),
                          ("u_cmd", 7), ("omega_cmd", 8), ("slip", 9)):
            f.create_dataset(column, data=table[:, c].reshape(k, n), chunks=(k, n),
                             scaleoffset=6)
        f["mode"] = (modes == "avoid").reshape(k, n).astype(np.uint8)
        summary = json.loads((csv / "summary.json").read_text())
        f["formation_error"] = np.full(k, summary["metrics"]["formation_error"])
    (csv / "trajectory.png").unlink()
    subprocess.run([EXE, "render", str(csv), "-q"], check=True)
    assert (csv / "trajectory.png").read_bytes() == reference
    # A version this swarmbox does not know is refused, naming the file.
    with h5py.File(csv / "trajectory.h5", "r+") as f:
        f.attrs["schema_version"] = 3
    bad = subprocess.run([EXE, "render", str(csv), "-q"], capture_output=True, text=True)
    assert bad.returncode == 2 and "trajectory.h5: schema_version 3" in bad.stderr, bad.stderr
