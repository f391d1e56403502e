"""Every replicate of every paper scene's ensemble (a seeded jitter of the initial
places), one row each: the scene, its seed and amplitude, its status and its metrics."""

import sys

sys.path.insert(0, snakemake.params.scripts)  # noqa: F821
import pandas as pd  # noqa: E402

from summary_row import summary_row  # noqa: E402

rows = []
for scene, seed, path in zip(snakemake.params.scenes, snakemake.params.seeds,  # noqa: F821
                             snakemake.input):  # noqa: F821
    rows.append({"scene": scene, "replicate": seed,
                 "perturb_amplitude": snakemake.params.amplitude, **summary_row(path)})  # noqa: F821
pd.DataFrame(rows).to_csv(snakemake.output[0], index=False)  # noqa: F821
