"""One row per scene: size, steps, run time, energy balance and fracture metrics."""

import json

import pandas as pd

rows = []
for scene, path in zip(snakemake.params.scenes, snakemake.input):  # noqa: F821
    s = json.loads(open(path).read())
    row = {"scene": scene, "elements": s["elements"], "wall_elements": s["wall_elements"],
           "pore_springs": s["pore_springs"], "dt": s["dt"], "critical_dt": s["critical_dt"],
           "steps": s["steps"], "t_end": s["t_end"], "wall_time_s": s["timing"]["wall_time_s"]}
    row.update(s["final"])
    row.update({k: v for k, v in s["metrics"].items() if k not in s["final"]})
    rows.append(row)
pd.DataFrame(rows).to_csv(snakemake.output[0], index=False)  # noqa: F821
