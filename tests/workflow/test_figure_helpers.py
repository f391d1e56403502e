"""The figure and sweep helpers against what a reader of the figures relies on (run by
ctest with Debian's /usr/bin/python3): a panel that cuts off an element is an error,
touching CDEs get different colours, frame times keep their digits, sweep axes carry
units, a value has one spelling, the figures' README table has no gap, and the
machine-dependent figures stay out of git."""

import subprocess
import unittest
from pathlib import Path

import numpy as np
import pandas as pd
import matplotlib.pyplot as plt

from edem import outputs
from edem import plot as edem_plot

ROOT = Path(__file__).resolve().parents[2]


def smk_functions(*names):
    """Functions of workflow/rules/common.smk that need no workflow, by name."""
    src = (ROOT / "workflow/rules/common.smk").read_text()
    ns = {"outputs": outputs}  # the solver's output tables, as common.smk imports them
    start = src.index("METRIC_UNITS = {")
    exec(src[start:src.index("def sweep_metric_names")], ns)
    for name in names:
        i = src.index(f"def {name}(")
        j = src.find("\ndef ", i + 5)
        k = src.find("\nENSEMBLE", i)
        end = min(x for x in (j, k) if x > 0)
        exec(src[i:end], ns)
    return ns


class Figures(unittest.TestCase):
    def test_a_panel_that_cuts_off_an_element_is_an_error(self):
        fig, ax = plt.subplots()
        ax._edem_bbox = (0.0, 10.0, 0.0, 1.0)
        ax.set_xlim(0, 5)
        ax.set_ylim(0, 1)
        with self.assertRaises(ValueError):
            edem_plot.check_framing(fig)
        ax.set_xlim(-1, 11)
        edem_plot.check_framing(fig)  # everything in view
        plt.close(fig)

    def test_a_scale_bar_is_a_round_length_near_a_fifth_of_the_panel(self):
        for width, expected in ((37.0, 5.0), (10.0, 2.0), (0.9, 0.1), (4.0e-2, 5e-3)):
            fig, ax = plt.subplots()
            ax.set_xlim(0, width)
            ax.set_ylim(0, width / 2)
            self.assertAlmostEqual(edem_plot.scale_bar(ax), expected, places=12)
            label = [tx.get_text() for tx in ax.texts]
            self.assertEqual(label, [f"{expected:g} m"])
            plt.close(fig)

    def test_a_perspective_scale_bar_is_to_scale_where_it_lies(self):
        # The bar's two ends are the camera's images of two points `length` apart on the
        # frame's front lower edge: a bar drawn at another depth or length fails.
        lo, hi = np.array([0.0, 0.0, 0.0]), np.array([12.0, 3.0, 4.0])
        cam = edem_plot.camera((lo, hi))
        fig, ax = plt.subplots()
        ax.set_xlim(-1, 1)
        ax.set_ylim(-1, 1)
        ax._edem_camera = (cam, lo, hi)
        self.assertEqual(edem_plot.perspective_scale_bar(ax), 2.0)
        (line,) = ax.lines
        start = np.array([0.6, 0.0, 0.0])
        want, _, _ = edem_plot.project_perspective(cam, np.array([start, start + [2.0, 0, 0]]),
                                                   np.zeros(2))
        np.testing.assert_allclose(np.column_stack(line.get_data()), want, rtol=1e-12)
        self.assertEqual([tx.get_text() for tx in ax.texts], ["2 m (front edge)"])
        plt.close(fig)

    def test_touching_cdes_get_different_colours(self):
        # A row of 40 touching elements, each CDE two of them: 20 CDEs in a chain.
        n = 40
        state = pd.DataFrame({"x": np.arange(n) * 1.0, "y": 0.0, "r": 0.5, "wall": 0,
                              "cde": np.arange(n) // 2})
        colour = edem_plot.distinct_colours(state, "cde")
        for k in range(19):
            self.assertNotEqual(colour[k], colour[k + 1], k)
        self.assertGreater(len(set(colour.values())), 5)  # the palette, not two colours

    def test_spheres_a_column_apart_are_no_neighbours(self):
        # 3-D: 30 CDEs, one sphere each, stacked in a column 2 diameters apart, all at the
        # same drawing place (a plan view). Seen in the drawing's plane every pair would
        # touch, and 30 labels on a 20-colour palette must repeat between "neighbours";
        # by their model places none touch, and a chain along the column does.
        n = 30
        column = pd.DataFrame({"x": 0.0, "y": 0.0, "x3": 0.0, "y3": 0.0,
                               "z3": np.arange(n) * 2.0, "r": 0.5, "wall": 0, "cde": np.arange(n)})
        colour = edem_plot.distinct_colours(column, "cde")
        # No label has a neighbour: each keeps its own place in the palette.
        palette = len(edem_plot.CDE_COLOURS)
        self.assertEqual(colour, {k: (7 * k) % palette for k in range(n)})
        chain = column.assign(z3=np.arange(n) * 1.0)  # now each touches the next
        colour = edem_plot.distinct_colours(chain, "cde")
        for k in range(n - 1):
            self.assertNotEqual(colour[k], colour[k + 1], k)

    def test_frame_times_keep_their_digits(self):
        self.assertEqual(edem_plot.time_label(0.005, [0.0, 0.005]), "t = 0.005 s")
        self.assertEqual(edem_plot.time_label(0.5, [0.0, 0.25, 0.5]), "t = 0.50 s")
        self.assertEqual(edem_plot.time_label(0.0025, [0.0, 0.0025]), "t = 0.0025 s")

    def test_the_figures_table_has_no_gap(self):
        lines = (ROOT / "paper-figures/README.md").read_text().splitlines()
        rows = [k for k, line in enumerate(lines) if line.startswith("|")]
        self.assertEqual(rows, list(range(rows[0], rows[0] + len(rows))))

    def test_machine_dependent_figures_stay_out_of_git(self):
        for name in ("speed_accuracy", "throughput", "sweep_table4_stiffness_scaling",
                     "sweep_table3_stiffness_scaling"):
            r = subprocess.run(["git", "check-ignore", "-q", f"paper-figures/{name}.png"], cwd=ROOT)
            self.assertEqual(r.returncode, 0, name)
            self.assertTrue((ROOT / f"paper-figures/examples/{name}.png").is_file(), name)


class SweepHelpers(unittest.TestCase):
    def test_axes_carry_units(self):
        ns = smk_functions("axis_label")
        self.assertEqual(ns["axis_label"]("max_runout"), "max_runout (m)")
        self.assertEqual(ns["axis_label"]("pore_spring_sets.inside.cohesion"),
                         "pore_spring_sets.inside.cohesion (N)")
        self.assertEqual(ns["axis_label"]("broken_weak"), "broken_weak (count)")

    def test_a_value_has_one_spelling(self):
        f = smk_functions("format_value")["format_value"]
        self.assertEqual({f(1.0e3), f(1000), f("1.0e3"), f("1.0e+3")}, {"1000"})
        self.assertEqual(f(7.071068e-05), "7.071068e-05")  # every digit kept
        self.assertEqual(f(True), "true")
        self.assertEqual(f("auto"), "auto")


class SweepPlot(unittest.TestCase):
    """plot_sweep.py on a made-up sweep, its figure caught before it is saved."""

    def plot(self, table, **params):
        import tempfile
        import types
        captured = {}
        saved = edem_plot.save
        edem_plot.save = lambda fig, outputs: captured.setdefault("fig", fig)
        try:
            with tempfile.TemporaryDirectory() as d:
                csv = Path(d) / "sweep.csv"
                table.to_csv(csv, index=False)
                defaults = dict(scripts=str(ROOT / "workflow/scripts"), linked=[], labels={},
                                log_x=False, replicates=1, scene="scene", x_scale=None,
                                scene_overrides=[])
                defaults.update(params)
                snakemake = types.SimpleNamespace(
                    input=[str(csv)], output=[], wildcards=types.SimpleNamespace(sweep="s"),
                    params=types.SimpleNamespace(**defaults))
                code = (ROOT / "workflow/scripts/plot_sweep.py").read_text()
                exec(compile(code, "plot_sweep.py", "exec"), {"snakemake": snakemake})
        finally:
            edem_plot.save = saved
        return captured["fig"]

    def test_log_scale_units_empty_points_and_whole_ticks(self):
        table = pd.DataFrame({"a.cohesion": [1e5, 2e5, 4e5], "breaks": [3, 1, 0],
                              "first_inside_break_time": [1.2, 1.5, np.nan],
                              "status": ["ok", "ok", "ok"]})
        fig = self.plot(table, parameters=["a.cohesion"], x="a.cohesion",
                        metrics=["breaks", "first_inside_break_time"], log_x=True,
                        labels={"a.cohesion": "a.cohesion (N)", "breaks": "breaks (count)"})
        counts, times = fig.axes[0], fig.axes[1]
        self.assertEqual(counts.get_xscale(), "log")  # a 4x range, drawn log as asked
        self.assertEqual(counts.get_xlabel(), "a.cohesion (N)")
        ticks = counts.get_yticks()
        self.assertTrue(np.allclose(ticks, np.round(ticks)), ticks)
        labels = [t.get_text() for t in times.get_legend().get_texts()]
        self.assertIn("no value (1 runs)", labels)

    def test_cost_axis_points_say_which_they_are_and_stops_go_below(self):
        table = pd.DataFrame({"k": [8.0, 4.0, 2.0, 1.0], "dt": [1.0, 1.4, 2.0, 2.8],
                              "wall_time_s": [4.0, 3.0, 2.0, np.nan],
                              "runout": [1.0, 1.1, 1.2, np.nan],
                              "status": ["ok", "ok", "ok", "unstable"]})
        fig = self.plot(table, parameters=["k", "dt"], linked=["k", "dt"], x="wall_time_s",
                        metrics=["runout"])
        notes = [a.get_text() for a in fig.axes[0].texts]
        self.assertEqual(sorted(notes), ["1", "1/2", "1/4"])
        self.assertIn("Stopped as unstable (1 of 4 runs", " ".join(t.get_text() for t in fig.texts))
        self.assertNotIn("unstable", fig._suptitle.get_text())


if __name__ == "__main__":
    unittest.main(verbosity=2)
