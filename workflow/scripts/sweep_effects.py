"""Does a sweep's parameter move a metric by more than the noise? For each sweep with
replicates and each of its metrics: the points' means, the largest difference between
two points (the effect), each point's standard deviation over its replicates (the
spread), and z = effect / sqrt((sd_a^2 + sd_b^2) / n) for the two points that differ
most. z > 2 (about 95 % for normal noise) marks the effect as exceeding the spread."""

import pandas as pd

rows = []
for sweep, path, columns, metrics in zip(snakemake.params.sweeps, snakemake.input,
                                         snakemake.params.columns,
                                         snakemake.params.metrics):
    table = pd.read_csv(path)
    if "replicate" not in table:
        continue
    ok = table[table["status"] == "ok"]
    for metric in metrics:
        stats = ok.groupby(columns)[metric].agg(["mean", "std", "count"]).dropna()
        if len(stats) < 2:
            continue
        hi, lo = stats["mean"].idxmax(), stats["mean"].idxmin()
        effect = stats.loc[hi, "mean"] - stats.loc[lo, "mean"]
        n = min(stats.loc[hi, "count"], stats.loc[lo, "count"])
        noise = ((stats.loc[hi, "std"] ** 2 + stats.loc[lo, "std"] ** 2) / n) ** 0.5
        z = effect / noise if noise > 0 else float("inf") if effect > 0 else 0.0
        rows.append({"sweep": sweep, "metric": metric, "points": len(stats),
                     "replicates": int(n), "min_mean": stats["mean"].min(),
                     "max_mean": stats["mean"].max(), "effect": effect,
                     "mean_sd": stats["std"].mean(), "max_sd": stats["std"].max(), "z": z,
                     "exceeds_spread": bool(z > 2)})
pd.DataFrame(rows).to_csv(snakemake.output[0], index=False)
