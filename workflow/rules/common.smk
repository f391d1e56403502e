# Names and paths shared by the rules, and the expansion of sweeps into runs.
import itertools
import posixpath
from pathlib import Path

import yaml

RESULTS = config["results"]
FIGURES = config["figures"]
SOLVER = config["solver"]
ACCURACY_TOOL = str(Path(SOLVER).parent.parent / "bench" / "edem_accuracy")
BENCH_TOOL = str(Path(SOLVER).parent.parent / "bench" / "edem_bench")
SCENES = config["scenes"]
SWEEPS = list(config["sweeps"])
SCRIPTS = str(Path(workflow.basedir) / "scripts")


def scene_file(scene):
    return f"configs/scenes/{scene}.yaml"


def overrides(scene):
    """--set arguments a scene takes from the config (the quick variant shortens)."""
    return " ".join(f"--set {o}" for o in config.get("scene_overrides", {}).get(scene, []))


def animation_frame_interval(scene):
    """time.end (after the config's overrides) over the number of animation frames."""
    end = None
    for o in config.get("scene_overrides", {}).get(scene, []):
        if o.startswith("time.end="):
            end = float(o.split("=", 1)[1])
    if end is None:
        with open(scene_file(scene)) as f:
            end = float(yaml.safe_load(f)["time"]["end"])
    return f"{end / config['animation']['frames']:.6g}"


def sweep_values(spec):
    """A parameter's values: a list, or {range: [lo, hi], num, scale: linear|log}."""
    if isinstance(spec, list):
        return spec
    lo, hi = spec["range"]
    n = spec["num"]
    if spec.get("scale", "linear") == "log":
        return [lo * (hi / lo) ** (k / (n - 1)) for k in range(n)]
    return [lo + (hi - lo) * k / (n - 1) for k in range(n)]


def format_value(v):
    return f"{v:.6g}" if isinstance(v, float) else str(v)


ENSEMBLE = config.get("ensemble", {"replicates": 8, "amplitude": 1.0e-5})
REPLICATE_KEY = "perturb.seed"


def sweep_points(sweep):
    """Run directories of a sweep: one per point of the product of its `parameters`,
    times each position of its `linked` lists (which vary together), times its
    replicates: key=value[/key=value...][/perturb.seed=k]."""
    spec = config["sweeps"][sweep]
    params = spec.get("parameters", {})
    linked = spec.get("linked", {})
    lengths = {len(v) for v in linked.values()}
    if len(lengths) > 1:
        raise ValueError(f"sweep {sweep}: the linked lists differ in length")
    keys = list(params)
    rows = list(zip(*linked.values())) if linked else [()]
    replicates = spec.get("replicates", 1)
    seeds = [()] if replicates == 1 else [((REPLICATE_KEY, k),) for k in range(1, replicates + 1)]
    for combo in itertools.product(*(sweep_values(params[k]) for k in keys)):
        for row in rows:
            for seed in seeds:
                items = list(zip(keys, combo)) + list(zip(linked, row)) + list(seed)
                yield posixpath.join(*(f"{k}={format_value(v)}" for k, v in items))


def sweep_columns(sweep):
    spec = config["sweeps"][sweep]
    return list(spec.get("parameters", {})) + list(spec.get("linked", {}))


def replicate_amplitude(sweep=None):
    spec = config["sweeps"][sweep] if sweep else {}
    return spec.get("perturb_amplitude", ENSEMBLE["amplitude"])


def ensemble_summaries(scenes):
    """The summaries of each scene's ensemble runs (perturb.seed = 1..replicates)."""
    return [f"{RESULTS}/ensembles/{scene}/perturb.seed={k}/summary.json"
            for scene in scenes for k in range(1, ENSEMBLE["replicates"] + 1)]


def point_overrides(sweep, point):
    sets = " ".join(f"--set {item}" for item in point.split("/"))
    if f"{REPLICATE_KEY}=" in point:
        sets += f" --set perturb.amplitude={format_value(replicate_amplitude(sweep))}"
    return f"{overrides(config['sweeps'][sweep]['scene'])} {sets}"


RUN_FILES = ["summary.json", "series.csv", "frames.csv", "breaks.csv", "metrics.csv",
             "cdes.csv", "elements.csv", "pore_springs.csv"]


def run_inputs(runs):
    """Every output file of the named scene runs (what a figure reads)."""
    return [f"{RESULTS}/{run}/{name}" for run in runs for name in RUN_FILES]
