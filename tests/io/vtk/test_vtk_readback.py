"""ParaView output read back (ctest, Debian's /usr/bin/python3): run a scene with
output.vtk on, parse every .vtp and the .pvd with a real XML parser, and check counts,
types and values against the run's CSV outputs. With ParaView (`pvpython`, or Debian's
`pvbatch3.x` from packages paraview and python3-paraview, under xvfb-run without a
display) the files are also loaded by ParaView's own reader and tools/paraview/open_run.py
is run; otherwise those tests are skipped. Usage: test_vtk_readback.py EDEM_BINARY [unittest args]"""

import csv
import math
import os
import shutil
import subprocess
import sys
import tempfile
import unittest
import xml.etree.ElementTree as ET
from pathlib import Path

ROOT = Path(__file__).resolve().parents[3]
EDEM = sys.argv.pop(1) if len(sys.argv) > 1 else str(ROOT / "build/release/solver/edem")
SCENE = ROOT / "configs/scenes/fig5_medium.yaml"  # CDEs that crack while they settle
TYPES = {"radius": ("Float64", 1), "velocity": ("Float64", 3),
         "angular_velocity": ("Float64", 3), "rotation": ("Float64", 1), "body": ("Int32", 1),
         "material": ("Int32", 1), "cde": ("Int32", 1), "wall": ("UInt8", 1),
         "id": ("Int64", 1)}
CELL_TYPES = {"set": ("Int32", 1), "normal_force": ("Float64", 1),
              "tangential_force": ("Float64", 1), "moment": ("Float64", 1), "intact": ("UInt8", 1)}


def paraview():
    """How to run a ParaView Python script here: pvpython, or Debian's pvbatch3.x, under
    xvfb-run when there is no display (pvbatch needs an X server); None without ParaView."""
    import glob
    exe = shutil.which("pvpython") or next(iter(sorted(glob.glob("/usr/bin/pvbatch3*"))), None)
    if exe is None:
        return None
    if not os.environ.get("DISPLAY") and shutil.which("xvfb-run"):
        return ["xvfb-run", "-a", exe]
    return [exe]


PARAVIEW = paraview()


def run_with_paraview(args):
    """Up to two retries when the X server under xvfb-run aborts ParaView at start-up
    (SIGABRT: seen once in three runs here, and twice in a row in one clean-clone CI run
    beside the other tests); any other failure is the test's."""
    r = subprocess.run([*PARAVIEW, *args], capture_output=True, text=True)
    for _ in range(2):
        if r.returncode != 134 or PARAVIEW[0] != "xvfb-run":
            break
        r = subprocess.run([*PARAVIEW, *args], capture_output=True, text=True)
    return r


def run_paraview(script_text, *args):
    f = Path(tempfile.mkdtemp(prefix="edem_pv_")) / "script.py"
    f.write_text(script_text)
    return run_with_paraview([str(f), *args])


def rows(path):
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def arrays(parent):
    out = {}
    for a in parent.findall("DataArray"):
        kind = float if a.get("type").startswith("Float") else int
        out[a.get("Name")] = (a.get("type"), int(a.get("NumberOfComponents", "1")),
                              [kind(v) for v in (a.text or "").split()])
    return out


class VtkReadBack(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.tmp = Path(tempfile.mkdtemp(prefix="edem_vtk_"))
        cls.out = cls.tmp / "run"
        r = subprocess.run([EDEM, "run", str(SCENE), "--out", str(cls.out), "--quiet",
                            "--set", "output.vtk=true", "--set", "output.contacts=true",
                            "--set", "time.end=1.0",
                            "--set", "output.frame_interval=0.25"],
                           capture_output=True, text=True)
        assert r.returncode == 0, r.stderr

    @classmethod
    def tearDownClass(cls):
        shutil.rmtree(cls.tmp)

    def test_collection_lists_one_file_per_frame_time(self):
        pvd = ET.parse(self.out / "vtk/frames.pvd").getroot()
        self.assertEqual(pvd.get("type"), "Collection")
        sets = pvd.find("Collection").findall("DataSet")
        times = sorted({float(r["time"]) for r in rows(self.out / "frames.csv")})
        self.assertEqual([float(d.get("timestep")) for d in sets], times)
        self.assertEqual(len(times), 5)  # 0, 0.25, ..., 1.0
        for d in sets:
            self.assertTrue((self.out / "vtk" / d.get("file")).is_file())
        self.assertFalse((self.out / "vtk.partial").exists())

    def test_every_frame_matches_the_csv_outputs(self):
        elements = rows(self.out / "elements.csv")
        springs = rows(self.out / "pore_springs.csv")
        breaks = rows(self.out / "breaks.csv")
        frames = rows(self.out / "frames.csv")
        self.assertGreater(len(breaks), 0, "the scene must crack for this test to bite")
        sets = ET.parse(self.out / "vtk/frames.pvd").getroot().find("Collection")
        for d in sets.findall("DataSet"):
            t = float(d.get("timestep"))
            piece = ET.parse(self.out / "vtk" / d.get("file")).getroot().find("PolyData/Piece")
            n, m = int(piece.get("NumberOfPoints")), int(piece.get("NumberOfLines"))
            self.assertEqual(n, len(elements))
            self.assertEqual(m, len(springs))
            point = arrays(piece.find("PointData"))
            cell = arrays(piece.find("CellData"))
            for name, (typ, comps) in TYPES.items():
                self.assertEqual(point[name][:2], (typ, comps), name)
                self.assertEqual(len(point[name][2]), n * comps, name)
            for name, (typ, comps) in CELL_TYPES.items():
                self.assertEqual(cell[name][:2], (typ, comps), name)
                self.assertEqual(len(cell[name][2]), m * comps, name)
            xyz = arrays(piece.find("Points"))["position"][2]
            now = [r for r in frames if float(r["time"]) == t]
            self.assertEqual(len(now), n)
            for i, r in enumerate(now):
                self.assertEqual(point["id"][2][i], int(r["id"]))
                self.assertEqual(xyz[3 * i], float(r["x"]))
                self.assertEqual(xyz[3 * i + 1], float(r["y"]))
                self.assertEqual(point["velocity"][2][3 * i], float(r["vx"]))
                self.assertEqual(point["angular_velocity"][2][3 * i + 2], float(r["omega"]))
                self.assertEqual(point["rotation"][2][i], float(r["rotation"]))
                self.assertEqual(point["body"][2][i], int(r["body"]))
                self.assertEqual(point["radius"][2][i], float(elements[i]["r"]))
                self.assertEqual(point["wall"][2][i], int(elements[i]["wall"]))
            # Lines join the right elements; broken = the springs in breaks.csv so far.
            conn = arrays(piece.find("Lines"))["connectivity"][2]
            offsets = arrays(piece.find("Lines"))["offsets"][2]
            self.assertEqual(offsets, [2 * (k + 1) for k in range(m)])
            ids = point["id"][2]
            broken_pairs = {(b["id_i"], b["id_j"]) for b in breaks if float(b["time"]) <= t}
            for k, s in enumerate(springs):
                self.assertEqual((ids[conn[2 * k]], ids[conn[2 * k + 1]]),
                                 (int(s["id_i"]), int(s["id_j"])))
                broken = (s["id_i"], s["id_j"]) in broken_pairs
                self.assertEqual(cell["intact"][2][k], 0 if broken else 1, (t, k))
                if broken:
                    self.assertEqual(cell["normal_force"][2][k], 0.0)
                self.assertTrue(math.isfinite(cell["normal_force"][2][k]))

    def test_contacts_and_planar_walls(self):
        # One contacts file a frame, its lines the rows of contacts.csv at that time.
        table = rows(self.out / "contacts.csv")
        sets = ET.parse(self.out / "vtk/contacts.pvd").getroot().find("Collection")
        frames = ET.parse(self.out / "vtk/frames.pvd").getroot().find("Collection")
        self.assertEqual([d.get("timestep") for d in sets.findall("DataSet")],
                         [d.get("timestep") for d in frames.findall("DataSet")])
        for d in sets.findall("DataSet"):
            t = float(d.get("timestep"))
            piece = ET.parse(self.out / "vtk" / d.get("file")).getroot().find("PolyData/Piece")
            now = [r for r in table if float(r["time"]) == t]
            self.assertEqual(int(piece.get("NumberOfLines")), len(now))
            cell = arrays(piece.find("CellData"))
            kinds = {"element_spring": 0, "planar_wall": 1, "pore_spring": 2}
            self.assertEqual(cell["kind"][2], [kinds[r["kind"]] for r in now])
            self.assertEqual(cell["normal_force"][2], [float(r["fn"]) for r in now])
        # The planar walls once, one line each.
        walls = ET.parse(self.out / "vtk/planar_walls.vtp").getroot().find("PolyData/Piece")
        import json
        summary = json.loads((self.out / "summary.json").read_text())
        self.assertEqual(int(walls.get("NumberOfLines")), summary["planar_walls"])

    @unittest.skipUnless(PARAVIEW, "ParaView (Debian packages paraview, python3-paraview) absent")
    def test_open_run_script_writes_a_state_and_a_picture(self):
        state, picture = self.tmp / "run.pvsm", self.tmp / "run.png"
        r = run_with_paraview([str(ROOT / "tools/paraview/open_run.py"), str(self.out),
                               "--state", str(state), "--screenshot", str(picture)])
        self.assertEqual(r.returncode, 0, r.stderr[-2000:])
        self.assertIn("planar_walls", state.read_text())
        self.assertIn("contacts", state.read_text())
        self.assertGreater(picture.stat().st_size, 10000)

    @unittest.skipUnless(PARAVIEW, "ParaView (Debian packages paraview, python3-paraview) absent")
    def test_paraview_reads_the_collection(self):
        script = (
            "from paraview.simple import *\n"
            f"r = PVDReader(FileName=r'{self.out / 'vtk/frames.pvd'}')\n"
            "r.UpdatePipeline(max(r.TimestepValues))\n"
            "d = servermanager.Fetch(r)\n"
            "print(d.GetNumberOfPoints(), d.GetNumberOfLines())\n")
        r = run_paraview(script)
        self.assertEqual(r.returncode, 0, r.stderr)
        n, m = (int(v) for v in r.stdout.split()[-2:])
        self.assertEqual(n, len(rows(self.out / "elements.csv")))
        self.assertEqual(m, len(rows(self.out / "pore_springs.csv")))


if __name__ == "__main__":
    unittest.main()
