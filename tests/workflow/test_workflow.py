"""The workflow's own tests (run by ctest with Debian's /usr/bin/python3):
a dry run of the full study, and a real run of the quick variant that checks every
figure and every table it must make."""

import json
import os
import re
import shutil
import subprocess
import sys
import unittest
from pathlib import Path

import numpy as np
import pandas as pd
import yaml

ROOT = Path(__file__).resolve().parents[2]
QUICK = ROOT / "configs" / "workflow-quick.yaml"


def snakemake(*args):
    return subprocess.run(["snakemake", *args], cwd=ROOT, capture_output=True, text=True)


def job_counts(text):
    return {m[1]: int(m[2]) for m in re.finditer(r"^(\w+)\s+(\d+)\s+\d+\s+\d+\s*$", text, re.M)}


class DryRun(unittest.TestCase):
    def test_full_study_plans_every_scene_sweep_point_and_figure(self):
        config = yaml.safe_load((ROOT / "configs" / "workflow.yaml").read_text())
        r = snakemake("-n", "--forceall", "-c2")
        self.assertEqual(r.returncode, 0, r.stderr + r.stdout)
        jobs = job_counts(r.stdout)
        self.assertEqual(jobs["run_scene"], len(config["scenes"]))
        points = 0
        for sweep in config["sweeps"].values():
            n = 1
            for spec in sweep.get("parameters", {}).values():
                n *= len(spec) if isinstance(spec, list) else spec["num"]
            linked = sweep.get("linked", {})
            if linked:  # lists of one length, varying together
                lengths = {len(v) for v in linked.values()}
                self.assertEqual(len(lengths), 1)
                n *= lengths.pop()
            points += n * sweep.get("replicates", 1)
        self.assertEqual(jobs["run_sweep_point"], points)
        # Each paper scene's ensemble, and the table of the sweeps' effects.
        ensemble = config["ensemble"]
        self.assertEqual(jobs["run_scene_replicate"],
                         sum(ensemble.get("scenes", {}).get(scene, ensemble["replicates"])
                             for scene in config["scenes"]))
        self.assertEqual(jobs["scene_ensembles"], 1)
        self.assertEqual(jobs["sweep_effects"], 1)
        self.assertEqual(jobs["collect_sweep"], len(config["sweeps"]))
        self.assertEqual(jobs["plot_sweep"], len(config["sweeps"]))
        # 12 snapshot figures in 2-D, 4 in 3-D, and Fig. 2.
        self.assertEqual(jobs["snapshot_figure"] + jobs["fig2_figure"], 17)
        # The column collapse studies (2-D, 3-D in a slot) and the heap: a run for each
        # rolling resistance, aspect ratio and seed; a table and a figure each.
        studies = ("column_collapse", "column_collapse_3d", "repose")
        self.assertEqual(jobs["column_collapse_run"],
                         sum(len(config[s].get("mu_r", [0])) * len(config[s]["aspect_ratios"])
                             * len(config[s].get("seeds", [1])) for s in studies))
        self.assertEqual(jobs["column_collapse"], 2)
        self.assertEqual(jobs["column_collapse_figure"], 2)
        self.assertEqual(jobs["repose"], 1)
        self.assertEqual(jobs["repose_figure"], 1)
        # The laboratory: each test on each seed (the lattice, which has no packing, once),
        # each rate, each stiffness ratio (on each seed but for the lattice), each strength
        # point on each seed; one table, one set of figures.
        lab = config["laboratory"]
        seeds = len(lab["seeds"])
        lattice = [t for t, spec in lab["tests"].items() if spec["kind"] == "lattice"]
        expected = ((len(lab["tests"]) - len(lattice)) * seeds + len(lattice)
                    + len(lab["rate"]["velocities"])
                    + sum(len(lab["stiffness"]["ratios"]) * (1 if t in lattice else seeds)
                          for t in lab["stiffness"]["tests"])
                    + len(lab["strength"]["tests"]) * len(lab["strength"]["beta"])
                    * len(lab["strength"]["cohesion"]) * seeds)
        self.assertEqual(jobs["lab_run"], expected)
        self.assertEqual(jobs["lab_collect"], 1)
        self.assertEqual(jobs["lab_figures"], 1)


class SweepConfig(unittest.TestCase):
    """A user's own sweep: a file with only a sweeps block runs over the study config; a
    misspelt metric stops the workflow as it is read, a misspelt key before any point
    runs, each in one line; a value gets one folder however it is written."""

    def config_file(self, text):
        f = Path(self.tmp.name) / "sweep.yaml"
        f.write_text(text)
        return str(f)

    def setUp(self):
        import tempfile
        self.tmp = tempfile.TemporaryDirectory()
        self.results = f"results-sweepcheck-{os.getpid()}"

    def tearDown(self):
        self.tmp.cleanup()
        shutil.rmtree(ROOT / self.results, ignore_errors=True)

    def sweep(self, metric="max_runout", key="materials.table3.mu", values="[0.4, 0.8]"):
        return self.config_file(f"""results: {self.results}
sweeps:
  my_mu:
    scene: fig8_model1
    parameters:
      {key}: {values}
    metrics: [{metric}, cdes_rotated_over_45deg]
""")

    def test_a_file_with_only_a_sweep_runs_that_sweep(self):
        r = snakemake("-n", "-c2", "--configfile", self.sweep(), "--",
                      f"{self.results}/sweeps/my_mu.csv")
        self.assertEqual(r.returncode, 0, r.stderr + r.stdout)
        jobs = job_counts(r.stdout)
        self.assertEqual(jobs["run_sweep_point"], 2)
        self.assertEqual(jobs["check_sweeps"], 1)

    def test_a_misspelt_metric_fails_as_the_workflow_is_read(self):
        r = snakemake("-n", "-c2", "--configfile", self.sweep(metric="max_runnout"))
        self.assertNotEqual(r.returncode, 0)
        self.assertIn("sweep my_mu: unknown metric 'max_runnout' (known: ", r.stdout + r.stderr)

    def test_a_misspelt_key_fails_before_any_point_runs(self):
        r = snakemake("-c1", "--configfile", self.sweep(key="materials.tabel3.mu"), "--",
                      f"{self.results}/sweeps/my_mu.csv")
        self.assertNotEqual(r.returncode, 0)
        out = r.stdout + r.stderr
        self.assertIn("sweep my_mu: error: --set materials.tabel3.mu=0.4: key 'materials.tabel3': "
                      "no materials entry named 'tabel3' (there are: table3)", out)
        self.assertFalse((ROOT / self.results / "sweeps" / "my_mu").exists())

    def test_a_lab_study_of_a_test_not_in_the_tests_fails_naming_it(self):
        # The laboratory's tests are the config's (each with its kind): a study that names
        # another stops the workflow as it is read, and a kind not known is a schema error.
        lab = """laboratory:
  tests: {lab_ucs: {kind: compression}}
  seeds: [7]
  strength: {tests: [lab_brazilian], beta: [1.01], cohesion: [10000]}
"""
        r = snakemake("-n", "-c2", "--configfile", self.config_file(f"results: {self.results}\n" + lab))
        self.assertNotEqual(r.returncode, 0)
        self.assertIn("laboratory: 'lab_brazilian' is not one of laboratory.tests (lab_ucs)",
                      r.stdout + r.stderr)
        r = snakemake("-n", "-c2", "--configfile", self.config_file(
            f"results: {self.results}\n" + lab.replace("compression", "squash")
            .replace("lab_brazilian", "lab_ucs")))
        self.assertNotEqual(r.returncode, 0)
        self.assertIn("squash", r.stdout + r.stderr)

    def test_one_folder_per_value_however_written(self):
        folders = set()
        for values in ("[1.0e3]", "[1000]", "[1.0e+3]", "{range: [1000, 2000], num: 2}"):
            r = snakemake("-n", "-c2", "--configfile",
                          self.sweep(key="materials.table3.k_en", values=values))
            self.assertEqual(r.returncode, 0, r.stderr + r.stdout)
            folders |= set(re.findall(r"point=materials\.table3\.k_en=([^\s,/]+)", r.stdout))
        self.assertEqual(folders, {"1000", "2000"})

    def test_a_sweep_takes_any_scene_file(self):
        mine = Path(self.tmp.name) / "my_slope.yaml"
        shutil.copy(ROOT / "configs" / "scenes" / "fig8_model1.yaml", mine)
        text = Path(self.sweep()).read_text().replace("scene: fig8_model1", f"scene: {mine}")
        r = snakemake("-n", "-c2", "--configfile", self.config_file(text), "--",
                      f"{self.results}/sweeps/my_mu.csv")
        self.assertEqual(r.returncode, 0, r.stderr + r.stdout)
        self.assertEqual(job_counts(r.stdout)["run_sweep_point"], 2)
        self.assertIn(str(mine), r.stdout)
        self.assertNotIn("configs/scenes/my_slope.yaml", r.stdout)
        self.assertIn(f"{self.results}/sweeps/my_mu/materials.table3.mu=0.4/summary.json",
                      r.stdout)

    def test_a_users_sweep_has_its_own_home_and_no_stale_points(self):
        sweeps = ROOT / self.results / "sweeps"
        figure = f"{self.results}/sweeps/sweep_my_mu.png"
        r = snakemake("-c2", "--configfile", self.sweep(), "--",
                      f"{self.results}/sweeps/my_mu.csv", figure)
        self.assertEqual(r.returncode, 0, r.stderr[-3000:])
        self.assertTrue((ROOT / figure).is_file())
        self.assertFalse((ROOT / "paper-figures" / "sweep_my_mu.png").exists())
        # Asked among the paper's figures: an error naming its home.
        r = snakemake("-n", "-c2", "--configfile", self.sweep(), "--",
                      "paper-figures/sweep_my_mu.png")
        self.assertNotEqual(r.returncode, 0)
        self.assertIn(f"its figure is {figure}", r.stdout + r.stderr)
        point = sweeps / "my_mu" / "materials.table3.mu=0.4"
        self.assertTrue((point / "summary.json").is_file())
        # The same sweep with replicates and one value fewer: the unreplicated run of 0.4
        # and the dropped 0.8 go, the replicates stay.
        text = Path(self.sweep(values="[0.4]")).read_text().replace(
            "    scene: fig8_model1\n", "    scene: fig8_model1\n    replicates: 2\n")
        r = snakemake("-c2", "--configfile", self.config_file(text), "--",
                      f"{self.results}/sweeps/my_mu.csv")
        self.assertEqual(r.returncode, 0, r.stderr[-3000:])
        self.assertFalse((point / "summary.json").exists(), "the unreplicated run stayed")
        self.assertFalse((point / "series.csv").exists())
        for k in (1, 2):
            self.assertTrue((point / f"perturb.seed={k}" / "summary.json").is_file())
        self.assertFalse((sweeps / "my_mu" / "materials.table3.mu=0.8").exists())
        self.assertEqual(len(pd.read_csv(sweeps / "my_mu.csv")), 2)

    def test_a_missing_scene_file_is_named(self):
        text = Path(self.sweep()).read_text().replace("scene: fig8_model1",
                                                      "scene: no/such/slope.yaml")
        r = snakemake("-n", "-c2", "--configfile", self.config_file(text))
        self.assertNotEqual(r.returncode, 0)
        self.assertIn("scene no/such/slope.yaml: no scene file no/such/slope.yaml",
                      r.stdout + r.stderr)

    def test_an_ensemble_count_for_no_scene_is_named(self):
        text = Path(self.sweep()).read_text() + (
            "ensemble:\n  replicates: 2\n  amplitude: 1.0e-5\n  scenes: {fig3_cse1: 4}\n")
        r = snakemake("-n", "-c2", "--configfile", self.config_file(text))
        self.assertNotEqual(r.returncode, 0)
        self.assertIn("ensemble.scenes.fig3_cse1: not a scene of `scenes` (there are: ",
                      r.stdout + r.stderr)


# --config solver=PATH: the runs use that binary, and no rule has it as an output (a job's
# outputs are deleted before it runs), even when the sources are newer than it.
class ExternalSolver(unittest.TestCase):
    def setUp(self):
        import tempfile
        self.tmp = tempfile.TemporaryDirectory()
        self.solver = Path(self.tmp.name) / "bin" / "edem"
        self.solver.parent.mkdir()
        shutil.copy2(ROOT / "build" / "release" / "solver" / "edem", self.solver)
        os.utime(self.solver, (1e9, 1e9))  # older than every source
        self.results = f"results-external-{os.getpid()}"

    def tearDown(self):
        self.tmp.cleanup()
        shutil.rmtree(ROOT / self.results, ignore_errors=True)

    def test_an_outside_solver_is_never_an_output(self):
        target = f"{self.results}/fig3_case1/summary.json"
        config = ["--config", f"solver={self.solver}", f"results={self.results}"]
        r = snakemake("-n", "-c1", "--forceall", *config, "--", target)
        self.assertEqual(r.returncode, 0, r.stderr + r.stdout)
        self.assertNotIn("build_solver", r.stdout, "the outside binary needs no build")
        self.assertIn(str(self.solver), r.stdout)
        # Every study tool is still built here; the outside binary is not among its outputs.
        r = snakemake("-n", "-c1", "--forceall", *config, "--", "build/release/edem.built")
        self.assertEqual(r.returncode, 0, r.stderr + r.stdout)
        block = r.stdout[r.stdout.index("rule build_solver:"):]
        block = block[: block.index("\n\n")]
        self.assertNotIn(str(self.solver), block)
        # A real run leaves the binary in place and runs with it.
        before = self.solver.read_bytes()
        r = snakemake("-c1", *config, "--", target)
        self.assertEqual(r.returncode, 0, r.stderr + r.stdout)
        self.assertEqual(self.solver.read_bytes(), before)
        self.assertTrue((ROOT / target).is_file())

    def test_the_build_declares_no_binary(self):
        # Snakemake deletes a job's outputs before it runs it: with build/ linked to
        # another checkout's build, a build rule whose outputs were the binaries deleted
        # that checkout's edem, edem_accuracy and edem_bench, then failed in cmake. Its
        # output is a stamp; every run and study rule takes the stamp and runs the binary.
        r = snakemake("-n", "-c1", "--forceall")
        self.assertEqual(r.returncode, 0, r.stderr + r.stdout)
        block = r.stdout[r.stdout.index("rule build_solver:"):]
        block = block[: block.index("\n\n")]
        output = re.search(r"^\s+output: (.*)$", block, re.M)[1]
        self.assertEqual(output, "build/release/edem.built")
        for binary in ("solver/edem", "bench/edem_accuracy", "bench/edem_bench"):
            self.assertNotIn(binary, output)
        # And a real build leaves the binaries in place: the stamp is the built solver's
        # --version (edem.built removed first, so that the rule runs).
        edem = ROOT / "build" / "release" / "solver" / "edem"
        before = edem.stat().st_ino
        # Where the build is not up to date the link makes a new file anyway: then only
        # that it is there is checked.
        plan = subprocess.run(["ninja", "-C", str(ROOT / "build" / "release"), "-n", "edem",
                               "edem_accuracy", "edem_bench"], capture_output=True, text=True)
        up_to_date = "no work to do" in plan.stdout
        stamp = ROOT / "build" / "release" / "edem.built"
        kept = stamp.read_bytes() if stamp.exists() else None
        try:
            stamp.unlink(missing_ok=True)
            r = snakemake("-c1", "--", "build/release/edem.built")
            self.assertEqual(r.returncode, 0, r.stderr[-2000:])
            self.assertTrue(edem.exists())
            if up_to_date:
                self.assertEqual(edem.stat().st_ino, before, "the binary was deleted and remade")
            self.assertTrue(stamp.read_text().startswith("edem "))
        finally:
            if kept is not None and not stamp.exists():
                stamp.write_bytes(kept)

    def test_a_missing_outside_solver_is_named(self):
        r = snakemake("-n", "-c1", "--config", f"solver={self.tmp.name}/nothing")
        self.assertNotEqual(r.returncode, 0)
        self.assertIn(f"config solver={self.tmp.name}/nothing: no executable there",
                      r.stdout + r.stderr)


class Relocatable(unittest.TestCase):
    """A finished study moved elsewhere (cp -a) is still finished: no rule holds an
    absolute path (the scripts folder in every script rule's params made a copy of a
    finished checkout schedule 369 jobs, "Params have changed")."""

    def test_a_moved_copy_has_nothing_to_do(self):
        import tempfile
        with tempfile.TemporaryDirectory() as tmp:
            a, b = Path(tmp) / "a", Path(tmp) / "b"
            files = subprocess.run(["git", "ls-files", "-z"], cwd=ROOT, capture_output=True,
                                   check=True).stdout.decode().split("\0")
            for f in filter(None, files):
                if (ROOT / f).is_file():
                    (a / f).parent.mkdir(parents=True, exist_ok=True)
                    shutil.copy2(ROOT / f, a / f)
            (a / "bin").mkdir()
            shutil.copy2(ROOT / "build" / "release" / "solver" / "edem", a / "bin" / "edem")
            os.utime(a / "bin" / "edem", (1e9, 1e9))  # older than every source
            # A scene run, its script-rule figure and the scene table: run rules and
            # script rules with their params.
            targets = ["paper-figures/fig02_continuous_to_discrete.png"]
            config = ["--config", "solver=bin/edem"]

            def sm(where, *args):
                return subprocess.run(["snakemake", "-c2", *config, *args, "--", *targets],
                                      cwd=where, capture_output=True, text=True)
            r = sm(a)
            self.assertEqual(r.returncode, 0, r.stderr[-3000:])
            subprocess.run(["cp", "-a", str(a), str(b)], check=True)
            r = sm(b, "-n")
            self.assertEqual(r.returncode, 0, r.stderr[-3000:])
            self.assertIn("Nothing to be done", r.stdout + r.stderr,
                          (r.stdout + r.stderr)[-3000:])


class ClusterProfile(unittest.TestCase):
    def test_slurm_profile_dry_runs_with_every_run_rule_sized(self):
        r = snakemake("-n", "--forceall", "--profile", "profiles/slurm")
        self.assertEqual(r.returncode, 0, r.stderr + r.stdout)
        out = r.stdout + r.stderr
        # Each job of a run rule shows the resources sbatch will be asked for.
        for rule in ("run_scene", "run_sweep_point", "run_animation_scene", "throughput",
                     "build_solver"):
            block = out[out.index(f"rule {rule}:"):]
            block = block[: block.index("\n\n")]
            self.assertRegex(block, r"resources: .*mem_mb=\d+.*runtime=\d+", rule)


# The quick workflow's scene and sweep tables through profiles/slurm into a one-node SLURM
# cluster started on this machine (tests/cluster/slurm_one_node.sh: munged, slurmctld and
# slurmd on localhost), against the same tables from `snakemake -c2`. Needs root and
# Debian's slurm-wlm and munge (.ci/run installs them).
class SlurmCluster(unittest.TestCase):
    TIMING = re.compile(r"wall_time|per_second|seconds|max_rss|cpu_time|io_|mean_load|^s$|h:m:s")

    @classmethod
    def setUpClass(cls):
        import tempfile
        cls.tmp = tempfile.TemporaryDirectory()
        cls.state = Path(cls.tmp.name) / "slurm"
        started = subprocess.run([str(ROOT / "tests" / "cluster" / "slurm_one_node.sh"), "start",
                                  str(cls.state)], capture_output=True, text=True)
        if started.returncode != 0:
            raise RuntimeError("the one-node cluster did not start: " + started.stderr)
        cls.env = {**os.environ, "SLURM_CONF": started.stdout.strip()}
        config = yaml.safe_load(QUICK.read_text())
        cls.sweep = next(iter(config["sweeps"]))
        # The local run is the quick study's own (workflow.quick, this test's fixture):
        # the same targets of the same config, run with -c2 into config["results"].
        cls.dirs = {"slurm": f"results-slurm-{os.getpid()}", "local": config["results"]}
        targets = [f"{cls.dirs['slurm']}/scenes.csv", f"{cls.dirs['slurm']}/sweeps/{cls.sweep}.csv"]
        # The targets first: a profile's options are appended to the command line, so after
        # a `--` they would be read as targets.
        cls.outcome = {"slurm": subprocess.run(
            ["snakemake", *targets, "--profile", "profiles/slurm", "--configfile", str(QUICK),
             "--config", f"results={cls.dirs['slurm']}"],
            cwd=ROOT, capture_output=True, text=True, env=cls.env)}

    @classmethod
    def tearDownClass(cls):
        subprocess.run([str(ROOT / "tests" / "cluster" / "slurm_one_node.sh"), "stop",
                        str(cls.state)])
        shutil.rmtree(ROOT / cls.dirs["slurm"], ignore_errors=True)
        shutil.rmtree(ROOT / "results" / "logs" / "slurm", ignore_errors=True)
        cls.tmp.cleanup()

    def test_the_slurm_run_finishes(self):
        r = self.outcome["slurm"]
        self.assertEqual(r.returncode, 0, "slurm: " + (r.stderr + r.stdout)[-3000:])

    def test_the_jobs_ran_in_slurm(self):
        r = self.outcome["slurm"]
        self.assertIn("Submitted job", r.stdout + r.stderr)
        self.assertTrue((ROOT / self.dirs["local"] / "scenes.csv").is_file(),
                        "the quick study (workflow.quick) has not run")

    def test_the_tables_are_the_same(self):
        for name in ("scenes.csv", f"sweeps/{self.sweep}.csv"):
            a, b = (pd.read_csv(ROOT / d / name) for d in (self.dirs["local"], self.dirs["slurm"]))
            keep = [c for c in a.columns if not self.TIMING.search(c)]
            self.assertEqual(list(a.columns), list(b.columns), name)
            pd.testing.assert_frame_equal(a[keep], b[keep], check_exact=True, obj=name)


class QuickRun(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.config = yaml.safe_load(QUICK.read_text())
        cls.results = ROOT / cls.config["results"]
        shutil.rmtree(cls.results, ignore_errors=True)
        cls.outcome = snakemake("-c2", "--configfile", str(QUICK))

    def test_runs(self):
        self.assertEqual(self.outcome.returncode, 0, self.outcome.stderr[-3000:])

    def test_every_figure_is_made(self):
        figures = ROOT / self.config["figures"]
        names = ["fig02_continuous_to_discrete", "fig03_cases", "fig04_shapes", "fig05_medium",
                 "fig07_models", "fig08_model1", "fig09_model2", "fig10_irregular",
                 "fig11a_elements", "fig11b_velocity", "fig11c_pore_springs", "fig11d_force_chains",
                 "fig10_voronoi", "fig11_voronoi_elements",
                 "fig03_cases_3d", "fig04_3d", "fig10_slope_3d", "fig11b_velocity_3d"]
        names += [f"sweep_{s}" for s in self.config["sweeps"]]
        names += ["speed_accuracy", "throughput", "run_throughput", "column_collapse",
                  "column_collapse_3d",
                  "angle_of_repose", "lab_stress_strain", "lab_failure", "lab_calibration"]
        names += [f"rock_{m}" for m in self.config["rock"]["materials"]]
        names += [f"calibration_{m}" for m in self.config["calibration"]["run"]]
        for name in names:
            for ext in ("png", "pdf"):
                path = figures / f"{name}.{ext}"
                self.assertTrue(path.is_file() and path.stat().st_size > 1000, path)

    def test_each_figures_table_says_what_it_plots(self):
        # Past the files' existence (test_every_figure_is_made): the quantity each study
        # figure plots, in its table, as the physics or the config says it must be.
        studies = self.results / "studies"
        # A sweep figure: a row for each value and replicate, each metric it plots finite.
        for name, sweep in self.config["sweeps"].items():
            table = pd.read_csv(self.results / "sweeps" / f"{name}.csv")
            (key, values), = sweep["parameters"].items()
            self.assertEqual(len(table), len(values) * sweep.get("replicates", 1), name)
            self.assertEqual(sorted(set(table[key])), sorted(float(v) for v in values), name)
            for metric in sweep["metrics"]:
                self.assertTrue(np.isfinite(table[metric]).all(), (name, metric))
        # speed_accuracy: each problem's error falls from its largest step to its smallest
        # (but where it is round-off at every step: an exact invariant such as momentum).
        accuracy = pd.read_csv(studies / "accuracy.csv")
        for (problem, scheme), part in accuracy[accuracy["status"] == "ok"].groupby(
                ["problem", "scheme"]):
            part = part.sort_values("dt_fraction")
            if len(part) > 1 and part["error"].max() > 1e-12:
                self.assertLess(part["error"].iloc[0], part["error"].iloc[-1], (problem, scheme))
        # column_collapse: a taller column runs out further (the runout grows with a).
        for study in ("column_collapse", "column_collapse_3d"):
            table = pd.read_csv(studies / f"{study}.csv")
            for mu_r, part in table.groupby("mu_r"):
                by_a = part.groupby("a")["runout_normalised"].mean().sort_index()
                if len(by_a) > 1:
                    self.assertTrue(by_a.is_monotonic_increasing, (study, mu_r, by_a.to_dict()))
        # angle_of_repose: rolling resistance makes the heap steeper and taller.
        repose = pd.read_csv(studies / "repose.csv")
        repose = repose.groupby("mu_r")[["angle_deg", "summit_height"]].mean()
        lo, hi = repose.index.min(), repose.index.max()
        self.assertGreater(repose.loc[hi, "angle_deg"], repose.loc[lo, "angle_deg"] + 2, repose)
        self.assertGreater(repose.loc[hi, "summit_height"], repose.loc[lo, "summit_height"], repose)

    def test_every_table_has_its_columns(self):
        scenes = pd.read_csv(self.results / "scenes.csv")
        self.assertEqual(list(scenes["scene"]), self.config["scenes"])
        for col in ("elements", "steps", "wall_time_s", "max_energy_error", "bodies", "broken_inside",
                    "max_runout"):
            self.assertIn(col, scenes.columns)
        self.assertTrue((scenes["max_energy_error"] < 0.01).all(), scenes[["scene", "max_energy_error"]])
        for sweep, spec in self.config["sweeps"].items():
            table = pd.read_csv(self.results / "sweeps" / f"{sweep}.csv")
            for col in [*spec["parameters"], *spec["metrics"], "wall_time_s"]:
                self.assertIn(col, table.columns)
            # Every replicate of every point is kept, numbered 1..N, each one perturbed.
            replicates = spec.get("replicates", 1)
            self.assertEqual(len(table), 2 * replicates)
            if replicates > 1:
                self.assertEqual(sorted(table["replicate"].unique()), list(range(1, replicates + 1)))
                for param in spec["parameters"]:
                    self.assertEqual(table.groupby(param).size().tolist(), [replicates] * 2)
                point = self.results / "sweeps" / sweep
                resolved = next(point.rglob("perturb.seed=1/scene.resolved.yaml")).read_text()
                self.assertIn("seed: 1", resolved)
                self.assertIn(f"amplitude: {self.config['ensemble']['amplitude']:g}", resolved)
        # Each scene's ensemble: one row a replicate, and its spread in scenes.csv.
        ensembles = pd.read_csv(self.results / "scene_ensembles.csv")
        ensemble = self.config["ensemble"]
        size = {scene: ensemble.get("scenes", {}).get(scene, ensemble["replicates"])
                for scene in self.config["scenes"]}
        self.assertEqual(ensembles.groupby("scene").size().to_dict(), size)
        for col in ("ensemble_size", "ensemble_runs", "broken_inside_mean", "broken_inside_std",
                    "max_runout_mean", "max_runout_std", "breaks_std"):
            self.assertIn(col, scenes.columns)
        self.assertTrue((scenes["ensemble_size"] == scenes["scene"].map(size)).all())
        # The jitter changes a chaotic run: Fig. 10's replicates are not all the same.
        fig10 = ensembles[ensembles["scene"] == "fig10_irregular"]
        self.assertGreater(fig10["max_runout"].nunique(), 1)
        for scene in self.config["scenes"]:
            run = self.results / scene
            three_d = json.loads((run / "summary.json").read_text())["dimension"] == 3
            self.assertEqual(pd.read_csv(run / "frames.csv").columns.tolist(),
                             ["time", "id", "x", "y", "z", "qw", "qx", "qy", "qz", "vx", "vy",
                              "vz", "omega_x", "omega_y", "omega_z", "body"] if three_d else
                             ["time", "id", "x", "y", "rotation", "vx", "vy", "omega", "body"])
            self.assertEqual(three_d, scene.endswith("_3d"))
            self.assertEqual(pd.read_csv(run / "metrics.csv").columns[:3].tolist(),
                             ["time", "bodies", "broken_inside_tension"])
            self.assertTrue((self.results / "benchmarks" / "run_scene" / f"{scene}.tsv").is_file())

    def test_laboratory_tables(self):
        studies = self.results / "studies"
        lab = pd.read_csv(studies / "laboratory.csv")
        tests = set(self.config["laboratory"]["tests"])
        self.assertEqual(set(lab["test"]), tests)
        for col in ("E", "nu", "peak", "peak_strain", "residual", "cracks", "plane_angle",
                    "inertial_number", "tensile_strength", "wall_seconds"):
            self.assertIn(col, lab.columns)
        # The lattice against its closed form, within 1 %, at every stiffness ratio.
        lat = lab[lab["test"] == "lab_lattice"]
        self.assertTrue(((lat["E"] / lat["E_exact"] - 1).abs() < 0.01).all(), lat)
        self.assertTrue(((lat["nu"] - lat["nu_exact"]).abs() < 0.01).all(), lat)
        # Quasi-static: each test's own loading has an inertial number below 1e-3 (the rate
        # study goes faster on purpose).
        own = lab[lab["variant"].str.fullmatch(r"seed=[0-9]+")]
        self.assertTrue((own["inertial_number"].dropna() < 1e-3).all())
        props = pd.read_csv(studies / "laboratory_properties.csv")
        self.assertIn("peak_mean", props.columns)
        rate = pd.read_csv(studies / "laboratory_rate.csv")
        self.assertEqual(len(rate), len(self.config["laboratory"]["rate"]["velocities"]))
        for col in ("v", "peak", "change_from_half", "error_vs_slowest", "wall_seconds",
                    "converged"):
            self.assertIn(col, rate.columns)

    def test_the_rock_and_its_calibration(self):
        studies = self.results / "studies"
        for m in self.config["rock"]["materials"]:
            runs = pd.read_csv(studies / f"rock_{m}.csv")
            material = yaml.safe_load((ROOT / "configs" / "rock" / f"{m}.yaml").read_text())
            tests = set(material.get("tests", ["ucs", "brazilian", "biaxial", "tension"]))
            tests &= set(self.config["rock"].get("tests", tests))
            self.assertEqual(set(runs["test"]), tests)
            for col in ("E", "nu", "peak", "sigma_ci", "sigma_cd", "dilation_angle",
                        "tensile_strength", "split", "split_at_centre", "porosity",
                        "locked_in_stress"):
                self.assertIn(col, runs.columns)
            target = pd.read_csv(studies / f"rock_{m}_target.csv").set_index("property")
            props = ["E", "nu", "ucs", "tensile_strength", "ucs_over_tensile", "sigma_ci_ratio"]
            if "biaxial" in tests:
                props += ["phi", "m_i"]
            for prop in props:
                self.assertTrue(np.isfinite(target.loc[prop, "achieved"]), prop)
        # The recovery test: the search finds the known parameters within its tolerance.
        report = pd.read_csv(self.results / "calibration" / "recovery" / "report.csv")
        params = report[report["property"].str.startswith("parameter")]
        self.assertGreater(len(params), 0)
        self.assertTrue(params["within"].astype(bool).all(), params)
        matched = report[report["matched"].astype(str) == "True"]
        self.assertTrue(matched["within"].astype(bool).all(), matched)

    def test_studies_have_their_tables(self):
        studies = self.results / "studies"
        largest = pd.read_csv(studies / "largest_dt.csv")
        self.assertEqual(set(largest["problem"]), {"impact_restitution", "impact_contact_time",
                                                   "free_column_momentum", "lattice_energy",
                                                   "rolling_acceleration"})
        # Both dashpot schemes, and the second-order front where it is meant to be.
        self.assertEqual(set(largest["scheme"]), {"half_step", "second_order"})
        by = largest.set_index(["problem", "scheme"])
        self.assertGreater(by.loc[("impact_restitution", "second_order"), "observed_order"], 1.7)
        self.assertGreaterEqual(by.loc[("impact_restitution", "second_order"), "largest_dt_fraction"],
                                5 * by.loc[("impact_restitution", "half_step"), "largest_dt_fraction"])
        # The replicated sweep's effects against its spread, one row a metric.
        effects = pd.read_csv(studies / "sweep_effects.csv")
        replicated = [name for name, spec in self.config["sweeps"].items()
                      if spec.get("replicates", 1) > 1]
        self.assertEqual(set(effects["sweep"]), set(replicated))
        for col in ("metric", "effect", "mean_sd", "z", "exceeds_spread"):
            self.assertIn(col, effects.columns)
        throughput = pd.read_csv(studies / "throughput.csv")
        for col in ("elements", "threads", "element_steps_per_s", "bytes_per_element",
                    "speedup_2_threads"):
            self.assertIn(col, throughput.columns)
        self.assertTrue((throughput["element_steps_per_s"] > 0).all())
        self.assertEqual(set(throughput["dimension"]), {"2-D", "3-D"})  # issue 32
        # Whole runs against their steps (issue 33): every size in both dimensions, the
        # solver's own timing within the process's (the run's wall time, measured inside
        # the solver, below the process's, measured outside it: a run that counted its
        # set-up, or a timer in other units, fails), and its outputs on disk. (Its ratio
        # whole_over_steps is >= 1 by construction, the steps being timed inside the run.)
        whole = pd.read_csv(studies / "run_throughput.csv")
        spec = self.config["run_throughput"]
        self.assertEqual(sorted(whole[whole["dimension"] == "2-D"]["elements"]),
                         sorted(round(n ** 0.5) ** 2 for n in spec["sizes_2d"]))
        self.assertEqual(len(whole[whole["dimension"] == "3-D"]), len(spec["sizes_3d"]))
        self.assertTrue((whole["run_s"] < whole["process_s"]).all(), whole)
        self.assertTrue((whole["frames_h5_bytes_per_element_frame"] > 0).all())
        self.assertTrue((whole["vtk_bytes_per_element_frame"] > 0).all())
        # The column collapse: one row a column, the runout and height normalised by L0,
        # the deposit at rest by the end, and a fit for each quantity and regime.
        collapse = pd.read_csv(studies / "column_collapse.csv")
        spec = self.config["column_collapse"]
        self.assertEqual(sorted(collapse["a"]),
                         sorted(spec["aspect_ratios"] * len(spec["mu_r"])))
        self.assertEqual(set(collapse["mu_r"]), set(spec["mu_r"]))
        self.assertTrue((collapse["L0"].round(3) == spec["width"]).all())
        self.assertTrue((collapse["runout_normalised"] > 0).all(), collapse)
        self.assertTrue(collapse["at_rest"].all(), collapse)
        for _, runs in collapse.groupby("mu_r"):
            # A taller column runs out farther.
            self.assertTrue(runs.sort_values("a")["runout_normalised"].is_monotonic_increasing)
        # Rolling resistance shortens the runout of the taller column.
        tall = collapse[collapse.a == max(spec["aspect_ratios"])].set_index("mu_r")
        self.assertLess(tall.runout_normalised.loc[max(spec["mu_r"])],
                        tall.runout_normalised.loc[min(spec["mu_r"])])
        fits = pd.read_csv(studies / "column_collapse_fits.csv")
        self.assertEqual(set(fits["quantity"]),
                         {"runout_normalised", "runout_q90_normalised", "height_normalised"})
        anchors = pd.read_csv(studies / "column_collapse_anchors.csv")
        for col in ("runout_max_deviation", "height_max_deviation", "large_a_runout_exponent",
                    "meets_goal"):
            self.assertIn(col, anchors.columns)
        slot = pd.read_csv(studies / "column_collapse_3d.csv")
        self.assertTrue((slot["runout_normalised"] > 0).all(), slot)
        repose = pd.read_csv(studies / "repose.csv")
        self.assertEqual(set(repose["mu_r"]), set(self.config["repose"]["mu_r"]))
        self.assertTrue(((repose["angle_deg"] > 0) & (repose["angle_deg"] < 45)).all(), repose)

    def test_the_peers_ran_the_same_scenes(self):
        # edem beside LAMMPS and YADE (CI installs both and sets EDEM_REQUIRE_PEERS=1: a
        # peer skipped there fails). Each row: the same elements in both codes, the lattice's
        # pairs and bonds by their closed forms (the 2-D hexagonal lattice of s rows of s
        # touching disks has (s - 1)(3 s - 1) touching pairs, the simple cubic one of s^3
        # spheres 3 s^2 (s - 1)), finite rates and the ratio of the medians.
        studies = self.results / "studies"
        require = os.environ.get("EDEM_REQUIRE_PEERS") == "1"

        def touching(n, dimension):
            s = round(n ** (1 / dimension))
            self.assertEqual(s ** dimension, n)
            return (s - 1) * (3 * s - 1) if dimension == 2 else 3 * s * s * (s - 1)

        for table, peer, program, dimension in (("lammps", "lammps", "lmp", 2),
                                                ("lammps_3d", "lammps", "lmp", 3),
                                                ("yade", "yade", "yade", 2),
                                                ("yade_3d", "yade", "yade", 3)):
            rows = pd.read_csv(studies / f"{table}.csv")
            if shutil.which(program) is None and not require:
                self.assertTrue(rows["status"].str.startswith("skipped").all(), rows)
                continue
            self.assertTrue((rows["status"] == "ok").all(), (table, rows["status"].tolist()))
            for _, r in rows.iterrows():
                pairs = touching(int(r["elements"]), dimension)
                if peer == "lammps":
                    self.assertEqual(r["neighbor_pairs"], pairs, table)
                    mine = ["edem_1_thread", "edem_2_thread"]
                else:
                    self.assertEqual(r["yade_bonds"], pairs, table)
                    self.assertEqual(r["edem_pore_springs"], pairs, table)
                    mine = ["edem"]
                base = r[f"{peer}_element_steps_per_s"]
                self.assertTrue(np.isfinite(base) and base > 0, table)
                for label in mine:
                    rate = r[f"{label}_element_steps_per_s"]
                    self.assertTrue(np.isfinite(rate) and rate > 0, (table, label))
                    self.assertAlmostEqual(r[label.replace("edem", "ratio", 1)], rate / base,
                                           places=9)

    def test_every_scene_has_an_animation(self):
        for scene in self.config["scenes"]:
            gif = ROOT / self.config["figures"] / "animations" / f"{scene}.gif"
            self.assertTrue(gif.is_file(), gif)
            self.assertEqual(gif.read_bytes()[:6], b"GIF89a", gif)
            # Every frame of the run (up to animation.frames + 1, spread), each a picture.
            from edem.run import Run
            from PIL import Image
            run = Run(self.results / "animations" / scene)
            with Image.open(gif) as film:
                self.assertEqual(film.n_frames,
                                 min(len(run.times()), self.config["animation"]["frames"] + 1), gif)
                self.assertGreater(film.size[0] * film.size[1], 100 * 100, gif)

    def test_report_captions_every_figure(self):
        report = self.results / "report.html"
        # Snakemake's own --report, with its CDN downloads stubbed (no network here).
        r = subprocess.run([sys.executable, str(ROOT / "tests/workflow/offline_report.py"),
                            "--configfile", str(QUICK), "--report", str(report)],
                           cwd=ROOT, capture_output=True, text=True)
        self.assertEqual(r.returncode, 0, r.stderr[-3000:])
        html = report.read_text()
        for name in ["fig03_cases.png", "fig10_irregular.png", "speed_accuracy.png",
                     "throughput.png", f"sweep_{next(iter(self.config['sweeps']))}.png",
                     "fig02_continuous_to_discrete.png", "fig10_irregular.gif",
                     "fig11d_force_chains.png"]:
            self.assertIn(name, html)
        # One caption per figure: 18 paper figures (the force chains, the random medium's
        # two and the four 3-D ones too), the sweeps, 6 studies (speed and accuracy,
        # throughput, whole runs, the column collapse in 2-D and 3-D, the angle of repose), the 3
        # laboratory figures (stress-strain, failure, calibration), the animations.
        for name in ["lab_stress_strain.png", "lab_failure.png", "lab_calibration.png"]:
            self.assertIn(name, html)
        # And one a calibrated rock (rock_NAME.png).
        self.assertEqual(html.count('"caption": "<p>'),
                         18 + len(self.config["sweeps"]) + 6 + 3 + len(self.config["scenes"])
                         + len(self.config["rock"]["materials"]))
        self.assertIn("workflow-quick.yaml", html)

    def test_second_run_does_nothing(self):
        r = snakemake("-n", "-c2", "--configfile", str(QUICK))
        self.assertEqual(r.returncode, 0)
        self.assertIn("Nothing to be done", r.stdout + r.stderr)


# Two studies give the same bytes: the quick study again, into another folder, against the
# one QuickRun made (ctest runs this after it). Every run's outputs, every table and every
# figure, apart from what follows the machine's speed: summary.json's timing block, the
# wall-time columns, the timing tables (throughput, the peers) and their figures.
class SameBytes(unittest.TestCase):
    TIMING_FILES = re.compile(r"(throughput|speed_accuracy|lammps|yade|slot_cost|stiffness_scaling)")
    TIMING_COLUMNS = re.compile(r"wall_time|wall_seconds|per_second")
    SKIP_DIRS = {"logs", "benchmarks"}
    SKIP_FILES = {"report.html"}  # QuickRun's report test writes it; the study does not
    # The second study leaves out the calibration's search (a third of the quick study's
    # time, on both cores): its evaluations are rock runs, whose bytes the rock study's
    # runs compare here, and the search is the first study's, checked by QuickRun.
    NOT_AGAIN = re.compile(r"^(calibration/|logs/calibrat|.*calibration_[a-z_]+\.(png|pdf)$)")

    @classmethod
    def setUpClass(cls):
        config = yaml.safe_load(QUICK.read_text())
        cls.first = ROOT / config["results"]
        cls.second = ROOT / f"{config['results']}-again-{os.getpid()}"
        figures = Path(config["figures"])
        shutil.rmtree(cls.second, ignore_errors=True)
        cls.outcome = snakemake("-c2", "--configfile", str(QUICK), "--config",
                                f"results={cls.second.name}",
                                f"figures={cls.second.name}/{figures.relative_to(config['results'])}",
                                "calibration={run: []}")

    @classmethod
    def tearDownClass(cls):
        shutil.rmtree(cls.second, ignore_errors=True)

    def files(self, root):
        out = {}
        for p in root.rglob("*"):
            rel = p.relative_to(root)
            if (p.is_file() and not (set(rel.parts) & self.SKIP_DIRS)
                    and ".snakemake" not in rel.parts and p.name not in self.SKIP_FILES):
                out[str(rel)] = p
        return out

    def test_the_second_study_runs(self):
        self.assertEqual(self.outcome.returncode, 0, self.outcome.stderr[-3000:])

    def test_every_output_table_and_figure_is_the_same(self):
        self.assertTrue(self.first.is_dir(), "run QuickRun first (ctest does)")
        a, b = self.files(self.first), self.files(self.second)
        a = {rel: p for rel, p in a.items() if not self.NOT_AGAIN.search(rel)}
        self.assertEqual(sorted(a), sorted(b))
        compared = 0
        for rel, path in sorted(a.items()):
            if self.TIMING_FILES.search(rel):
                continue
            other = b[rel]
            # A run's provenance names its own folder (the scene it was rebuilt into, its
            # resolved scene's source): the second study's, in its place.
            same_place = lambda t: t.replace(self.second.name, self.first.name)
            if path.name == "summary.json":
                cut = lambda t: t.split('"timing"')[0]
                self.assertEqual(cut(path.read_text()), cut(same_place(other.read_text())), rel)
            elif path.suffix in (".yaml", ".yml"):
                self.assertEqual(path.read_text(), same_place(other.read_text()), rel)
            elif path.suffix == ".csv" and self.TIMING_COLUMNS.search(path.read_text().split("\n", 1)[0]):
                x, y = pd.read_csv(path), pd.read_csv(other)
                keep = [c for c in x.columns if not self.TIMING_COLUMNS.search(c)]
                pd.testing.assert_frame_equal(x[keep], y[keep], check_exact=True, obj=rel)
            else:
                self.assertEqual(path.read_bytes(), other.read_bytes(), f"{rel} differs")
            compared += 1
        self.assertGreater(compared, 500)


if __name__ == "__main__":
    unittest.main(verbosity=2)
