"""A scene of 1e6 elements (a 1000 x 1000 hexagonal lattice of touching disks, one CDE
with ~3e6 pore-springs, on a planar floor under gravity) loads, validates and runs three
steps; the peak memory of the run is measured and printed (ctest, Debian's python3).
Usage: test_million_elements.py EDEM_BINARY"""

import json
import resource
import shutil
import subprocess
import sys
import tempfile
import unittest
from pathlib import Path

EDEM = sys.argv.pop(1)
SCENE = """time: {dt: 1.0e-4, end: 3.0e-4}
output: {series_interval: 1.0e-4, frame_interval: 1.0}
gravity: {magnitude: 9.81}
materials:
  rock: {rho: 2500, k_en: 6.0e+7, k_es: 1.5e+7, eta_en: 3.0e+3, eta_es: 7.0e+2, mu: 1.0}
pore_spring_sets:
  bond: {k_pn: 1.2e+7, k_ps: 3.0e+6, beta: 1.5, cohesion: 7.0e+6, mu: 1.0}
generators:
  - lattice: {origin: [0.1, 0.1], nx: 1000, ny: 1000, r: 0.1, pattern: hexagonal,
              material: rock, cde: true}
planar_walls:
  - {type: plane, point: [0, 0], normal: [0, 1], material: rock}
pore_springs:
  - {pairs: same_cde, gap: 0.001, set: bond}
"""


class MillionElements(unittest.TestCase):
    def test_loads_validates_and_runs_a_few_steps(self):
        tmp = Path(tempfile.mkdtemp(prefix="edem_1e6_"))
        try:
            scene = tmp / "million.yaml"
            scene.write_text(SCENE)
            check = subprocess.run([EDEM, "check", str(scene)], capture_output=True, text=True)
            self.assertEqual(check.returncode, 0, check.stderr)
            self.assertIn("elements: 1000000 (1000000 mobile", check.stdout)
            run = subprocess.run([EDEM, "run", str(scene), "--out", str(tmp / "out"), "-q"],
                                 capture_output=True, text=True)
            peak_mb = resource.getrusage(resource.RUSAGE_CHILDREN).ru_maxrss / 1024
            self.assertEqual(run.returncode, 0, run.stderr)
            summary = json.loads((tmp / "out" / "summary.json").read_text())
            self.assertEqual(summary["elements"], 1000000)
            self.assertEqual(summary["steps"], 3)
            self.assertGreater(summary["pore_springs"], 2900000)
            print(f"1e6 elements, {summary['pore_springs']} pore-springs: peak RSS {peak_mb:.0f} MB",
                  flush=True)
            self.assertLess(peak_mb, 16 * 1024)  # the machine has 24 GiB
        finally:
            shutil.rmtree(tmp)


if __name__ == "__main__":
    unittest.main(verbosity=2)
