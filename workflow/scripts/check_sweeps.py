"""Every point of every sweep checked by `edem check` before any sweep runs: a misspelt
key or a value the scene refuses is reported as one line per point, and the workflow
stops before it has spent anything on the other points."""

import subprocess
import sys

problems = []
checked = []
for sweep, scene, sets in snakemake.params.points:
    r = subprocess.run([snakemake.config["solver"], "check", scene, *sets],
                       capture_output=True, text=True)
    if r.returncode != 0:
        lines = [line for line in r.stderr.splitlines() if line.startswith("error:")]
        problems.append(f"sweep {sweep}: {lines[-1] if lines else r.stderr.strip()}")
    else:
        checked.append(f"{sweep}: {' '.join(sets)}")
if problems:
    sys.stderr.write("\n".join(sorted(set(problems))) + "\n")
    sys.exit(1)
with open(snakemake.output[0], "w") as f:
    f.write("\n".join(checked) + "\n")
