"""Merge the runs of one sweep into a tidy table: one row per run, its parameter values,
its status (ok, or unstable: stopped by the solver, no results) and every scalar of its
summary.json (final state, fracture metrics, timing)."""

import json

import pandas as pd

rows = []
for point, path in zip(snakemake.params.points, snakemake.input.summaries):  # noqa: F821
    summary = json.loads(open(path).read())
    row = {"sweep": snakemake.wildcards.sweep, "scene": snakemake.params.scene}  # noqa: F821
    for item in point.split("/"):
        key, value = item.split("=", 1)
        row[key] = float(value)
    row["status"] = summary.get("status", "ok")
    if row["status"] != "ok":  # stopped as unstable: no results, only the fact
        rows.append(row)
        continue
    row.update({"steps": summary["steps"], "dt": summary["dt"], "critical_dt": summary["critical_dt"]})
    row.update(summary["final"])
    row.update({k: v for k, v in summary["metrics"].items() if k not in summary["final"]})
    row["wall_time_s"] = summary["timing"]["wall_time_s"]
    rows.append(row)
pd.DataFrame(rows).to_csv(snakemake.output[0], index=False)  # noqa: F821
