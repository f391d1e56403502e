"""The run reader (python/edem_run.py) against a real run: every table loads with its
columns, and what it derives agrees with the solver's own summary.
    /usr/bin/python3 tests/python/test_edem_run.py build/release/solver/edem"""

import subprocess
import sys
import tempfile
import unittest
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT / "python"))
import edem_run  # noqa: E402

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


if __name__ == "__main__":
    unittest.main(verbosity=2)
