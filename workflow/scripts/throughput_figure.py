"""Throughput against the element count: element-steps per second and wall time per step
(linear scaling is a flat rate, a slope-1 line), with and without pore-springs; the
bytes per element and per pore-spring."""

import json
import sys

sys.path.insert(0, snakemake.params.scripts)  # noqa: F821
import matplotlib.pyplot as plt  # noqa: E402
import pandas as pd  # noqa: E402

import edem_plot  # noqa: E402

runs = json.loads(open(snakemake.input[0]).read())["benchmarks"]  # noqa: F821
rows = []
for b in runs:
    bonded = b["name"].startswith("BM_SettlingBonded")
    rows.append({"case": "with pore-springs" if bonded else "without pore-springs",
                 "threads": int(b["threads"]),
                 "elements": int(b["elements"]), "pore_springs": int(b["pore_springs"]),
                 "element_steps_per_s": b["element_steps_per_s"],
                 # One benchmark iteration is `steps` steps (one advance()).
                 "seconds_per_step": (b["real_time"] / 1e3 if b["time_unit"] == "ms" else b["real_time"])
                 / b["steps"],
                 "bytes_per_element": b["bytes_per_element"]})
table = pd.DataFrame(rows)
one = table[table["threads"] == 1]
# Speed-up on 2 threads: element-steps per second on 2 over 1, same case and size.
rate = table.pivot_table(index=["case", "elements"], columns="threads", values="element_steps_per_s")
if 2 in rate.columns:
    table["speedup_2_threads"] = [rate.loc[(c, n), 2] / rate.loc[(c, n), 1]
                                  for c, n in zip(table["case"], table["elements"])]
plain = one[one["case"] == "without pore-springs"].set_index("elements")
bonded = one[one["case"] == "with pore-springs"].set_index("elements")
both = plain.index.intersection(bonded.index)
per_spring = ((bonded.loc[both, "bytes_per_element"] - plain.loc[both, "bytes_per_element"])
              * both / bonded.loc[both, "pore_springs"])
table["bytes_per_pore_spring"] = table["elements"].map(per_spring).where(
    (table["case"] == "with pore-springs") & (table["threads"] == 1))
table.to_csv(snakemake.output.table, index=False)  # noqa: F821

fig, (a, b) = plt.subplots(1, 2, figsize=(11, 4))
for (case, threads), part in table.groupby(["case", "threads"]):
    part = part.sort_values("elements")
    label = f"{case}, {threads} thread{'s' if threads > 1 else ''}"
    style = "-" if threads == 1 else "--"
    a.semilogx(part["elements"], part["element_steps_per_s"] / 1e6, style, marker="o", label=label)
    b.loglog(part["elements"], part["seconds_per_step"], style, marker="o", label=label)
n = table["elements"].sort_values().unique()
ref = table[table["elements"] == n[0]]["seconds_per_step"].min()
b.loglog(n, ref * n / n[0], color="0.6", ls="--", label="linear in N")
a.set_xlabel("elements")
a.set_ylabel("million element-steps per second")
a.set_ylim(bottom=0)
b.set_xlabel("elements")
b.set_ylabel("wall time per step (s)")
for ax in (a, b):
    ax.grid(alpha=0.3, which="both")
    ax.legend(fontsize=8)
fig.suptitle("throughput of a dense 2-D lattice settling under gravity", fontsize=10)
fig.tight_layout()
edem_plot.save(fig, snakemake.output.figures)  # noqa: F821
