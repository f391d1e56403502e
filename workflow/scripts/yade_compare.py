"""edem beside YADE on the same bonded lattice (the rule's `benchmark` and its YADE twin
configs/yade/bonded_lattice.py in the rule's `dimension`: BM_SettlingBonded, touching
r = 0.1 m elements held to the plane; BM_Settling3DBonded, a simple cubic lattice of
spheres; every touching pair bonded, CohFrictMat with moments in YADE), both on one
thread, run back to back in `rounds` interleaved rounds; the medians are compared, as a
shared machine's speed drifts. Skipped, with a message, where `yade` is absent."""

import json
import os
import re
import shutil
import statistics
import subprocess
import tempfile
from pathlib import Path

import pandas as pd

script = Path(snakemake.input.script).resolve()
bench = Path(snakemake.params.bench_tool).resolve()
yade = shutil.which("yade")
rows = []
log = open(snakemake.log[0], "w")
dimension = snakemake.params.dimension
benchmark = snakemake.params.benchmark
for n in snakemake.params.sizes:
    side = round(n ** (1 / dimension))
    row = {"elements": side ** dimension, "steps": 200}
    if yade is None:
        row["status"] = "skipped: yade not found (Debian package yade)"
        print(row["status"], file=log)
        rows.append(row)
        continue
    env = dict(os.environ, OMP_NUM_THREADS="1")
    rates = {"yade": [], "edem": []}
    for _ in range(snakemake.params.rounds):
        with tempfile.TemporaryDirectory() as work:
            out = subprocess.run([yade, "-n", "-j", "1", "-x", str(script), str(side),
                                  str(dimension)], cwd=work,
                                 capture_output=True, text=True, env=env).stdout
        print(out, file=log)
        found = re.findall(r"YADE_RATE ([0-9.eE+-]+) (\d+) (\d+)", out)
        if not found:
            raise RuntimeError(f"yade printed no rate for side {side}; see {snakemake.log[0]}")
        rates["yade"].append(float(found[-1][0]))
        row["yade_bonds"] = int(found[-1][2])
        res = subprocess.run([str(bench), f"--benchmark_filter=^{benchmark}/{n}/1/",
                              "--benchmark_format=json"], capture_output=True, text=True, check=True)
        b = json.loads(res.stdout)["benchmarks"][0]
        rates["edem"].append(b["element_steps_per_s"])
        row["edem_pore_springs"] = int(b["pore_springs"])
        # The same scene or no comparison: as many elements and as many bonds in each.
        if (int(found[-1][1]) != round(b["elements"])
                or row["yade_bonds"] != row["edem_pore_springs"]):
            raise SystemExit(f"yade_compare: YADE has {found[-1][1]} elements and "
                             f"{row['yade_bonds']} bonds, edem {round(b['elements'])} and "
                             f"{row['edem_pore_springs']}: not the same scene")
    row["rounds"] = snakemake.params.rounds
    row["yade_element_steps_per_s"] = statistics.median(rates["yade"])
    row["edem_element_steps_per_s"] = statistics.median(rates["edem"])
    row["ratio"] = row["edem_element_steps_per_s"] / row["yade_element_steps_per_s"]
    row["ratio_per_round"] = " ".join(f"{e / y:.2f}" for e, y in zip(rates["edem"], rates["yade"]))
    row["ratio_best"] = max(rates["edem"]) / max(rates["yade"])
    row["status"] = "ok"
    rows.append(row)
pd.DataFrame(rows).to_csv(snakemake.output[0], index=False)
