"""What a laboratory run (configs/scenes/lab_*.yaml) measured: its stress-strain curve and
the macroscopic properties a rock or soil laboratory reports.

    from edem.run import Run
    from edem.lab import curve, properties

    run = Run("results/laboratory/lab_biaxial/seed=1")
    c = curve(run)                 # axial strain, deviator, lateral strain, cracks, ...
    properties(run)                # E, nu, peak, strain at peak, residual, cracks, angle, I

Conventions: compression positive, strains from the walls (series.csv's strain_axial and
strain_lateral*) or, where no wall is across the specimen (UCS), fitted to the elements
(fit_strain_xx). The axial stress is the top platen's; the lateral one the servos' (0 in
UCS). The Brazilian test (a `diametral` strain) reports sigma_t = 2 F / (pi D t) at the
largest load before its disk splits instead of a deviator. Only pandas and numpy are needed.
"""

import math

import numpy as np
import pandas as pd

from . import outputs

# The break modes (breaks.csv's mode, series.csv's cracks_MODE), as the solver names them.
MODES = tuple(outputs.break_modes())


def _lateral_walls(series):
    return [c[: -len("_stress")] for c in series.columns
            if c.endswith("_stress") and not c.startswith(("top", "bottom", "stress"))]


def curve(run):
    """One row per series sample: axial strain and stress, lateral stress (the mean of the
    servo walls'), deviator q, lateral and volumetric strain, cracks by mode and in all."""
    s = run.series
    if not any(k in s for k in ("strain_axial", "strain_diametral")):
        raise ValueError(f"{run.directory}: not a laboratory test (its series has no "
                         "strain_axial or strain_diametral: give the scene `measure.strains` "
                         "with an `axial` or `diametral` pair of moving walls)")
    out = pd.DataFrame({"time": s["time"]})
    lateral = _lateral_walls(s)
    brazilian = "strain_diametral" in s
    out["axial_strain"] = s["strain_diametral" if brazilian else "strain_axial"]
    out["axial_stress"] = s["top_stress"]
    # The Brazilian disk starts clear of its platens: the load it carries across is the
    # smaller of the two platens' forces (the top one alone also pushes it across the gap).
    out["force"] = (np.minimum(s["top_force"], s["bottom_force"]) if brazilian and "bottom_force" in s
                    else s["top_force"])
    out["lateral_stress"] = s[[f"{w}_stress" for w in lateral]].mean(axis=1) if lateral else 0.0
    out["deviator"] = out["axial_stress"] - out["lateral_stress"]
    strains = [c for c in s.columns if c.startswith("strain_lateral")]
    dim = 3 if "stress_zz" in s else 2
    if strains:
        out["lateral_strain"] = s[strains].mean(axis=1)
    else:
        out["lateral_strain"] = s["fit_strain_xx"] if dim == 2 else 0.5 * (
            s["fit_strain_xx"] + s["fit_strain_yy"])
    out["volumetric_strain"] = out["axial_strain"] + (dim - 1) * out["lateral_strain"]
    for m in MODES:
        out[f"cracks_{m}"] = s[f"cracks_{m}"]
    out["cracks"] = s[[f"cracks_{m}" for m in MODES]].sum(axis=1)
    return out


def _first_peak(y, drop=0.2):
    """The Brazilian test's peak: the largest load before the disk splits, which is the
    first time the load falls by `drop` of its largest so far (once it has passed a
    twentieth of its largest); and whether it split. A
    disk that does not split within the run gives its largest load (split False): past
    the first cracks, Table 4's medium may go on carrying load as an aggregate of its
    blocks."""
    y = np.asarray(y, dtype=float)
    # From where the load passes a twentieth of its largest: before, the platens are still
    # closing the gap the packing left, and the load is the noise of first contacts.
    start = int(np.argmax(y > 0.05 * y.max())) if len(y) and y.max() > 0 else 0
    best = start
    for k in range(start, len(y)):
        if y[k] > y[best]:
            best = k
        elif y[best] > 0 and y[k] < (1 - drop) * y[best]:
            return best, True
    return best, False


def failure_plane(run, since=None):
    """The angle (degrees from the horizontal, in [0, 180)) of the line the pore-springs
    broken after `since` (the peak: where failure localises) lie along, by the principal
    axis of their places (2-D; in 3-D the x-z projection), and the ratio of the cloud's
    principal spreads. A ratio below 3 means no plane formed: the angle is then NaN."""
    b = run.breaks
    if since is not None:
        b = b[b["time"] > since + 1e-12]
    if len(b) < 5:
        return math.nan, math.nan
    y = b["z"] if "z" in b else b["y"]
    pts = np.column_stack([b["x"], y])
    pts = pts - pts.mean(axis=0)
    w, v = np.linalg.eigh(pts.T @ pts / len(pts))
    ratio = math.sqrt(w[1] / w[0]) if w[0] > 0 else math.inf
    angle = math.degrees(math.atan2(v[1, 1], v[0, 1])) % 180
    return (angle if ratio >= 3 else math.nan), ratio


def _specimen(run):
    """Mean diameter, density and the specimen's height and width at the start."""
    first = run.state(run.times()[0])
    specimen = first[first["wall"] == 0]
    scene = run.resolved_scene
    rho = float(next(iter(scene["materials"].values()))["rho"])
    dim = int(scene.get("dimension", 2))
    up = "z" if dim == 3 else "y"
    height = float((specimen[up] + specimen["r"]).max() - (specimen[up] - specimen["r"]).min())
    width = float((specimen["x"] + specimen["r"]).max() - (specimen["x"] - specimen["r"]).min())
    return 2 * float(specimen["r"].mean()), rho, height, width


def nu_above_bound(nu, run):
    """Whether an apparent Poisson ratio lies above the elastic bound of an isotropic
    solid (2-D plane stress: 1; 3-D: 0.5): such a ratio is the cracks' opening (or the
    specimen's bulging), not elasticity, and is flagged, not read as nu."""
    bound = 0.5 if "stress_zz" in run.series else 1.0
    return bool(nu == nu and nu > bound)


def properties(run, elastic=(0.1, 0.5), residual=0.2):
    """The macroscopic properties of a laboratory run, as a dict:
    - E: the slope of the deviator against axial strain, fitted from `elastic[0]` to
      `elastic[1]` of the peak (before it); nu: minus the slope of lateral against axial
      strain over the same range (2-D: plane stress, per metre of thickness);
      `nu_above_bound` where it exceeds the elastic bound (nu_above_bound);
    - peak: the peak deviator (the UCS at sigma_3 = 0), and its axial strain; Brazilian:
      the tensile strength 2 F / (pi D t) at the largest load before the disk splits
      (the load falls by a fifth), and whether it split within the run;
    - residual: the mean deviator over the last `residual` of the run's axial strain, if
      past the peak (NaN otherwise);
    - cracks at the peak, by mode and in all, and after it; the failure plane's angle
      from the breaks after the peak;
    - the inertial number I = strain rate x d x sqrt(rho / p) at the peak, p the mean
      stress there (2-D: (sigma_1 + sigma_3) / 2; 3-D: (sigma_1 + 2 sigma_3) / 3), d the
      mean diameter: I < 1e-3 is quasi-static;
    - the run's wall time, s (summary.json)."""
    c = curve(run)
    d, rho, height, width = _specimen(run)
    brazilian = "strain_diametral" in run.series
    q = c["force"] if brazilian else c["deviator"]
    split = None
    if brazilian:
        k, split = _first_peak(q)
    else:
        k = int(np.argmax(q.to_numpy()))
    peak = float(q.iloc[k])
    out = {"peak_strain": float(c["axial_strain"].iloc[k]), "peak_time": float(c["time"].iloc[k])}
    if brazilian:
        out["tensile_strength"] = 2 * peak / (math.pi * height * 1.0)
        out["peak_force"] = peak
        out["split"] = split
    else:
        out["peak"] = peak
    pre = c.iloc[: k + 1]
    band = pre[(q.iloc[: k + 1] >= elastic[0] * peak) & (q.iloc[: k + 1] <= elastic[1] * peak)]
    if len(band) >= 3 and not brazilian:
        slope = np.polyfit(band["axial_strain"], band["deviator"], 1)[0]
        out["E"] = float(slope)
        out["nu"] = float(-np.polyfit(band["axial_strain"], band["lateral_strain"], 1)[0])
    else:
        out["E"] = out["nu"] = math.nan
    out["nu_above_bound"] = nu_above_bound(out["nu"], run)
    strain = c["axial_strain"]
    tail = c[strain >= strain.iloc[-1] - residual * (strain.iloc[-1] - strain.iloc[0])]
    out["residual"] = float(tail["deviator"].mean()) if k < tail.index[0] and not brazilian else math.nan
    for m in MODES:
        out[f"cracks_{m}"] = int(c[f"cracks_{m}"].iloc[k])
    out["cracks"] = int(c["cracks"].iloc[k])
    out["plane_angle"], out["plane_ratio"] = failure_plane(run, since=out["peak_time"])
    out["cracks_after_peak"] = int(c["cracks"].iloc[-1] - c["cracks"].iloc[k])
    # Strain rate over the loading (the platen's speed over the height).
    t = c["time"].to_numpy()
    rate = float(np.polyfit(t, strain, 1)[0]) if len(t) > 2 else math.nan
    dim = 3 if "stress_zz" in run.series else 2
    p = (c["axial_stress"].iloc[k] + (dim - 1) * c["lateral_stress"].iloc[k]) / dim
    if brazilian:
        p = out["tensile_strength"]
    out["inertial_number"] = rate * d * math.sqrt(rho / p) if p > 0 else math.nan
    out["strain_rate"] = rate
    out["wall_seconds"] = float(run.summary.get("timing", {}).get("wall_time_s", math.nan))
    return out
