"""One figure per sweep: each metric against the sweep's x column (the first swept
parameter unless the sweep names another, e.g. wall_time_s), one line per value of the
other product parameters; points stopped as unstable are listed under the plot. With
replicates, each point is the mean over its replicates with a band of +- one standard
deviation, and every replicate is drawn as a faint dot."""

import sys
import textwrap

sys.path.insert(0, snakemake.params.scripts)  # noqa: F821
import matplotlib.pyplot as plt  # noqa: E402
import pandas as pd  # noqa: E402

import edem_plot  # noqa: E402

table = pd.read_csv(snakemake.input[0])  # noqa: F821
params = snakemake.params.parameters  # noqa: F821
metrics = snakemake.params.metrics  # noqa: F821
x = snakemake.params.x  # noqa: F821
linked = set(snakemake.params.linked)  # noqa: F821
others = [p for p in params if p != x and p not in linked]
unstable = table[table["status"] != "ok"] if "status" in table else table.iloc[0:0]
table = table[table["status"] == "ok"] if "status" in table else table
fig, axes = plt.subplots(1, len(metrics), figsize=(4.2 * len(metrics), 3.4), squeeze=False)
groups = table.groupby(others) if others else [((), table)]
replicates = snakemake.params.replicates  # noqa: F821
# A point is its parameter values: its replicates (and, against wall time, their
# differing times) are pooled into one mean and spread.
point = [p for p in params if p not in others] if x not in params else [x]
for ax, metric in zip(axes[0], metrics):
    for n, (key, part) in enumerate(groups):
        key = key if isinstance(key, tuple) else (key,)
        label = ", ".join(f"{k} = {v:g}" for k, v in zip(others, key)) or None
        colour = f"C{n}"
        if replicates > 1:
            stats = part.groupby(point).agg(mean=(metric, "mean"), std=(metric, "std"),
                                            x=(x, "mean")).sort_values("x")
            ax.plot(stats["x"], stats["mean"], marker="o", color=colour, label=label)
            ax.fill_between(stats["x"], stats["mean"] - stats["std"], stats["mean"] + stats["std"],
                            color=colour, alpha=0.2, lw=0)
            ax.scatter(part[x], part[metric], s=6, color=colour, alpha=0.35)
        else:
            part = part.sort_values(x)
            ax.plot(part[x], part[metric], marker="o", color=colour, label=label)
    values = table[x]
    if values.min() > 0 and values.max() / values.min() > 20:
        ax.set_xscale("log")
    ax.set_xlabel(x)
    ax.set_ylabel(metric + (f" (mean +- sd of {replicates})" if replicates > 1 else ""))
    ax.grid(alpha=0.3)
    if others:
        ax.legend(fontsize=7)
title = f"sweep {snakemake.wildcards.sweep} on scene {snakemake.params.scene}"  # noqa: F821
if replicates > 1:
    title += f", {replicates} perturbed replicates a point (band: +- 1 sd)"
if len(unstable):
    # Linked parameters move together: the first of them names the point; a point's
    # stopped replicates are counted, not listed one by one.
    named = [p for p in params if p not in linked] + [p for p in params if p in linked][:1]
    runs = pd.concat([table, unstable])
    parts = []
    for key, stopped in unstable.groupby(named, sort=False):
        key = key if isinstance(key, tuple) else (key,)
        name = ", ".join(f"{p} = {v:g}" for p, v in zip(named, key))
        if replicates > 1:
            of = (runs[named] == pd.Series(key, index=named)).all(axis=1).sum()
            name += f" ({len(stopped)} of {of})"
        parts.append(name)
    title += f"; stopped as unstable ({len(unstable)} of {len(runs)} runs): " + "; ".join(parts)
    if linked:
        title += " (with the parameters linked to it)"
fig.suptitle("\n".join(textwrap.wrap(title, width=int(24 * 4.2 * len(metrics)))), fontsize=9)
fig.tight_layout()
edem_plot.save(fig, snakemake.output)  # noqa: F821
