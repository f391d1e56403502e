#!/usr/bin/env python3
"""The tutorial (docs/tutorial.md) works as written: its scene is the shipped
configs/examples/tutorial_wall.yaml, and each of its commands runs (the shell blocks, in
order, from the repository root; `my_sweep.yaml` is the tutorial's own sweep block, in a
temporary folder). The README's first scene and sweep are the tutorial's. What the
commands make is removed afterwards.
Usage: check_tutorial.py (from the repository root, with the solver built)"""

import re
import shutil
import subprocess
import sys
import tempfile
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]
MADE = ["results/tutorial_wall", "results/sweeps/mortar_cohesion",
        "results/sweeps/mortar_cohesion.csv", "results/sweeps/sweep_mortar_cohesion.png",
        "results/sweeps/sweep_mortar_cohesion.pdf"]


def blocks(text):
    """(language, body) of every fenced block."""
    return [(m[1], m[2]) for m in re.finditer(r"^```(\w*)\n(.*?)^```$", text, re.M | re.S)]


def main():
    tutorial = (ROOT / "docs" / "tutorial.md").read_text()
    readme = (ROOT / "README.md").read_text()
    found = blocks(tutorial)
    yamls = [body for lang, body in found if lang == "yaml"]
    scene = (ROOT / "configs" / "examples" / "tutorial_wall.yaml").read_text()
    if yamls[0] != scene:
        print("docs/tutorial.md's scene differs from configs/examples/tutorial_wall.yaml")
        return 1
    sweep = yamls[1]
    readme_yaml = [body for lang, body in blocks(readme) if lang == "yaml"]
    if not readme_yaml or "tutorial_wall.yaml" not in readme_yaml[0]:
        print("README.md's first sweep is not on the tutorial's scene")
        return 1
    shells = [body for lang, body in found if lang == ""]
    with tempfile.TemporaryDirectory() as tmp:
        (Path(tmp) / "my_sweep.yaml").write_text(sweep)
        try:
            for body in shells:
                if body.startswith("cp "):
                    continue  # the reader's own copy
                command = body.replace("my_sweep.yaml", str(Path(tmp) / "my_sweep.yaml"))
                r = subprocess.run(["bash", "-c", command], cwd=ROOT, capture_output=True,
                                   text=True)
                if r.returncode != 0:
                    print(f"the tutorial's command failed ({r.returncode}):\n{body}\n"
                          f"{(r.stdout + r.stderr)[-2000:]}")
                    return 1
            # A user's sweep figure is not among the paper's.
            if (ROOT / "paper-figures/sweep_mortar_cohesion.png").exists():
                print("the tutorial's sweep figure landed in paper-figures/")
                return 1
            for path in ("results/sweeps/mortar_cohesion.csv",
                         "results/sweeps/sweep_mortar_cohesion.png",
                         "results/tutorial_wall/stages.png"):
                if not (ROOT / path).is_file():
                    print(f"the tutorial's commands did not make {path}")
                    return 1
        finally:
            for path in MADE:
                p = ROOT / path
                shutil.rmtree(p, ignore_errors=True) if p.is_dir() else p.unlink(missing_ok=True)
    print(f"{len(shells)} commands of docs/tutorial.md ran")
    return 0


if __name__ == "__main__":
    sys.exit(main())
