"""The output tables of an edem run, as the solver declares them (solver/io/output_tables.cpp).

outputs.json beside this file is `edem outputs --json` (a test, docs.outputs_schema, holds
the two equal): each table's name, file, columns (units, kinds, the dimensions that have
them) in groups written once, once per item of a repeat (each pore-spring set, moving
wall, measured strain or break mode) or only with a condition (the scene's rolling or
twisting slot, its `measure`). The reader (edem.run), the laboratory (edem.lab) and the
workflow take the tables, files and break modes from here instead of lists of their own.

    from edem import outputs
    outputs.file_of("pore_springs")               # 'pore_springs.csv'
    outputs.columns("frames", 3)                  # ['time', 'id', 'x', 'y', 'z', 'qw', ...]
    outputs.unit("series", "ke_translational")    # 'J'
"""

import json
from functools import lru_cache
from pathlib import Path

SCHEMA = Path(__file__).with_name("outputs.json")
AXES = "xyz"


@lru_cache(maxsize=None)
def schema():
    return json.loads(SCHEMA.read_text())


def tables():
    """Every table's name, in the solver's order."""
    return [t["name"] for t in schema()["tables"]]


def table(name):
    for t in schema()["tables"]:
        if t["name"] == name:
            return t
    raise KeyError(f"no output table {name!r} (the tables: {', '.join(tables())})")


def file_of(name):
    return table(name)["file"]


def run_outputs():
    """Every name a run writes into its directory (temporary names aside)."""
    return list(schema()["run_outputs"])


def labels(name, column):
    """A label column's values (contacts' kind, breaks' mode)."""
    for group in table(name)["groups"]:
        for c in group["columns"]:
            if c["name"] == column and "labels" in c:
                return list(c["labels"])
    raise KeyError(f"{name} has no label column {column!r}")


def break_modes():
    """The pore-springs' break modes (breaks.csv's mode), in the solver's order."""
    return labels("breaks", "mode")


def _expand(column, dims, item):
    name = column["name"].replace("{item}", item)
    axes = AXES[:dims]
    if column["axes"] == "none":
        return [name]
    if column["axes"] == "vector":
        return [name.replace("{a}", a) for a in axes]
    return [name.replace("{a}", a).replace("{b}", b)
            for i, a in enumerate(axes) for b in axes[(i if column["axes"] == "symmetric" else 0):]]


def _names(section):
    """The names of a scene section's entries: a mapping's keys, or a list's `name`s."""
    if isinstance(section, dict):
        return list(section)
    return [e if isinstance(e, str) else e["name"] for e in section or []]


def expanded(name, dims, scene=None):
    """(column, its declaration) pairs of a table in a run of `dims` dimensions whose
    resolved scene (summary.json's resolved_scene, or scene.resolved.yaml read) is
    `scene`; without a scene, no repeats and no conditions (the fixed tables)."""
    scene = scene or {}
    law = scene.get("contact_law") or {}
    measure = scene.get("measure") or {}
    items = {
        "once": [""],
        "pore_spring_set": _names(scene.get("pore_spring_sets")),
        "moving_wall": _names(scene.get("moving_walls")),
        "strain": _names(measure.get("strains")),
        "break_mode": break_modes(),
    }
    when = {
        "always": True,
        "rolling": law.get("rolling", "off") not in ("off", False, None),
        "twisting": law.get("twisting", "off") not in ("off", False, None),
        "measure": bool(measure),
    }
    out = []
    for group in table(name)["groups"]:
        if not when[group["when"]]:
            continue
        for item in items[group["repeat"]]:
            for c in group["columns"]:
                if dims in c["dims"]:
                    out += [(n, c) for n in _expand(c, dims, item)]
    return out


def columns(name, dims, scene=None):
    """A table's column names in a run (expanded)."""
    return [n for n, _ in expanded(name, dims, scene)]


def unit(name, column, dims=2, scene=None):
    """A column's unit ('-' for none)."""
    for n, c in expanded(name, dims, scene):
        if n == column:
            u = c["unit"].split("|")
            return u[0] if len(u) == 1 or dims == 2 else u[1]
    raise KeyError(f"{name} has no column {column!r} in {dims}-D")
