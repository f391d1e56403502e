"""Read an `edem run` output directory into pandas DataFrames.

    from edem.run import Run

    run = Run("results/fig10_irregular")
    run.summary["metrics"]["broken_inside"]       # summary.json as a dict
    run.series.plot(x="time", y="ke_translational")
    last = run.state(run.times()[-1])             # one frame, with radius, CDE, material
    run.intact_bonds(last.time.iloc[0])           # the pore-springs intact at that time
    run.breaks.groupby(["set", "mode"]).size()    # breaks by set and mode

Tables (each read when first used): every table the solver declares (edem.outputs:
series, metrics, cdes, frames, contacts with output.contacts, breaks, elements,
pore_springs, also read as bonds), by its name; run.columns(name) the columns the solver
writes for this run, run.unit(name, column) their units. A run with
output.tables: hdf5 has its frames and contacts in frames.h5 instead, read here into the
same columns (with h5py: Debian python3-h5py); state(t) then reads that frame alone. It needs pandas:
run it with Debian's Python (/usr/bin/python3, with python3-pandas), not another python3
on PATH. A directory without summary.json is an incomplete run (edem writes summary.json
last) and is refused; a run stopped by --stop-at or a signal (stopped.json) is read with
Run(DIR, partial=True): its outputs up to the stop.
"""

import json
from pathlib import Path

import numpy as np
import pandas as pd

from . import outputs

# Each table's file, from the solver's schema (edem.outputs).
TABLES = {name: outputs.file_of(name) for name in outputs.tables()}
# Tables of frames.h5 (output.tables: hdf5) in place of their CSVs.
H5_TABLES = {t["name"] for t in outputs.schema()["tables"] if t["hdf5"]}


class Run:
    """The outputs of one `edem run --out DIR`."""

    def __init__(self, directory, partial=False):
        self.directory = Path(directory)
        self.name = self.directory.name
        path = self.directory / "summary.json"
        stopped = self.directory / "stopped.json"
        if not path.is_file() and partial and stopped.is_file():
            self.summary = json.loads(stopped.read_text())
            self.dimension = int(self.summary.get("dimension", 2))
            return
        if not path.is_file():
            if stopped.is_file():
                t = json.loads(stopped.read_text())["t_end"]
                raise FileNotFoundError(f"{self.directory}: the run stopped at t = {t} s (stopped.json); "
                                        "Run(DIR, partial=True) reads its outputs so far")
            raise FileNotFoundError(f"{self.directory}: no summary.json, so not a complete edem run")
        self.summary = json.loads(path.read_text())
        self.dimension = int(self.summary.get("dimension", 2))
        if self.summary.get("status", "ok") != "ok":
            raise ValueError(f"{self.directory}: the run was {self.summary['status']} (no results)")

    def _table(self, name):
        h5 = self.directory / "frames.h5"
        if name in H5_TABLES and h5.is_file():
            return read_h5_table(h5, name)
        return pd.read_csv(self.directory / TABLES[name])

    def __getattr__(self, name):
        # A table by its name (run.series, run.pore_springs, ...), read once.
        if name not in TABLES:
            raise AttributeError(f"{type(self).__name__} has no attribute or table {name!r}")
        value = self._table(name)
        self.__dict__[name] = value
        return value

    @property
    def bonds(self):
        """pore_springs.csv (its older name here)."""
        return self.pore_springs

    def columns(self, name):
        """The columns the solver writes into table `name` for this run's scene."""
        return outputs.columns(name, self.dimension, self.resolved_scene)

    def unit(self, name, column):
        """A column's unit ('-' for none)."""
        return outputs.unit(name, column, self.dimension, self.resolved_scene)

    @property
    def resolved_scene(self):
        """The scene as the solver resolved it (every parameter written out)."""
        return self.summary["resolved_scene"]

    def times(self):
        """The frame times, sorted."""
        h5 = self.directory / "frames.h5"
        if "frames" not in self.__dict__ and h5.is_file():
            return np.sort(read_h5_table(h5, "frame_index")["time"].to_numpy())
        return np.sort(self.frames["time"].unique())

    def frame_time(self, t):
        """The frame time that t names: a frame's time within a millionth of the frames'
        smallest spacing (a time read back from a table), else a ValueError that names the
        nearest frames. A run has a frame at its times() only: asking for another time
        used to return the nearest frame without a word (state(0.05) gave the frame at
        0.06)."""
        times = self.times()
        if len(times) == 0:
            raise ValueError(f"{self.directory}: the run wrote no frames")
        gaps = np.diff(times)
        tol = 1e-6 * (float(gaps[gaps > 0].min()) if (gaps > 0).any() else max(abs(times[0]), 1.0))
        k = int(np.argmin(np.abs(times - t)))
        if abs(times[k] - t) > tol:
            near = ", ".join(f"{x:.6g}" for x in times[max(0, k - 1): k + 2])
            raise ValueError(f"{self.directory}: no frame at t = {t:g} s (the nearest: {near}; "
                             f"the frames run from {times[0]:g} to {times[-1]:g} s, "
                             f"{len(times)} of them: run.times())")
        return times[k]

    def state(self, t):
        """The frame at time t (a frame's time, frame_time), one row per element, with its
        static columns."""
        nearest = self.frame_time(t)
        h5 = self.directory / "frames.h5"
        if "frames" not in self.__dict__ and h5.is_file():
            # The frame's rows alone, by the index: a 1e6-element frame in well under 1 s.
            index = read_h5_table(h5, "frame_index")
            k = int(np.flatnonzero(index["time"].to_numpy() == nearest)[0])
            n = len(self.elements)
            first = int(index["frames_row"].iloc[k])
            f = read_h5_table(h5, "frames", slice(first, first + n))
        else:
            f = self.frames[self.frames["time"] == nearest]
        return f.merge(self.elements, on="id", how="left")

    def intact_bonds(self, t):
        """The pore-springs intact at time t (not broken at or before t)."""
        broken = self.breaks[self.breaks["time"] <= t + 1e-12]
        gone = set(zip(broken["id_i"], broken["id_j"]))
        keep = [(a, b) not in gone for a, b in zip(self.bonds["id_i"], self.bonds["id_j"])]
        return self.bonds[keep]


def _text(value):
    return value.decode() if isinstance(value, bytes) else str(value)


def read_h5_table(path, table, rows=slice(None)):
    """One table of an edem frames.h5 (frames, contacts, frame_index) as a DataFrame with
    the CSV's columns in their order: each column a dataset, their order the group's
    attribute `columns`; a column with `labels` (contacts' kind) as those strings."""
    import h5py
    with h5py.File(path, "r") as f:
        group = f[table]
        data = {}
        for name in _text(group.attrs["columns"]).split(","):
            values = group[name][rows]
            if "labels" in group[name].attrs:
                labels = np.array(_text(group[name].attrs["labels"]).split(","), dtype=object)
                values = labels[values]
            data[name] = values
    return pd.DataFrame(data)
