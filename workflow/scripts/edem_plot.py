"""Drawing EDEM runs to scale: elements as circles of their own radius, pore-springs
as lines, each CDE in its own colour, the model turned so that gravity points down
(a level model under tilted gravity is drawn on its slope)."""

import math
import sys
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
import pandas as pd  # noqa: E402
from matplotlib.collections import EllipseCollection, LineCollection  # noqa: E402


# The run reader lives in python/ (for users and for these scripts alike).
sys.path.insert(0, str(Path(__file__).resolve().parents[2] / "python"))
import edem_run  # noqa: E402


class Run(edem_run.Run):
    """The outputs of one `edem run` directory, as drawn: the model turned so that gravity
    points down."""

    def __init__(self, directory):
        super().__init__(directory)
        gx, gy = self.summary["gravity"]
        # Turn the drawing by -slope so that gravity points straight down.
        self.slope = math.atan2(gx, -gy) if (gx or gy) else 0.0
        c, s = math.cos(self.slope), math.sin(self.slope)
        self.turn = np.array([[c, s], [-s, c]])
        self.springs = self.bonds

    def stages(self, n):
        """n frame times spread evenly over the run, first and last included."""
        t = self.times()
        if len(t) <= n:
            return list(t)
        return [t[round(k * (len(t) - 1) / (n - 1))] for k in range(n)]

    def state(self, t):
        f = self.frames[np.isclose(self.frames["time"], t)]
        return f.merge(self.elements, on="id", how="left")

    def intact_springs(self, t):
        return self.intact_bonds(t)

    def xy(self, points):
        return np.asarray(points, dtype=float) @ self.turn.T


CDE_COLOURS = plt.get_cmap("tab20").colors


def element_colours(state, colour_by):
    if colour_by == "body":
        return [
            "0.35" if w else CDE_COLOURS[int(b) % 20]
            for w, b in zip(state["wall"], state["body"])
        ]
    return [
        "0.35" if w else ("0.8" if c < 0 else CDE_COLOURS[int(c) % 20])
        for w, c in zip(state["wall"], state["cde"])
    ]


def draw_planar_walls(ax, run, extent):
    (x0, x1), (y0, y1) = extent
    centre = np.array([(x0 + x1) / 2, (y0 + y1) / 2])
    reach = 2 * math.hypot(x1 - x0, y1 - y0)
    inverse = run.turn.T  # drawing frame -> model frame
    for w in run.summary.get("planar_wall_geometry", []):
        if w["type"] == "plane":
            p, n = np.array(w["point"]), np.array(w["normal"])
            along = np.array([-n[1], n[0]])
            c_model = inverse @ centre
            foot = p + along * np.dot(c_model - p, along)
            ends = [foot - reach * along, foot + reach * along]
        else:
            ends = [np.array(w["from"]), np.array(w["to"])]
        a, b = run.xy(ends)
        ax.plot([a[0], b[0]], [a[1], b[1]], color="0.2", lw=2.5, solid_capstyle="butt")


def draw(ax, run, t, colour_by="cde", springs="none", speed_range=None, title=True):
    """Draw the model at frame time t. springs: none | inside | kinds (inside solid,
    between dashed red). colour_by: cde | body | speed. Returns the speed mappable."""
    state = run.state(t)
    xy = run.xy(state[["x", "y"]].to_numpy())
    r = state["r"].to_numpy()
    mappable = None
    if colour_by == "speed":
        speed = np.hypot(state["vx"], state["vy"]).to_numpy()
        lo, hi = speed_range or (0.0, max(float(speed.max()), 1e-9))
        colours = plt.get_cmap("viridis")((speed - lo) / max(hi - lo, 1e-12))
        colours[state["wall"].to_numpy() == 1] = (0.35, 0.35, 0.35, 1.0)
        mappable = plt.cm.ScalarMappable(norm=plt.Normalize(lo, hi), cmap="viridis")
    else:
        colours = element_colours(state, colour_by)
    ax.add_collection(
        EllipseCollection(
            2 * r, 2 * r, np.zeros_like(r), units="xy", offsets=xy,
            offset_transform=ax.transData, facecolors=colours, edgecolors="k", linewidths=0.3,
        )
    )
    if springs != "none" and len(run.springs):
        where = dict(zip(state["id"], map(tuple, xy)))
        intact = run.intact_springs(t)
        for inside, style in ((1, dict(colors="k", linewidths=1.0)),
                              (0, dict(colors="tab:red", linewidths=0.8, linestyles="--"))):
            if springs == "inside" and not inside:
                continue
            part = intact[intact["inside_cde"] == inside]
            segs = [(where[a], where[b]) for a, b in zip(part["id_i"], part["id_j"])
                    if a in where and b in where]
            if segs:
                ax.add_collection(LineCollection(segs, **style))
    # Frame the moving elements (walls and planar walls are clipped by the frame).
    mobile = state["wall"].to_numpy() == 0
    framed = xy[mobile] if mobile.any() else xy
    pad = 3 * float(r[mobile].max() if mobile.any() else r.max())
    extent = ((framed[:, 0].min() - pad, framed[:, 0].max() + pad),
              (framed[:, 1].min() - pad, framed[:, 1].max() + pad))
    draw_planar_walls(ax, run, extent)
    ax.set_xlim(*extent[0])
    ax.set_ylim(*extent[1])
    ax.set_aspect("equal")
    ax.set_xticks([])
    ax.set_yticks([])
    if title:
        ax.set_title(f"t = {t:.2f} s", fontsize=9)
    return mappable


def common_extent(axes):
    """Give every panel the union of their limits (same scale across stages)."""
    xs = [ax.get_xlim() for ax in axes]
    ys = [ax.get_ylim() for ax in axes]
    x = (min(a for a, _ in xs), max(b for _, b in xs))
    y = (min(a for a, _ in ys), max(b for _, b in ys))
    for ax in axes:
        ax.set_xlim(*x)
        ax.set_ylim(*y)


def save(fig, outputs):
    for path in outputs:
        Path(path).parent.mkdir(parents=True, exist_ok=True)
        fig.savefig(path, dpi=150, bbox_inches="tight", metadata={"CreationDate": None} if str(path).endswith(".pdf") else {"Software": None})
    plt.close(fig)
