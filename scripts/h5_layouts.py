#!/usr/bin/python3
"""Measures candidate trajectory.h5 layouts against trajectory.csv (docs/formats.md, "Size and load
time against trajectory.csv"): writes each layout with h5py from one trajectory.csv, then times
how long a fresh Debian python3 takes to load it in one call, and how far its values are from the
CSV's. Also times the common CSV readers on the CSV itself.

  /usr/bin/python3 scripts/h5_layouts.py RUN_DIR/trajectory.csv WORK_DIR [--readers all|NAMES] [--only A,B]
  /usr/bin/python3 scripts/h5_layouts.py --time-file FILE.h5   # time one existing file

Figures are CPU seconds (this machine is shared): `load` is time.process_time() around the load
alone, `process` the whole child process (interpreter, imports, load) from getrusage; the median
of 3 fresh processes each. Sizes are the file's bytes.
"""
import argparse
import os
import resource
import statistics
import subprocess
import sys

import numpy as np

PY = "/usr/bin/python3"
COLUMNS = ("x", "y", "theta", "u", "omega", "u_cmd", "omega_cmd", "slip")
CSV_COLS = {"t": 0, "id": 1, "x": 2, "y": 3, "theta": 4, "u": 5, "omega": 6, "mode": 7,
            "u_cmd": 8, "omega_cmd": 9, "slip": 10}

H5_LOAD = ("import h5py, time; t = time.process_time(); "
           "run = {{k: v[()] for k, v in h5py.File({path!r}, 'r').items()}}; "
           "print(time.process_time() - t)")
READERS = {
    "np.loadtxt": ("import numpy as np, time; t = time.process_time(); "
                   "np.loadtxt({path!r}, delimiter=',', skiprows=1, "
                   "usecols=(0, 1, 2, 3, 4, 5, 6, 8, 9, 10)); print(time.process_time() - t)"),
    "np.genfromtxt": ("import numpy as np, time; t = time.process_time(); "
                      "np.genfromtxt({path!r}, delimiter=',', skip_header=1, "
                      "usecols=(0, 1, 2, 3, 4, 5, 6, 8, 9, 10)); print(time.process_time() - t)"),
    "csv module": ("import csv, time; t = time.process_time(); f = open({path!r}); r = csv.reader(f); "
                   "next(r); rows = [[float(v) for i, v in enumerate(row) if i != 7] for row in r]; "
                   "print(time.process_time() - t)"),
}


def timed(code, runs=3):
    """(median load CPU s, median whole-process CPU s) over `runs` fresh processes."""
    loads, procs = [], []
    for _ in range(runs):
        before = resource.getrusage(resource.RUSAGE_CHILDREN)
        out = subprocess.run([PY, "-c", code], check=True, capture_output=True, text=True).stdout
        after = resource.getrusage(resource.RUSAGE_CHILDREN)
        loads.append(float(out.split()[-1]))
        procs.append(after.ru_utime - before.ru_utime + after.ru_stime - before.ru_stime)
    return statistics.median(loads), statistics.median(procs)


def load_csv(csv_path, cache):
    if os.path.exists(cache):
        z = np.load(cache)
        return {k: z[k] for k in z.files}
    table = np.loadtxt(csv_path, delimiter=",", skiprows=1,
                       usecols=tuple(v for k, v in CSV_COLS.items() if k != "mode"))
    modes = np.genfromtxt(csv_path, delimiter=",", skip_header=1, usecols=(7,), dtype="U9")
    t = np.unique(table[:, 0])
    k = len(t)
    n = table.shape[0] // k
    names = [c for c in CSV_COLS if c != "mode"]
    data = {"time": t, "mode": (modes == "avoid").astype(np.uint8).reshape(k, n)}
    for c in COLUMNS:
        data[c] = table[:, names.index(c)].reshape(k, n)
    np.savez(cache, **data)
    return data


def quantize(values, how):
    """The stored array for one [K, N] channel: f64 | f32 | f64b20 / f32b20 (rounded to 2^-20)."""
    if how.endswith("b20"):
        values = np.round(values * 2.0**20) / 2.0**20
    return values.astype(np.float32 if how.startswith("f32") else np.float64)


def filters(how):
    if how == "none":
        return {}
    if how == "so6":
        return {"scaleoffset": 6}
    if how == "so6d1":
        return {"scaleoffset": 6, "compression": "gzip", "compression_opts": 1}
    if how.startswith("sd"):  # shuffle + deflate level N
        return {"shuffle": True, "compression": "gzip", "compression_opts": int(how[2:])}
    if how.startswith("d"):  # deflate alone
        return {"compression": "gzip", "compression_opts": int(how[1:])}
    if how == "szip":
        return {"compression": "szip", "compression_opts": ("nn", 32)}
    if how == "lzf":
        return {"shuffle": True, "compression": "lzf"}
    raise ValueError(how)


# name: (per-channel quantization {channel or '*': how}, filter, chunk, layout, drop all-zero)
#   chunk "rows": [128 Ki / N, N] (whole rows, the v1 streaming block); "rows256k": [256 Ki / N, N];
#   "cols": [K_block, 1024]; layout "KN" = [K, N] as v1, "NK" = [N, K] (each robot's series contiguous).
CANDIDATES = {
    "v1 scaleoffset(6)": ({"*": "f64"}, "so6", "rows", "KN", False),
    "v1 + deflate": ({"*": "f64"}, "so6d1", "rows", "KN", False),
    "f64 bare": ({"*": "f64"}, "none", "rows", "KN", False),
    "f64 shuffle+deflate1": ({"*": "f64"}, "sd1", "rows", "KN", False),
    "f32 bare": ({"*": "f32"}, "none", "rows", "KN", False),
    "f32 deflate1": ({"*": "f32"}, "d1", "rows", "KN", False),
    "f32 shuffle+deflate1": ({"*": "f32"}, "sd1", "rows", "KN", False),
    "f32 shuffle+deflate4": ({"*": "f32"}, "sd4", "rows", "KN", False),
    "f32 shuffle+deflate1 cols": ({"*": "f32"}, "sd1", "cols", "KN", False),
    "f32 shuffle+deflate1 256Ki": ({"*": "f32"}, "sd1", "rows256k", "KN", False),
    "f32 szip": ({"*": "f32"}, "szip", "rows", "KN", False),
    "f32 lzf (h5py only)": ({"*": "f32"}, "lzf", "rows", "KN", False),
    "f32 b20 shuffle+deflate1": ({"*": "f32b20"}, "sd1", "rows", "KN", False),
    "xy f64b20 rest f32b20 shuffle+deflate1": (
        {"x": "f64b20", "y": "f64b20", "*": "f32b20"}, "sd1", "rows", "KN", False),
    "xy f64b20 rest f32b20 NK shuffle+deflate1": (
        {"x": "f64b20", "y": "f64b20", "*": "f32b20"}, "sd1", "rows", "NK", False),
    "f32 NK shuffle+deflate1": ({"*": "f32"}, "sd1", "rows", "NK", False),
    "f32 NK szip": ({"*": "f32"}, "szip", "rows", "NK", False),
    "f32 NK shuffle+deflate1 v2 chunks": ({"*": "f32"}, "sd1", "v2", "NK", False),
}


def v2_chunk(n, k):
    """The chunk of trajectory.h5 v2's [N, K] datasets (recording_sink.cpp): Kc samples (2^20 / N,
    16 to 4096) by as many robots as make 128 Ki values."""
    kc = min(max((1 << 20) // n, 16), 4096)
    return (min(n, max(1, (1 << 17) // kc)), min(k, kc))


def chunk_shape(kind, shape):
    k, n = shape
    if kind == "v2":
        return (k, n)
    if kind == "rows":
        return (max(1, min(k, (1 << 17) // n)), n)
    if kind == "rows256k":
        return (max(1, min(k, (1 << 18) // n)), n)
    if kind == "cols":
        return (min(k, 64), min(n, 1024))
    raise ValueError(kind)


def write(path, data, spec):
    import h5py
    quant, filt, chunk, layout, drop_zero = spec
    with h5py.File(path, "w") as f:
        f.attrs["schema_version"] = 0
        f.create_dataset("time", data=data["time"])
        for c in COLUMNS:
            v = quantize(data[c], quant.get(c, quant["*"]))
            if drop_zero and not v.any():
                f.attrs[c + "_all_zero"] = 1
                continue
            if layout == "NK":
                v = np.ascontiguousarray(v.T)
            ch = chunk_shape(chunk, data[c].shape)
            if layout == "NK" and chunk == "v2":  # swarmbox's writer: see v2_chunk
                ch = v2_chunk(*v.shape)
            elif layout == "NK":
                ch = (ch[1] if chunk == "cols" else min(v.shape[0], 256), min(v.shape[1], 64))
            f.create_dataset(c, data=v, chunks=ch, fletcher32=filt not in ("lzf", "so6", "so6d1"), **filters(filt))
        m = data["mode"] if layout == "KN" else np.ascontiguousarray(data["mode"].T)
        f.create_dataset("mode", data=m, chunks=True, shuffle=True, compression="gzip",
                         compression_opts=1)


def max_error(path, data):
    import h5py
    errors = {}
    with h5py.File(path, "r") as f:
        for c in COLUMNS:
            if c not in f:
                continue
            v = f[c][()].astype(np.float64)
            if v.shape != data[c].shape:
                v = v.T
            errors[c] = float(np.abs(v - data[c]).max())
    return errors


def main():
    p = argparse.ArgumentParser()
    p.add_argument("csv", nargs="?")
    p.add_argument("work", nargs="?")
    p.add_argument("--readers", default="", help="comma-separated CSV readers to time, or all: " +
                   ", ".join(READERS))
    p.add_argument("--only", default="", help="comma-separated candidate names")
    p.add_argument("--time-file", help="time loading one existing .h5")
    p.add_argument("--runs", type=int, default=3, help="fresh processes per figure (median)")
    a = p.parse_args()
    if a.time_file:
        load, proc = timed(H5_LOAD.format(path=a.time_file), a.runs)
        print(f"{os.path.getsize(a.time_file) / 1e6:9.1f} MB  load {load:6.3f} s  "
              f"process {proc:6.3f} s  {a.time_file}")
        return
    os.makedirs(a.work, exist_ok=True)
    csv_mb = os.path.getsize(a.csv) / 1e6
    print(f"trajectory.csv {csv_mb:.1f} MB")
    if a.readers:
        for name, code in READERS.items():
            if a.readers != "all" and name not in a.readers.split(","):
                continue
            load, proc = timed(code.format(path=a.csv), a.runs)
            print(f"  {name:14s} load {load:7.2f} s  process {proc:7.2f} s", flush=True)
    data = load_csv(a.csv, os.path.join(a.work, "csv.npz"))
    k, n = data["x"].shape
    print(f"K = {k} samples, N = {n} robots; max |value| per channel: " +
          ", ".join(f"{c} {np.abs(data[c]).max():.3g}" for c in COLUMNS) +
          "; all-zero: " + (", ".join(c for c in COLUMNS if not data[c].any()) or "none"))
    only = [s for s in a.only.split(",") if s]
    for name, spec in CANDIDATES.items():
        if only and name not in only:
            continue
        path = os.path.join(a.work, name.replace(" ", "_").replace("/", "") + ".h5")
        write(path, data, spec)
        load, proc = timed(H5_LOAD.format(path=path), a.runs)
        mb = os.path.getsize(path) / 1e6
        err = max_error(path, data)
        worst = ", ".join(f"{c} {e:.2g}" for c, e in err.items() if e > 0) or "exact"
        print(f"  {name:44s} {mb:7.1f} MB ({csv_mb / mb:4.1f}x)  load {load:6.3f} s  "
              f"process {proc:6.3f} s  max error: {worst}", flush=True)


if __name__ == "__main__":
    sys.exit(main())
