"""Merge the runs of one sweep into a tidy table: one row per run (every replicate of a
point kept, numbered in `replicate`), its parameter values, its status (ok, or unstable:
stopped by the solver, no results) and every scalar of its summary.json (final state,
fracture metrics, timing)."""

import sys

sys.path.insert(0, snakemake.params.scripts)  # noqa: F821
import pandas as pd  # noqa: E402

from summary_row import summary_row  # noqa: E402

rows = []
for point, path in zip(snakemake.params.points, snakemake.input.summaries):  # noqa: F821
    row = {"sweep": snakemake.wildcards.sweep, "scene": snakemake.params.scene}  # noqa: F821
    for item in point.split("/"):
        key, value = item.split("=", 1)
        row["replicate" if key == "perturb.seed" else key] = float(value)
    row.update(summary_row(path))
    rows.append(row)
table = pd.DataFrame(rows)
if "replicate" in table:
    table["replicate"] = table["replicate"].astype(int)
table.to_csv(snakemake.output[0], index=False)  # noqa: F821
