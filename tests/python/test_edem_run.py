"""The run reader (python/edem/run.py) against a real run: every table loads with its
columns, and what it derives agrees with the solver's own summary.
    PYTHONPATH=python /usr/bin/python3 tests/python/test_edem_run.py build/release/solver/edem"""

import subprocess
import sys
import tempfile
import unittest
from pathlib import Path

import pandas as pd

from edem import outputs
from edem import run as edem_run

ROOT = Path(__file__).resolve().parents[2]

SOLVER = sys.argv.pop(1) if len(sys.argv) > 1 else str(ROOT / "build/release/solver/edem")


class Reader(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.tmp = tempfile.TemporaryDirectory()
        cls.dir = Path(cls.tmp.name) / "fig10"
        subprocess.run([SOLVER, "run", str(ROOT / "configs/scenes/fig10_irregular.yaml"), "--out",
                        str(cls.dir), "--set", "time.end=2.0", "-q"], check=True)
        cls.out = edem_run.Run(cls.dir)

    @classmethod
    def tearDownClass(cls):
        cls.tmp.cleanup()

    def test_a_stopped_run_is_read_only_when_asked(self):
        d = Path(self.tmp.name) / "stopped"
        subprocess.run([SOLVER, "run", str(ROOT / "configs/scenes/fig10_irregular.yaml"), "--out",
                        str(d), "--set", "time.end=2.0", "--stop-at", "0.75", "-q"], check=True)
        with self.assertRaisesRegex(FileNotFoundError, "stopped at t = 0.75 s"):
            edem_run.Run(d)
        r = edem_run.Run(d, partial=True)
        self.assertEqual(r.summary["status"], "stopped")
        self.assertEqual(r.times()[-1], 0.75)  # the state at the stop, between frames
        self.assertEqual(r.series["time"].iloc[-1], 0.75)

    def test_tables_and_summary(self):
        r = self.out
        self.assertEqual(r.summary["solver"], "edem")
        self.assertEqual(len(r.elements), r.summary["elements"])
        self.assertEqual(len(r.bonds), r.summary["pore_springs"])
        self.assertEqual(len(r.breaks), r.summary["final"]["breaks"])
        self.assertAlmostEqual(r.series["time"].iloc[-1], r.summary["t_end"])
        self.assertEqual(list(r.frames.columns),
                         ["time", "id", "x", "y", "rotation", "vx", "vy", "omega", "body"])
        for name in ("metrics", "cdes"):
            self.assertGreater(len(getattr(r, name)), 0, name)
        self.assertEqual(r.resolved_scene["time"]["end"], 2.0)

    def test_the_reader_knows_every_table_and_column(self):
        """Every table of the solver's schema is read by its name, with the columns the
        schema expands for the run's scene, each with a unit: over runs in 2-D and 3-D
        that between them write every table and every group of columns (pore-spring sets,
        moving walls, measured strains and the laboratory's measurements, the rolling and
        twisting ledger entries, contacts, frames.h5)."""
        runs = {"fig10": self.out}
        for name, scene, extra in (
                ("biaxial", "lab_biaxial.yaml", ()),
                ("triaxial", "lab_triaxial_3d.yaml",
                 ("contact_law.rolling=elastic_plastic", "materials.table4.mu_r=0.2",
                  "contact_law.twisting=marshall", "output.contacts=true",
                  "output.tables=hdf5"))):
            d = Path(self.tmp.name) / name
            sets = [a for x in ("time.end=0.01",) + extra for a in ("--set", x)]
            subprocess.run([SOLVER, "run", str(ROOT / "configs/scenes" / scene), "--out", str(d),
                            "-q", *sets], check=True)
            runs[name] = edem_run.Run(d)
        read = set()
        for label, r in runs.items():
            files = {p.name for p in r.directory.iterdir()}
            for name in outputs.tables():
                t = outputs.table(name)
                in_h5 = t["hdf5"] and "frames.h5" in files
                if t["file"] not in files or (t["file"] == "frames.h5" and not in_h5):
                    continue
                with self.subTest(run=label, table=name):
                    self.assertEqual(list(getattr(r, name).columns), r.columns(name))
                    for c in r.columns(name):
                        self.assertTrue(r.unit(name, c))
                read.add(name)
        self.assertEqual(read, set(outputs.tables()), "a table no run here reads")
        self.assertEqual({r.dimension for r in runs.values()}, {2, 3})
        series = {label: r.series.columns for label, r in runs.items()}
        for column in ("dissipated_rolling", "dissipated_twisting", "stress_zz", "fabric_xz",
                       "top_z", "cracks_tension"):
            self.assertIn(column, series["triaxial"])
        self.assertIn("porosity", series["biaxial"])
        self.assertTrue(any(c.startswith("strain_") for c in series["biaxial"]))
        self.assertEqual(outputs.labels("contacts", "kind"),
                         ["element_spring", "planar_wall", "pore_spring"])
        self.assertLessEqual(set(self.out.contacts["kind"]), set(outputs.labels("contacts", "kind")))
        self.assertLessEqual(set(self.out.breaks["mode"]), set(outputs.break_modes()))
        with self.assertRaises(AttributeError):
            self.out.no_such_table

    def test_state_refuses_a_time_that_is_no_frames(self):
        r = self.out
        times = r.times()
        self.assertGreater(len(times), 2)
        mid = 0.5 * (times[0] + times[1])
        for t in (mid, times[-1] + 1e9, times[0] - 5):
            with self.assertRaisesRegex(ValueError, "no frame at t = "):
                r.state(t)
        # A frame's time read back from a table, off in its last digits, is that frame.
        t = times[1] * (1 + 1e-12)
        self.assertEqual(r.frame_time(t), times[1])
        self.assertEqual(len(r.state(t)), r.summary["elements"])

    def test_state_and_intact_bonds_agree_with_the_summary(self):
        r = self.out
        end = r.times()[-1]
        state = r.state(end)
        self.assertEqual(len(state), r.summary["elements"])
        self.assertIn("cde", state.columns)  # static columns merged in
        intact = r.intact_bonds(end)
        expected = sum(v for k, v in r.summary["final"].items() if k.startswith("intact_"))
        self.assertEqual(len(intact), expected)
        # The bodies of the last frame are the summary's.
        self.assertEqual(state[state["wall"] == 0]["body"].nunique() + 0,
                         r.summary["final"]["bodies"])

    def test_an_incomplete_run_is_refused(self):
        with tempfile.TemporaryDirectory() as d:
            with self.assertRaises(FileNotFoundError):
                edem_run.Run(d)


class Hdf5Tables(unittest.TestCase):
    """output.tables: hdf5 against the CSVs of the same run: the same columns and values
    (the CSVs read back exactly, with pandas' round-trip parser), a stopped and resumed
    run and a finished run continued give one run's tables, and two runs the same bytes."""

    @classmethod
    def setUpClass(cls):
        cls.tmp = tempfile.TemporaryDirectory()
        cls.root = Path(cls.tmp.name)

    @classmethod
    def tearDownClass(cls):
        cls.tmp.cleanup()

    def run_scene(self, name, *args):
        out = self.root / name
        subprocess.run([SOLVER, "run", str(ROOT / "configs/scenes/fig10_irregular.yaml"), "--out",
                        str(out), "--set", "output.contacts=true", "--set",
                        "output.frame_interval=0.25", "-q", *args], check=True)
        return out

    def tables(self, out):
        h5 = out / "frames.h5"
        return {t: edem_run.read_h5_table(h5, t) for t in ("frames", "contacts", "frame_index")}

    def test_the_tables_hold_the_csvs_columns_and_values(self):
        csv = self.run_scene("csv", "--set", "time.end=1.0")
        h5 = self.run_scene("h5", "--set", "time.end=1.0", "--set", "output.tables=hdf5")
        self.assertFalse((h5 / "frames.csv").exists())
        self.assertFalse((h5 / "contacts.csv").exists())
        a, b = edem_run.Run(csv), edem_run.Run(h5)
        for name in ("frames", "contacts"):
            exact = pd.read_csv(csv / f"{name}.csv", float_precision="round_trip")
            got = getattr(b, name)
            self.assertEqual(list(got.columns), list(exact.columns), name)
            self.assertTrue(got.equals(exact), name)  # values and dtypes
            self.assertGreater(len(got), 100, name)
        self.assertEqual(list(a.times()), list(b.times()))
        last = b.times()[-1]
        sa, sb = a.state(last), edem_run.Run(h5).state(last)  # the indexed read
        self.assertEqual(len(sa), len(sb))
        self.assertTrue(sb[["id", "body", "r"]].equals(sa[["id", "body", "r"]]))
        self.assertTrue(((sb["x"] - sa["x"]).abs() <= 1e-15 * (1 + sa["x"].abs())).all())
        again = self.run_scene("h5_again", "--set", "time.end=1.0", "--set", "output.tables=hdf5")
        self.assertEqual((h5 / "frames.h5").read_bytes(), (again / "frames.h5").read_bytes())

    def test_stopped_resumed_and_continued_runs_give_one_runs_tables(self):
        full = self.run_scene("full", "--set", "time.end=1.5", "--set", "output.tables=hdf5")
        part = self.run_scene("part", "--set", "time.end=1.5", "--set", "output.tables=hdf5",
                              "--stop-at", "0.5")
        subprocess.run([SOLVER, "run", "--resume", str(part), "-q"], check=True)
        staged = self.run_scene("staged", "--set", "time.end=0.75", "--set", "output.tables=hdf5",
                                "--final-checkpoint")
        subprocess.run([SOLVER, "run", "--resume", str(staged), "--set", "time.end=1.5", "-q"],
                       check=True)
        want = self.tables(full)
        for out in (part, staged):
            got = self.tables(out)
            for t in want:
                self.assertTrue(got[t].equals(want[t]), (out.name, t))
        # A later stage may not switch the frames' form.
        kept = self.run_scene("kept", "--set", "time.end=0.25", "--set", "output.tables=hdf5",
                              "--final-checkpoint")
        r = subprocess.run([SOLVER, "run", "--resume", str(kept), "--set", "time.end=0.5",
                            "--set", "output.tables=csv", "-q"], capture_output=True, text=True)
        self.assertEqual(r.returncode, 2, r.stderr)
        self.assertIn("output.tables", r.stderr)


if __name__ == "__main__":
    unittest.main(verbosity=2)
