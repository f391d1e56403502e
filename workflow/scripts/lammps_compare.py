"""edem beside LAMMPS (pair gran/hooke/history; fix enforce2d in 2-D) on the identical
settling lattice (2-D disks or 3-D spheres: the rule's `dimension` and `benchmark`), run
back to back on this machine: element-steps per second of each and their ratio, on 1 and
2 edem threads. Each size is run in `rounds` interleaved rounds (LAMMPS,
edem 1 thread, edem 2 threads) and the medians are compared, since a shared machine's
speed drifts from second to second. Skipped, with a message, where `lmp` is absent."""

import json
import os
import re
import shutil
import statistics
import subprocess
import tempfile
from pathlib import Path

import pandas as pd

deck = Path(snakemake.input.deck).resolve()
bench = Path(snakemake.params.bench_tool).resolve()
rows = []
lmp = shutil.which("lmp")
log = open(snakemake.log[0], "w")
dimension = snakemake.params.dimension
benchmark = snakemake.params.benchmark
for n in snakemake.params.sizes:
    side = round(n ** (1 / dimension))
    row = {"elements": side ** dimension, "steps": 200}
    # Lattice cells: the 2-D hexagonal cell holds two disks a row pair; the cubic one, one.
    cells = ["nx", str(side), "ny", str(side // 2)] if dimension == 2 else \
        ["nx", str(side), "ny", str(side), "nz", str(side)]
    variables = [a for k in range(0, len(cells), 2) for a in ("-var", cells[k], cells[k + 1])]
    if lmp is None:
        row["status"] = "skipped: lmp not found (Debian package lammps)"
        print(row["status"], file=log)
        rows.append(row)
        continue
    # Serial LAMMPS: one MPI task, one OpenMP thread (Snakemake sets OMP_NUM_THREADS).
    env = dict(os.environ, OMP_NUM_THREADS="1")
    rates = {"lammps": [], 1: [], 2: []}
    for _ in range(snakemake.params.rounds):
        with tempfile.TemporaryDirectory() as work:
            out = subprocess.run([lmp, "-in", str(deck), *variables, "-log", "none"], cwd=work,
                                 capture_output=True, text=True, check=True, env=env).stdout
        print(out, file=log)
        loop, atoms = re.findall(
            r"Loop time of ([0-9.eE+-]+) on 1 procs for 200 steps with ([0-9]+) atoms", out)[-1]
        loop = float(loop)
        # The same scene or no comparison: LAMMPS must hold edem's elements, no more, no fewer.
        if int(atoms) != row["elements"]:
            raise SystemExit(f"lammps_compare: the deck made {atoms} atoms, edem's scene has "
                             f"{row['elements']} elements")
        rates["lammps"].append(row["elements"] * 200 / loop)
        neighbors = int(re.findall(r"Total # of neighbors = ([0-9]+)", out)[-1])
        for threads in (1, 2):
            res = subprocess.run([str(bench), f"--benchmark_filter=^{benchmark}/{n}/{threads}/",
                                  "--benchmark_format=json"], capture_output=True, text=True,
                                 check=True)
            b = json.loads(res.stdout)["benchmarks"][0]
            rates[threads].append(b["element_steps_per_s"])
            # And the same pairs: both lists hold the pairs within the same skin, so a
            # periodic box's pairs across its sides (edem's scene has free sides) show here.
            if round(b["neighbor_pairs"]) != neighbors:
                raise SystemExit(f"lammps_compare: LAMMPS lists {neighbors} neighbour pairs, "
                                 f"edem {round(b['neighbor_pairs'])}: not the same scene")
        row["neighbor_pairs"] = neighbors
    row["rounds"] = snakemake.params.rounds
    row["lammps_element_steps_per_s"] = statistics.median(rates["lammps"])
    row["lammps_best_element_steps_per_s"] = max(rates["lammps"])
    for threads in (1, 2):
        row[f"edem_{threads}_thread_element_steps_per_s"] = statistics.median(rates[threads])
        row[f"ratio_{threads}_thread"] = (row[f"edem_{threads}_thread_element_steps_per_s"]
                                          / row["lammps_element_steps_per_s"])
        row[f"ratio_{threads}_thread_per_round"] = " ".join(
            f"{e / l:.2f}" for e, l in zip(rates[threads], rates["lammps"]))
        # Best against best: each code's fastest round, the least disturbed by the
        # machine's other load.
        row[f"ratio_{threads}_thread_best"] = max(rates[threads]) / max(rates["lammps"])
    row["status"] = "ok"
    rows.append(row)
pd.DataFrame(rows).to_csv(snakemake.output[0], index=False)
