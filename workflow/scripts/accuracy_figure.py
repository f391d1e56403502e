"""The speed/accuracy trade: each reference problem's error against dt / dt_critical and
against wall time (the Pareto front), and the largest dt that keeps the error under the
tolerance at that dt and every smaller one."""

import sys

sys.path.insert(0, snakemake.params.scripts)  # noqa: F821
import matplotlib.pyplot as plt  # noqa: E402
import pandas as pd  # noqa: E402

import edem_plot  # noqa: E402

table = pd.read_csv(snakemake.input[0])  # noqa: F821
tol = snakemake.params.tolerance  # noqa: F821
rows = []
fig, (left, right) = plt.subplots(1, 2, figsize=(12, 4.5))
for problem, part in table.groupby("problem", sort=False):
    part = part.sort_values("dt_fraction")
    ok = part[part["status"] == "ok"]
    err = ok["error"].clip(lower=1e-16)
    left.loglog(ok["dt_fraction"], err, marker="o", label=problem)
    right.loglog(ok["wall_time_s"], err, marker="o", label=problem)
    unstable = part[part["status"] != "ok"]
    if len(unstable):
        left.scatter(unstable["dt_fraction"], [1.0] * len(unstable), marker="x", color="k")
    within = True
    largest = float("nan")
    for _, r in part.iterrows():
        within = within and r["status"] == "ok" and r["error"] < tol
        if within:
            largest = r["dt_fraction"]
    rows.append({"problem": problem, "largest_dt_fraction": largest,
                 "largest_dt": part.loc[part["dt_fraction"] == largest, "dt"].squeeze()
                 if largest == largest else float("nan"), "tolerance": tol})
for ax in (left, right):
    ax.axhline(tol, color="0.5", ls="--", lw=0.8)
    ax.grid(alpha=0.3, which="both")
    ax.set_ylabel("relative error")
left.set_xlabel("dt / critical dt   (x: stopped as unstable)")
right.set_xlabel("wall time (s)")
left.legend(fontsize=8)
left.set_title("error against the time step")
right.set_title("error against the cost (Pareto front)")
fig.tight_layout()
edem_plot.save(fig, snakemake.output.figures)  # noqa: F821
pd.DataFrame(rows).to_csv(snakemake.output.table, index=False)  # noqa: F821
