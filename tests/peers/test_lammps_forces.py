"""edem's contact forces against LAMMPS's, pair by pair and sphere by sphere, as LAMMPS's
own unit tests check a pair style against reference forces (issue 49).

LAMMPS (Debian's `lmp`) builds a random overlapping cluster of 63 spheres
(configs/lammps/cluster_forces.in) and writes, at step 0 and after `STEPS` steps, every
pair's normal force and tangential force vector (compute pair/local: the pair style's
single(), the contact history as it stands and the velocities of the dump) and every
sphere's state. edem runs the same spheres from LAMMPS's step 0 with the same law
(gran/hooke/history: k_en = kn, k_es = 2/7 kn, eta = m* gamma) and writes the same
quantities (contacts.csv: the law at the frame's state).

The two codes differ in named conventions, and each is accounted for:
- `new_over_limit`: a pair with no tangential history whose dashpot alone exceeds the
  Coulomb limit. LAMMPS zeroes its tangential force; edem holds it at mu max(F_n, 0).
- `pulling`: a pair whose normal force is attractive (the normal dashpot pulls). edem
  carries no friction there (Coulomb's mu max(F_n, 0)); LAMMPS allows mu |F_n|.
  (`unloaded`: with no tension, F_n clipped to zero: neither code carries friction.)
- `first_increment`: at step 0 edem's state holds its first step's spring, k dt v_t
  (LAMMPS's set-up leaves the history at zero): added to LAMMPS's force of a pair that
  sticks.
- `sliding`: a pair at the limit with a history. Both hold the total at the limit, but
  LAMMPS rescales the spring so that spring and dashpot together lie along their sum,
  edem holds the spring at the limit along its trial and drops the dashpot: the magnitudes
  agree, the directions may not.
- the lever: edem's contact point is midway across the overlap, LAMMPS's at each
  sphere's radius; the relative velocity at it differs by the spins times half the
  overlap. At step 0 the spins are zero; after the steps it moves the sticking pairs'
  dashpot and spring increments, and with it the trajectories.
- the history's rotation: LAMMPS projects the shear displacement onto the new tangent
  plane, edem turns it at its length (a second-order difference per step).
- `tsuji_alpha` (Hertz): LAMMPS's Tsuji alpha is a polynomial fit, 0.7073 of edem's
  closed form at e = 0.5; LAMMPS is given the restitution whose fit is edem's alpha.
At step 0 every pair falls in one class and the rest, `sticking`, must agree to
round-off, as must each sphere's total once the classes' differences are added back.
After the steps, with the conventions brought together (no tension in both, no
tangential dashpot), the trajectories have parted by the lever's and the rotation's
share: the positions, and the forces of the pairs that stick in both codes, agree to the
bounds each case asserts; in every case every edem pair keeps Coulomb's inequality, and
every LAMMPS pair its own mu |F_n|.

Exit 77 (ctest's skip) without `lmp`, unless EDEM_REQUIRE_PEERS=1 (CI installs LAMMPS).
Usage: test_lammps_forces.py EDEM"""

import math
import os
import shutil
import subprocess
import sys
import tempfile
import unittest
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]
DECK = ROOT / "configs" / "lammps" / "cluster_forces.in"
EDEM = None
STEPS = 300
DT = 1.0e-4
KN, MU = 1000.0, 0.5                # Hooke: kn, and every case's friction
E, NU, E_REST = 1.0e4, 0.3, 0.5      # Hertz: Young's modulus, Poisson's ratio, restitution
E_STAR = E / (2 * (1 - NU * NU))
G_STAR = E / (4 * (2 - NU) * (1 + NU))


def read_dump(path):
    """A LAMMPS dump's snapshots: {step: (columns, rows)}."""
    out, lines = {}, Path(path).read_text().splitlines()
    k = 0
    while k < len(lines):
        assert lines[k].startswith("ITEM: TIMESTEP"), lines[k]
        step = int(lines[k + 1])
        n = int(lines[k + 3])
        cols = lines[k + 8].split()[2:]
        rows = [[float(v) for v in line.split()] for line in lines[k + 9:k + 9 + n]]
        out[step] = (cols, rows)
        k += 9 + n
    return out


def table(snapshot):
    cols, rows = snapshot
    return [dict(zip(cols, r)) for r in rows]


def sub(a, b):
    return [x - y for x, y in zip(a, b)]


def norm(a):
    return math.sqrt(sum(x * x for x in a))


def dot(a, b):
    return sum(x * y for x, y in zip(a, b))


class Cluster:
    """One law on LAMMPS's cluster in both codes (a mixin: each case names its law)."""
    LAW = ""           # LAMMPS's law.in
    CONTACT_LAW = ""   # edem's contact_law section
    MATERIAL = ""      # edem's material keys beside rho
    SPRING = None      # the first increment's stiffness at an overlap: k(delta, r*)

    @classmethod
    def setUpClass(cls):
        cls.work = Path(tempfile.mkdtemp(prefix="edem_lammps_forces_"))
        (cls.work / "law.in").write_text(cls.LAW + "\n")
        env = dict(os.environ, OMP_NUM_THREADS="1")
        subprocess.run([shutil.which("lmp"), "-var", "steps", str(STEPS), "-var", "dt", repr(DT),
                        "-in", str(DECK), "-log", "log.lammps", "-screen", "none"],
                       cwd=cls.work, check=True, env=env)
        cls.atoms = {s: table(v) for s, v in read_dump(cls.work / "atoms.dump").items()}
        cls.pairs = {s: table(v) for s, v in read_dump(cls.work / "pairs.dump").items()}
        start = cls.atoms[0]
        cls.radius = {int(a["id"]): a["radius"] for a in start}
        # edem's scene: LAMMPS's spheres at step 0; rho from the mass; the law's numbers.
        r = start[0]["radius"]
        rho = start[0]["mass"] / (4 / 3 * math.pi * r ** 3)
        lines = [
            "dimension: 3",
            f"time: {{dt: {DT!r}, end: {STEPS * DT!r}, force_dt: true}}",
            f"output: {{frame_interval: {STEPS * DT!r}, series_interval: {STEPS * DT!r},"
            " contacts: true}",
            "stability: {overlap_tolerance: 0.5, max_overlap: 0.6}",
            f"contact_law: {{{cls.CONTACT_LAW}}}",
            "materials:",
            f"  m: {{rho: {rho!r}, {cls.MATERIAL}}}",
            "elements:",
        ]
        for a in start:
            lines.append(f"  - {{id: {int(a['id'])}, x: [{a['x']!r}, {a['y']!r}, {a['z']!r}],"
                         f" r: {a['radius']!r}, material: m,"
                         f" v: [{a['vx']!r}, {a['vy']!r}, {a['vz']!r}]}}")
        scene = cls.work / "cluster.yaml"
        scene.write_text("\n".join(lines) + "\n")
        subprocess.run([EDEM, "run", "-q", str(scene), "--out", str(cls.work / "edem")],
                       check=True)
        cls.edem_pairs = {}
        cls.edem_frames = {}
        with open(cls.work / "edem" / "contacts.csv") as f:
            head = f.readline().strip().split(",")
            for line in f:
                row = dict(zip(head, line.strip().split(",")))
                step = round(float(row["time"]) / DT)
                i, j = int(row["id_i"]), int(row["id_j"])
                on_i = [float(row[c]) for c in ("fx", "fy", "fz")]
                cls.edem_pairs.setdefault(step, {})[(i, j)] = (float(row["fn"]), on_i)
        with open(cls.work / "edem" / "frames.csv") as f:
            head = f.readline().strip().split(",")
            for line in f:
                row = dict(zip(head, line.strip().split(",")))
                step = round(float(row["time"]) / DT)
                cls.edem_frames.setdefault(step, {})[int(row["id"])] = row

    @classmethod
    def tearDownClass(cls):
        shutil.rmtree(cls.work, ignore_errors=True)

    def lammps_pairs(self, step):
        """LAMMPS's pairs in contact at a step: {(i, j): (F_n, F_t on i, unit normal from
        i to j)}, i < j."""
        pos = {int(a["id"]): (a["x"], a["y"], a["z"]) for a in self.atoms[step]}
        out = {}
        for p in self.pairs.get(step, []):
            i, j = int(p["c_pp[1]"]), int(p["c_pp[2]"])
            if p["c_pl[1]"] >= self.radius[i] + self.radius[j]:
                continue  # a neighbour, not a contact
            ft = [p["c_pl[3]"], p["c_pl[4]"], p["c_pl[5]"]]
            fn = p["c_pl[2]"]
            if i > j:
                i, j, ft = j, i, [-x for x in ft]
            n = sub(pos[j], pos[i])
            n = [x / norm(n) for x in n]
            out[(i, j)] = (fn, ft, n)
        return out

    def edem_split(self, step):
        """edem's pairs at a step as LAMMPS's: {(i, j): (F_n, force on i, its tangential
        part, unit normal from i to j)}, i < j, in edem's own frame."""
        frame = self.edem_frames[step]
        pos = {s: [float(frame[s][c]) for c in ("x", "y", "z")] for s in frame}
        out = {}
        for (i, j), (fn, on_i) in self.edem_pairs.get(step, {}).items():
            if i > j:
                i, j, on_i = j, i, [-x for x in on_i]
            n = sub(pos[j], pos[i])
            n = [x / norm(n) for x in n]
            out[(i, j)] = (fn, on_i, [f + fn * c for f, c in zip(on_i, n)], n)
        return out

    def first_increment(self, key, n, overlap):
        """edem's first step's spring at step 0, k dt v_t (the spins are zero): LAMMPS's
        set-up leaves the history at zero."""
        vel = {int(a["id"]): (a["vx"], a["vy"], a["vz"]) for a in self.atoms[0]}
        dv = sub(vel[key[1]], vel[key[0]])
        vt = [a - dot(dv, n) * b for a, b in zip(dv, n)]
        r_eff = self.radius[key[0]] * self.radius[key[1]] / (self.radius[key[0]] + self.radius[key[1]])
        return [self.SPRING(overlap, r_eff) * DT * v for v in vt]

    def compare(self, step):
        """Each pair classified and compared: the classes, each class's worst differences
        (over the largest F_n) and each sphere's account of the named differences."""
        lmp, mine = self.lammps_pairs(step), self.edem_split(step)
        if step == 0:
            self.assertEqual(set(lmp), set(mine), "the same pairs in contact")
        only = set(lmp) ^ set(mine)
        lmp = {k: v for k, v in lmp.items() if k in mine}
        classes, worst, account = {}, {}, {}
        scale = max(abs(v[0]) for v in lmp.values())
        for key, (fn_l, ft_l, n) in lmp.items():
            fn_e, on_i, ft_e, _ = mine[key]
            raw = ft_l
            limit = MU * max(fn_e, 0.0)
            if fn_e < 0:
                cls = "pulling"
            elif fn_e == 0:
                cls = "unloaded"  # no tension: the dashpot's pull clipped to F_n = 0
            elif norm(raw) == 0 and norm(ft_e) >= limit * (1 - 1e-12) and norm(ft_e) > 0:
                cls = "new_over_limit"
            elif norm(ft_e) >= limit * (1 - 1e-12) and norm(ft_e) > 0:
                cls = "sliding"
            else:
                cls = "sticking"
            if step == 0 and cls == "sticking":
                overlap = self.radius[key[0]] + self.radius[key[1]] - norm(
                    sub([self.atoms[0][key[1] - 1][c] for c in "xyz"],
                        [self.atoms[0][key[0] - 1][c] for c in "xyz"]))
                ft_l = [f + g for f, g in zip(ft_l, self.first_increment(key, n, overlap))]
            classes[cls] = classes.get(cls, 0) + 1
            w = worst.setdefault(cls, [0.0, 0.0])
            w[0] = max(w[0], abs(fn_e - fn_l) / scale)
            w[1] = max(w[1], norm(sub(ft_e, ft_l)) / scale)
            # edem's friction never exceeds mu max(F_n, 0) (to the vector's round-off), nor
            # LAMMPS's its own mu |F_n|.
            self.assertLessEqual(norm(ft_e), limit + 1e-12 * scale, (key, cls))
            self.assertLessEqual(norm(raw), MU * abs(fn_l) + 1e-12 * scale, (key, cls))
            if step == 0 and cls == "new_over_limit":  # LAMMPS 0, edem at the limit
                self.assertAlmostEqual(norm(ft_e) / limit, 1.0, delta=1e-12)
            if cls in ("pulling", "unloaded"):  # edem none
                self.assertLessEqual(norm(ft_e), 1e-12 * scale)
            if step == 0:
                # Each sphere's account: a sticking pair's first increment (its closed form
                # above), the other classes' differences as they are.
                diff = sub(ft_l, raw) if cls == "sticking" else sub(ft_e, raw)
                for s, sign in ((key[0], 1), (key[1], -1)):
                    acc = account.setdefault(s, [0.0, 0.0, 0.0])
                    for k in range(3):
                        acc[k] += sign * diff[k]
        return classes, worst, account, scale, lmp, mine, only

    @staticmethod
    def sphere_totals(pairs):
        totals = {}
        for (i, j), f in pairs.items():
            for s, sign in ((i, 1), (j, -1)):
                t = totals.setdefault(s, [0.0, 0.0, 0.0])
                for k in range(3):
                    t[k] += sign * f[k]
        return totals

    def report(self, step, classes, worst, scale):
        print(f"\n{type(self).__name__} step {step}: {sum(classes.values())} pairs {classes}")
        for cls, (d_fn, d_ft) in sorted(worst.items()):
            print(f"  {cls}: worst |dF_n| {d_fn:.2e}, |dF_t| {d_ft:.2e} of max F_n {scale:.4g}")

    def test_step_zero_agrees_to_round_off_once_the_conventions_are_named(self):
        classes, worst, account, scale, lmp, mine, _ = self.compare(0)
        self.report(0, classes, worst, scale)
        # The normal force agrees on every pair; the tangential on the sticking ones, with
        # edem's first increment added to LAMMPS's.
        for cls, (d_fn, d_ft) in worst.items():
            self.assertLess(d_fn, self.NORMAL_AT_ZERO, cls)
        self.assertLess(worst["sticking"][1], 1e-12)
        self.assertGreater(classes.get("sticking", 0), 10)
        # Each sphere's total: LAMMPS's (from its pairs, and its own sum) plus the named
        # differences is edem's.
        lmp_vec = {k: [-fn * c + t for c, t in zip(n, ft)] for k, (fn, ft, n) in lmp.items()}
        lmp_total = self.sphere_totals(lmp_vec)
        edem_total = self.sphere_totals({k: v[1] for k, v in mine.items()})
        dumped = {int(a["id"]): (a["fx"], a["fy"], a["fz"]) for a in self.atoms[0]}
        worst_total = raw_total = worst_dump = 0.0
        for s, t in edem_total.items():
            expect = [lt + a for lt, a in zip(lmp_total[s], account.get(s, [0.0] * 3))]
            worst_total = max(worst_total, norm(sub(t, expect)) / scale)
            raw_total = max(raw_total, norm(sub(t, lmp_total[s])) / scale)
            worst_dump = max(worst_dump, norm(sub(lmp_total[s], dumped[s])) / scale)
        print(f"  per sphere: edem - LAMMPS {raw_total:.2e}, edem - (LAMMPS + named)"
              f" {worst_total:.2e}; LAMMPS's pairs against its own sum {worst_dump:.2e}")
        self.assertLess(worst_total, self.NORMAL_AT_ZERO)
        self.assertLess(worst_dump, 1e-12)

    def test_after_the_steps(self):
        end = STEPS
        pos_l = {int(a["id"]): (a["x"], a["y"], a["z"]) for a in self.atoms[end]}
        frames = self.edem_frames[end]
        drift = max(norm(sub([float(frames[s][c]) for c in ("x", "y", "z")], pos_l[s]))
                    for s in pos_l)
        classes, worst, account, scale, lmp, mine, only = self.compare(end)
        self.report(end, classes, worst, scale)
        print(f"  positions within {drift:.2e}; {len(only)} pairs in contact in one code only")
        self.after(drift, classes, worst, only)


class HookeHistory(Cluster, unittest.TestCase):
    """The issue's case: gran/hooke/history with strong tangential damping. After the steps
    the trajectories have parted by the conventions (a third of the pairs start as
    new_over_limit, which LAMMPS leaves without friction): only the inequality holds."""
    LAW = "pair_style gran/hooke/history 1000.0 NULL 50.0 25.0 0.5 1\npair_coeff * *"
    CONTACT_LAW = "normal_damping: full"
    MATERIAL = f"k_en: {KN!r}, k_es: {2 / 7 * KN!r}, eta_en: 25.0, eta_es: 12.5, mu: {MU!r}"
    SPRING = staticmethod(lambda overlap, r_eff: 2 / 7 * KN)
    NORMAL_AT_ZERO = 1e-12

    def test_step_zero_exercises_the_conventions(self):
        classes = self.compare(0)[0]
        self.assertGreater(classes.get("new_over_limit", 0), 10)
        self.assertGreater(classes.get("pulling", 0), 5)

    def after(self, drift, classes, worst, only):
        pass  # the inequality, in compare()


class GranularNoTension(Cluster, unittest.TestCase):
    """The conventions brought together: LAMMPS's granular hooke with limit_damping (no
    tension) and no tangential dashpot, edem's normal_damping: no_tension. What is left
    is the lever (midway across the overlap against the radius) and the history's
    rotation; after the steps the positions and the sticking pairs' forces agree to
    within the bounds asserted."""
    LAW = ("pair_style granular\npair_coeff * * hooke 1000.0 25.0 tangential linear_history "
           f"{2 / 7 * KN!r} 0.0 {MU!r} damping velocity limit_damping")
    CONTACT_LAW = "normal_damping: no_tension"
    MATERIAL = f"k_en: {KN!r}, k_es: {2 / 7 * KN!r}, eta_en: 25.0, eta_es: 0, mu: {MU!r}"
    SPRING = staticmethod(lambda overlap, r_eff: 2 / 7 * KN)
    NORMAL_AT_ZERO = 1e-12

    def after(self, drift, classes, worst, only):
        # Measured: positions within 2.5e-4, forces within 8.6e-3 of the largest.
        self.assertEqual(classes.get("pulling", 0), 0)
        self.assertLess(drift, 1e-3)
        self.assertLess(worst["sticking"][0], 2e-2)
        self.assertLess(worst["sticking"][1], 2e-2)


def tsuji_exact(e):
    """edem's Tsuji alpha (hertz_mindlin.hpp: its restitution checked by an independent
    integration of the impact to 1e-6)."""
    return math.sqrt(5) * -math.log(e) / math.sqrt(math.pi ** 2 + math.log(e) ** 2)


def tsuji_lammps(e):
    """LAMMPS's (pair granular, damping tsuji): a polynomial fit of Tsuji et al.'s graph."""
    return (1.2728 - 4.2783 * e + 11.087 * e ** 2 - 22.348 * e ** 3 + 27.467 * e ** 4
            - 18.022 * e ** 5 + 4.8218 * e ** 6)


def lammps_restitution_for(alpha):
    """The restitution to give LAMMPS for its fit to return alpha (it falls with e on
    (0, 1]), by bisection."""
    lo, hi = 1e-3, 1.0
    for _ in range(200):
        mid = 0.5 * (lo + hi)
        lo, hi = (mid, hi) if tsuji_lammps(mid) > alpha else (lo, mid)
    return 0.5 * (lo + hi)


# `tsuji_alpha`: at e = 0.5 LAMMPS's fit gives alpha 0.3407, edem's closed form 0.4818
# (LAMMPS's two spheres with e = 0.5 part at 0.616). LAMMPS is given the restitution whose
# fit is edem's alpha, so that both run the same dashpot.
E_LAMMPS = lammps_restitution_for(tsuji_exact(E_REST))


class HertzMindlin(Cluster, unittest.TestCase):
    """Hertz with Tsuji's dashpot and Mindlin's spring: LAMMPS's granular hertz/material,
    damping tsuji (at E_LAMMPS: `tsuji_alpha`) with limit_damping, and tangential
    mindlin_rescale/force (the history a force, scaled down as the contact unloads, as
    edem's spring_slider.hpp does) with no tangential dashpot; edem's no_tension. After
    the steps the lever and the history's rotation are what is left, as with Hooke."""
    LAW = ("pair_style granular\npair_coeff * * hertz/material "
           f"{E!r} {E_LAMMPS!r} {NU!r} tangential mindlin_rescale/force NULL 0.0 {MU!r}"
           " damping tsuji limit_damping")
    CONTACT_LAW = "normal: hertz, normal_damping: no_tension"
    MATERIAL = f"E: {E!r}, nu: {NU!r}, restitution: {E_REST!r}, mu: {MU!r}"
    SPRING = staticmethod(lambda overlap, r_eff: 8 * G_STAR * math.sqrt(r_eff * overlap))
    NORMAL_AT_ZERO = 1e-10  # the bisection's alpha and LAMMPS's sums of the fit's powers

    def test_the_fit_and_the_closed_form(self):
        self.assertAlmostEqual(tsuji_lammps(E_LAMMPS), tsuji_exact(E_REST), delta=1e-12)
        self.assertAlmostEqual(tsuji_lammps(0.5) / tsuji_exact(0.5), 0.70727, delta=1e-5)

    def after(self, drift, classes, worst, only):
        # Measured: 1.7e-3 and 4e-2 (the one pair new_over_limit at step 0, which LAMMPS
        # leaves without friction, parts the trajectories besides the lever).
        self.assertEqual(classes.get("pulling", 0), 0)
        self.assertLess(drift, 4e-3)
        self.assertLess(worst["sticking"][0], 8e-2)
        self.assertLess(worst["sticking"][1], 8e-2)


if __name__ == "__main__":
    if len(sys.argv) < 2:
        sys.exit(__doc__.split("Usage: ")[1])
    EDEM = sys.argv.pop(1)
    if shutil.which("lmp") is None:
        if os.environ.get("EDEM_REQUIRE_PEERS") == "1":
            sys.exit("lmp not found (Debian package lammps), and EDEM_REQUIRE_PEERS=1")
        print("skipped: lmp not found (Debian package lammps)")
        sys.exit(77)
    unittest.main(verbosity=2)
