"""Whole runs with their outputs against their steps alone: a settling lattice (2-D
hexagonal, 3-D simple cubic, touching r = 0.1 m elements on a floor, the benchmark's
materials) of each size, `steps` steps with a frame every `frame_every` steps (the
frames in frames.h5, the ParaView files on: elements, pore-springs and every pair force;
as a large run writes them), run by `edem run` on one thread. summary.json's timing splits
the run loop into its steps and its outputs; the set-up is the process's wall time before
and after the loop. One table row per run."""

import json
import subprocess
import tempfile
import time
from pathlib import Path

import pandas as pd

solver = str(Path(snakemake.config["solver"]).resolve())
p = snakemake.params
log = open(snakemake.log[0], "w")
dt = 1.0e-4
HEAD = """time: {{dt: {dt}, end: {end}}}
output: {{series_interval: {frame}, frame_interval: {frame}, vtk: true, tables: hdf5}}
gravity: {{magnitude: 9.81}}
materials:
  rock: {{rho: 2500, k_en: 6.0e7, k_es: 1.5e7, eta_en: 3.0e3, eta_es: 7.0e2, mu: 1.0}}
"""
rows = []
for dimension, sizes in ((2, p.sizes_2d), (3, p.sizes_3d)):
    for n in sizes:
        side = round(n ** (1 / dimension))
        scene = HEAD.format(dt=dt, end=p.steps * dt, frame=p.frame_every * dt)
        if dimension == 2:
            scene += (f"generators:\n  - lattice: {{origin: [0.1, 0.1], nx: {side}, ny: {side}, "
                      "r: 0.1, pattern: hexagonal, material: rock}\n"
                      "planar_walls:\n  - {type: plane, point: [0, 0], normal: [0, 1], material: rock}\n")
        else:
            scene = "dimension: 3\n" + scene + (
                f"generators:\n  - lattice: {{origin: [0.1, 0.1, 0.1], nx: {side}, ny: {side}, "
                f"nz: {side}, r: 0.1, pattern: simple_cubic, material: rock}}\n"
                "planar_walls:\n  - {type: plane, point: [0, 0, 0], normal: [0, 0, 1], material: rock}\n")
        with tempfile.TemporaryDirectory() as work:
            path = Path(work) / "lattice.yaml"
            path.write_text(scene)
            out = Path(work) / "run"
            start = time.perf_counter()
            r = subprocess.run([solver, "run", str(path), "--out", str(out), "--threads", "1", "-q"],
                               capture_output=True, text=True)
            process = time.perf_counter() - start
            print(f"{dimension}-D side {side}: exit {r.returncode} in {process:.1f} s {r.stderr}",
                  file=log, flush=True)
            if r.returncode != 0:
                raise RuntimeError(f"run_throughput: {dimension}-D side {side} failed: {r.stderr}")
            summary = json.loads((out / "summary.json").read_text())
            timing = summary["timing"]
            elements = side ** dimension
            frames = p.steps // p.frame_every + 1
            disk = {name: sum(f.stat().st_size for f in (out / name).rglob("*") if f.is_file())
                    if (out / name).is_dir() else (out / name).stat().st_size
                    for name in ("frames.h5", "vtk")}
        element_steps = elements * p.steps
        rows.append({
            "dimension": f"{dimension}-D", "elements": elements, "steps": p.steps,
            "frames": frames, "process_s": process, "setup_s": process - timing["wall_time_s"],
            "run_s": timing["wall_time_s"], "step_s": timing["step_time_s"],
            "output_s": timing["output_time_s"],
            "whole_over_steps": timing["wall_time_s"] / timing["step_time_s"],
            "element_steps_per_s_steps": element_steps / timing["step_time_s"],
            "element_steps_per_s_run": element_steps / timing["wall_time_s"],
            "setup_us_per_element": 1e6 * (process - timing["wall_time_s"]) / elements,
            "frames_h5_bytes_per_element_frame": disk["frames.h5"] / (elements * frames),
            "vtk_bytes_per_element_frame": disk["vtk"] / (elements * frames),
        })
        print(rows[-1], file=log, flush=True)
pd.DataFrame(rows).to_csv(snakemake.output[0], index=False)
