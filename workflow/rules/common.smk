# Names and paths shared by the rules, and the expansion of sweeps into runs.
import itertools
import os
import posixpath
import re
import sys
from pathlib import Path

import yaml

# The study's Python package (python/edem): on this process's path for the rules' own
# helpers, and on PYTHONPATH for every script, shell and cluster job the rules start
# (one place, instead of each script putting it on its path).
PYTHON_PACKAGE = str(Path(workflow.basedir).parent / "python")
sys.path.insert(0, PYTHON_PACKAGE)
from edem import outputs  # noqa: E402  (the solver's output tables)
os.environ["PYTHONPATH"] = os.pathsep.join(
    p for p in (PYTHON_PACKAGE, os.environ.get("PYTHONPATH")) if p)
# Figures are files: matplotlib's file backend, whatever display the machine has.
os.environ["MPLBACKEND"] = "Agg"

RESULTS = config["results"]
FIGURES = config["figures"]
# The solver: the one rule build_solver makes from the sources (the default path), or a
# binary given with --config solver=PATH, made by no rule (Snakemake deletes a job's
# outputs before it runs, so a binary from outside must never be one). The study tools
# (edem_accuracy, edem_bench) are always built here.
BUILT_SOLVER = "build/release/solver/edem"
SOLVER = config["solver"]
EXTERNAL_SOLVER = Path(SOLVER).resolve() != Path(BUILT_SOLVER).resolve()
if EXTERNAL_SOLVER and not os.access(SOLVER, os.X_OK):
    raise ValueError(f"config solver={SOLVER}: no executable there (the default, "
                     f"{BUILT_SOLVER}, is built from the sources)")
ACCURACY_TOOL = "build/release/bench/edem_accuracy"
BENCH_TOOL = "build/release/bench/edem_bench"
# What rule build_solver makes: a stamp, not the binaries (see build.smk). A run's input is
# the stamp (or the binary from outside), its command the binary's path.
BUILD_STAMP = "build/release/edem.built"
SOLVER_INPUT = SOLVER if EXTERNAL_SOLVER else BUILD_STAMP
TOOLS_BUILT = BUILD_STAMP
SWEEPS = list(config["sweeps"])


def sweep_figure(sweep, ext="png"):
    """A sweep's figure: the study's among the paper's figures, a user's (USER_SWEEPS, the
    Snakefile) beside its table in results/sweeps/."""
    folder = f"{RESULTS}/sweeps" if sweep in USER_SWEEPS else FIGURES
    return f"{folder}/sweep_{sweep}.{ext}"


def check_sweep_home(sweep, folder):
    """A sweep's figure asked for in the other home is an error that names the right one."""
    right = sweep_figure(sweep).rsplit("/", 1)[0]
    if folder != right:
        raise ValueError(f"sweep '{sweep}': its figure is {sweep_figure(sweep)} "
                         f"({'a user sweep' if sweep in USER_SWEEPS else 'the study'}'s home), "
                         f"not {folder}/")
    return folder


# A scene is named (configs/scenes/NAME.yaml) or given as a path to any scene file
# (PATH.yaml, relative to the working directory); its results go under its file's stem,
# which must be a plain name and name one file only.
def scene_name(entry):
    return Path(entry).stem if entry.endswith((".yaml", ".yml")) else entry


SCENE_FILES = {}
for _entry in [*config["scenes"], *(spec["scene"] for spec in config["sweeps"].values())]:
    _name = scene_name(_entry)
    _file = _entry if _entry != _name else f"configs/scenes/{_name}.yaml"
    if not re.fullmatch(r"[A-Za-z0-9_]+", _name):
        raise ValueError(f"scene {_entry}: its name '{_name}' must be letters, digits and _")
    if SCENE_FILES.get(_name, _file) != _file:
        raise ValueError(f"scenes {SCENE_FILES[_name]} and {_file} have one name, '{_name}': "
                         "rename one file")
    if not Path(_file).is_file():
        raise ValueError(f"scene {_entry}: no scene file {_file}")
    SCENE_FILES[_name] = _file
SCENES = [scene_name(entry) for entry in config["scenes"]]


def scene_file(scene):
    name = scene_name(scene)
    return SCENE_FILES.get(name, f"configs/scenes/{name}.yaml")


def scene_overrides(scene):
    """The config's --set values for a scene (by name; the quick variant shortens)."""
    return config.get("scene_overrides", {}).get(scene_name(scene), [])


def overrides(scene):
    """--set arguments a scene takes from the config."""
    return " ".join(f"--set {o}" for o in scene_overrides(scene))


def animation_frame_interval(scene):
    """time.end (after the config's overrides) over the number of animation frames."""
    end = None
    for o in scene_overrides(scene):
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
    """One spelling per value, for the --set argument and the point's folder: the shortest
    that reads back exactly (repr), integral numbers without a fraction, and a number given
    as a string (YAML 1.1 reads 1.0e3 as one) as that number. 1.0e+3, 1000 and 1000.0 all
    give 1000."""
    if isinstance(v, bool):
        return str(v).lower()
    if isinstance(v, str):
        try:
            v = float(v)
        except ValueError:
            return v
    if isinstance(v, int):
        return str(v)
    if v == int(v) and abs(v) < 1e15:
        return str(int(v))
    return repr(float(v))


# What a sweep may plot: every scalar of a run's summary.json, with its unit. Per
# pore-spring set S of the scene there are also intact_S and broken_S (counts).
METRIC_UNITS = {
    "bodies": "count", "breaks": "count", "cdes": "count",
    "max_energy_error": "fraction of the energy budget",
    "broken_inside": "count", "broken_between": "count",
    **{f"broken_{where}_{mode}": "count" for where in ("inside", "between")
       for mode in outputs.break_modes()},
    "first_inside_break_time": "s", "first_cde_split_time": "s", "max_split_cdes": "count",
    "cdes_rotated_over_45deg": "count", "max_runout": "m", "max_shape_misfit": "m",
    "max_spin_deviation": "rad", "wall_time_s": "s", "element_steps_per_second": "1/s",
    "steps": "count", "dt": "s", "critical_dt": "s",
    "dissipated": "J", "dissipated_rolling": "J", "dissipated_twisting": "J",
}
# The unit of a swept scene key, by its last part.
PARAMETER_UNITS = {
    "k_en": "N/m", "k_es": "N/m", "k_pn": "N/m", "k_ps": "N/m", "k_pr": "N m/rad",
    "eta_en": "N s/m", "eta_es": "N s/m", "eta_pn": "N s/m", "eta_ps": "N s/m",
    "eta_pr": "N m s/rad", "cohesion": "N", "beta": "-", "beta_bending": "-", "mu": "-",
    "rho": "kg/m^3", "dt": "s", "end": "s", "magnitude": "m/s^2", "slope_deg": "deg",
    "translational": "1/s", "rotational": "1/s", "r": "m", "amplitude": "r",
}


def sweep_metric_names(sweep):
    spec = config["sweeps"][sweep]
    with open(scene_file(spec["scene"])) as f:
        sets = list((yaml.safe_load(f) or {}).get("pore_spring_sets", {}) or {})
    return {**METRIC_UNITS, **{f"{k}_{s}": "count" for s in sets for k in ("intact", "broken")}}


def validate_sweeps():
    """Every sweep's scene exists and its metrics and x column are known, checked when
    the workflow is read, before anything runs (the parameter keys are checked by edem on
    each point, rule check_sweeps). One line a problem."""
    problems = []
    for sweep, spec in config["sweeps"].items():
        if not Path(scene_file(spec["scene"])).is_file():
            problems.append(f"sweep {sweep}: no scene {scene_file(spec['scene'])}")
            continue
        known = sweep_metric_names(sweep)
        for metric in spec["metrics"]:
            if metric not in known:
                problems.append(f"sweep {sweep}: unknown metric '{metric}' (known: "
                                + ", ".join(sorted(known)) + ")")
        x = spec.get("x")
        if x is not None and x not in known and x not in sweep_columns(sweep):
            problems.append(f"sweep {sweep}: x '{x}' is neither a swept key nor a metric")
    if problems:
        raise ValueError("bad sweep configuration:\n" + "\n".join(problems))


def axis_label(name):
    """A sweep axis: the key with its unit."""
    unit = METRIC_UNITS.get(name) or PARAMETER_UNITS.get(name.split(".")[-1])
    if name.startswith(("intact_", "broken_")) and not unit:
        unit = "count"
    return f"{name} ({unit})" if unit else name


ENSEMBLE = config.get("ensemble", {"replicates": 8, "amplitude": 1.0e-5})
for _scene in ENSEMBLE.get("scenes", {}):
    if _scene not in SCENES:
        raise ValueError(f"ensemble.scenes.{_scene}: not a scene of `scenes` "
                         f"(there are: {', '.join(SCENES)})")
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


def sweep_checks():
    """(sweep, scene file, --set arguments) of each distinct point of every sweep, its
    replicates aside (they differ only in the seed), for rule check_sweeps."""
    out = []
    for sweep in SWEEPS:
        seen = set()
        for point in sweep_points(sweep):
            items = [i for i in point.split(posixpath.sep) if not i.startswith(REPLICATE_KEY)]
            scene = config["sweeps"][sweep]["scene"]
            sets = [*scene_overrides(scene), *items]
            key = tuple(items)
            if key not in seen:
                seen.add(key)
                out.append((sweep, scene_file(scene), [a for o in sets for a in ("--set", o)]))
    return out


def ensemble_summaries(scenes):
    """The summaries of each scene's ensemble runs (perturb.seed = 1..replicates)."""
    return [f"{RESULTS}/ensembles/{scene}/perturb.seed={k}/summary.json"
            for scene in scenes for k in range(1, ensemble_size(scene) + 1)]


def ensemble_size(scene):
    """A scene's replicates: ensemble.replicates, or its own count in ensemble.scenes."""
    return ENSEMBLE.get("scenes", {}).get(scene_name(scene), ENSEMBLE["replicates"])


def point_overrides(sweep, point):
    sets = " ".join(f"--set {item}" for item in point.split("/"))
    if f"{REPLICATE_KEY}=" in point:
        sets += f" --set perturb.amplitude={format_value(replicate_amplitude(sweep))}"
    return f"{overrides(config['sweeps'][sweep]['scene'])} {sets}"


# A run's outputs: summary.json and the tables every run writes as CSV (the solver's
# schema, edem.outputs; contacts.csv too where its scene has output.contacts:
# fig10_irregular, read by the force-chain figure).
RUN_FILES = ["summary.json"] + [
    t["file"] for t in outputs.schema()["tables"] if not t["only_with"]]


def run_inputs(runs):
    """Every output file of the named scene runs (what a figure reads)."""
    return [f"{RESULTS}/{run}/{name}" for run in runs for name in RUN_FILES]


validate_sweeps()


# The column collapse studies configured (rules in studies.smk) and their runs: one per
# rolling resistance, aspect ratio and packing seed.
COLLAPSE_STUDIES = [s for s in ("column_collapse", "column_collapse_3d", "repose") if s in config]


def collapse_runs(study):
    c = config.get(study, {})
    return [
        f"{RESULTS}/{study}/mu_r={format_value(m)}/a={format_value(a)}_seed={seed}/summary.json"
        for m in c.get("mu_r", [0])
        for a in c.get("aspect_ratios", [])
        for seed in c.get("seeds", [1])
    ]


# The virtual laboratory (rules in laboratory.smk): its runs as (test, variant) pairs, a
# variant naming its parameters as key=value joined by "__": seed (the specimen's packing
# seed), v (the top platen's speed, m/s: the run's end and series interval scale as 1/v,
# so that every rate reaches the same strain), kratio (k_ps / k_pn of every set), beta and
# cohesion (of the weak `between` set).
LAB = config.get("laboratory", {"tests": {}, "seeds": []})


def lab_kind(test):
    """A lab test's kind, from the config (laboratory.tests): a test a study names that the
    tests do not is an error that names the study."""
    if test not in LAB["tests"]:
        raise ValueError(f"laboratory: '{test}' is not one of laboratory.tests "
                         f"({', '.join(LAB['tests'])}): give it there with its kind")
    return LAB["tests"][test]["kind"]


def _lab_checked():
    for study in ("rate", "stiffness", "strength"):
        part = LAB.get(study) or {}
        for test in part.get("tests", [part["test"]] if "test" in part else []):
            lab_kind(test)


_lab_checked()


def lab_variant(**parts):
    return "__".join(f"{k}={format_value(v)}" for k, v in parts.items())


def _lab_runs():
    runs = []
    seeded = lambda test: lab_kind(test) != "lattice"  # (a lattice has no packing)
    for test in LAB["tests"]:
        for seed in (LAB["seeds"] if seeded(test) else LAB["seeds"][:1]):
            runs.append((test, lab_variant(seed=seed)))
    rate = LAB.get("rate")
    if rate:
        for v in rate["velocities"]:
            runs.append((rate["test"], lab_variant(v=v, seed=LAB["seeds"][0])))
    stiffness = LAB.get("stiffness")
    if stiffness:
        for test in stiffness["tests"]:
            for k in stiffness["ratios"]:
                for seed in (LAB["seeds"] if seeded(test) else [None]):
                    runs.append((test, lab_variant(kratio=k) if seed is None
                                 else lab_variant(kratio=k, seed=seed)))
    strength = LAB.get("strength")
    if strength:
        for test in strength["tests"]:
            for beta in strength["beta"]:
                for c in strength["cohesion"]:
                    for seed in LAB["seeds"]:
                        runs.append((test, lab_variant(beta=beta, cohesion=c, seed=seed)))
    return list(dict.fromkeys(runs))


LAB_RUNS = _lab_runs()


def lab_overrides(test, variant):
    """The --set arguments of a laboratory run: the config's for its test, then its
    variant's."""
    with open(scene_file(test)) as f:
        scene = yaml.safe_load(f)
    sets = list(LAB.get("overrides", {}).get(test, []))
    end = next((float(o.split("=", 1)[1]) for o in sets if o.startswith("time.end=")),
               float(scene["time"]["end"]))
    parts = dict(p.split("=", 1) for p in variant.split("__"))
    packing = next((k for k, g in enumerate(scene.get("generators", []))
                    if "random_packing" in g), None)
    if "seed" in parts and packing is not None:
        sets.append(f"generators.{packing}.random_packing.seed={parts['seed']}")
    if "v" in parts:
        walls = [w["name"] for w in scene["moving_walls"]]
        top = walls.index("top")
        v0 = float(scene["moving_walls"][top]["velocity"])
        v = float(parts["v"])
        series = float(scene["output"]["series_interval"])
        sets = [o for o in sets if not o.startswith("time.end=")]
        sets += [f"moving_walls.{top}.velocity={parts['v']}",
                 f"time.end={format_value(end * v0 / v)}",
                 f"output.series_interval={format_value(series * v0 / v)}",
                 f"output.frame_interval={format_value(end * v0 / v / 4)}"]
    if "kratio" in parts:
        for name, s in scene["pore_spring_sets"].items():
            sets.append(f"pore_spring_sets.{name}.k_ps="
                        f"{format_value(float(parts['kratio']) * float(s['k_pn']))}")
    for key in ("beta", "cohesion"):
        if key in parts:
            sets.append(f"pore_spring_sets.between.{key}={parts[key]}")
    return " ".join(f"--set {o}" for o in sets)


# The calibrated rocks (rules in rock.smk): each material of configs/rock/, its runs and
# their --set overrides (python/edem/rock.py micro_overrides), and the calibration's.
from edem.rock import PARAMETERS as ROCK_PARAMETERS, micro_overrides

ROCK = config.get("rock", {"materials": []})
ROCK_TESTS = ("ucs", "brazilian", "biaxial", "tension")


def rock_material(name):
    """configs/rock/NAME.yaml, checked: a missing file, an unknown parameter or test, or
    a search moving what the file does not give is a one-line error naming the key."""
    path = f"configs/rock/{name}.yaml"
    if not Path(path).is_file():
        raise ValueError(f"rock.materials: no material file {path}")
    with open(path) as f:
        m = yaml.safe_load(f)
    for key in ("target", "parameters"):
        if not isinstance(m.get(key), dict):
            raise ValueError(f"{path}: '{key}' is required (a mapping)")
    unknown = set(m["parameters"]) - set(ROCK_PARAMETERS)
    if unknown:
        raise ValueError(f"{path}: parameters.{sorted(unknown)[0]}: unknown "
                         f"(expected one of {', '.join(sorted(ROCK_PARAMETERS))})")
    for t in m.get("tests", []):
        if t not in ROCK_TESTS:
            raise ValueError(f"{path}: tests: unknown test '{t}' (one of {', '.join(ROCK_TESTS)})")
    grains = m.get("grains", [])
    if not isinstance(grains, list) or not all(isinstance(g, (int, float)) and g > 0
                                               for g in grains):
        raise ValueError(f"{path}: grains: a list of positive multiples of the scenes' "
                         "grain counts")
    for move in m.get("search", {}).get("moves", {}):
        if move not in m["parameters"]:
            raise ValueError(f"{path}: search.moves.{move}: not among its parameters")
    return m


def rock_runs(material):
    """(test, variant) of every run of a material: the tests its file names (`tests`,
    default all four; config `rock.tests` may keep fewer) on every seed of config
    `rock.seeds`, the biaxial test at each of config `rock.confinements` (sigma_3 / UCS)
    or, without it, of the material's `confinements`."""
    m = rock_material(material)
    tests = [t for t in m.get("tests", list(ROCK_TESTS)) if t in ROCK.get("tests", ROCK_TESTS)]
    runs = []
    for seed in ROCK["seeds"]:
        for test in tests:
            if test == "biaxial":
                for s in ROCK.get("confinements", m.get("confinements", [])):
                    runs.append(("biaxial", f"s3={format_value(s)}__seed={seed}"))
            else:
                runs.append((test, f"seed={seed}"))
        # The size effect (UCS of the material's other specimen sizes) and the loading
        # rate (the UCS at its other platen speeds), on every seed, where config
        # `rock.studies` asks for them.
        if "ucs" in tests and ROCK.get("studies", False):
            for size in m.get("sizes", {}):
                runs.append(("ucs", f"size={size}__seed={seed}"))
            for rate in m.get("rates", []):
                runs.append(("ucs", f"rate={format_value(rate)}__seed={seed}"))
        # The resolution study: the UCS and Brazilian tests with the grains (the Voronoi
        # cells) a multiple of the scene's, so with fewer or more elements per grain.
        if ROCK.get("studies", False):
            for g in m.get("grains", []):
                runs += [(t, f"grains={format_value(g)}__seed={seed}") for t in
                         ("ucs", "brazilian") if t in tests]
    return runs


def rock_seed_overrides(seed):
    """A rock specimen's seed: its packing's and its grains' (Voronoi cells')."""
    return [f"generators.0.random_packing.seed={seed}",
            f"generators.0.random_packing.regions.seed={seed}"]


def rock_overrides(material, test, variant):
    """The --set arguments of a rock run: the material's micro-parameters, the seed of the
    packing and of its grains, and the side walls' servo stress (sigma_3 / UCS x the
    target's UCS)."""
    m = rock_material(material)
    parts = dict(p.split("=", 1) for p in variant.split("__"))
    with open(rock_scene(material, test, variant)) as f:
        scene = yaml.safe_load(f)
    sets = micro_overrides(m["parameters"], scene, float(m.get("end_factor", 1.0)),
                           speed=float(parts.get("rate", 1.0)))
    seed = parts["seed"]
    sets += rock_seed_overrides(seed)
    if "grains" in parts:
        cells = scene["generators"][0]["random_packing"]["regions"]["voronoi"]
        sets.append("generators.0.random_packing.regions.voronoi="
                    f"{round(float(parts['grains']) * cells)}")
    if "s3" in parts:
        stress = float(parts["s3"]) * float(m["target"]["ucs"]["value"])
        sets += [f"moving_walls.{k}.servo.stress={stress:.6g}" for k in (2, 3)]
    sets += ROCK.get("overrides", {}).get(test, [])
    return " ".join(f"--set {s}" for s in sets)


CALIBRATION = config.get("calibration", {})


def rock_scene(material, test, variant=""):
    """A run's scene: a size's (the material's `sizes`), the material's own for the test
    (`scenes`), or configs/rock/TEST.yaml."""
    parts = dict(p.split("=", 1) for p in variant.split("__") if "=" in p)
    if "size" in parts:
        return rock_material(material)["sizes"][parts["size"]]
    return rock_material(material).get("scenes", {}).get(test, f"configs/rock/{test}.yaml")


def calibration_overrides(material, cand, test, seed):
    with open(f"{RESULTS}/calibration/{material}/runs/{cand}/parameters.yaml") as f:
        params = yaml.safe_load(f)
    with open(rock_scene(material, test)) as f:
        scene = yaml.safe_load(f)
    sets = micro_overrides(params, scene, float(rock_material(material).get("end_factor", 1.0)))
    sets += rock_seed_overrides(seed)
    return " ".join(f"--set {s}" for s in sets)
