"""Fig. 3: particle snapshots at several times, water blue and sediment yellow."""
import numpy as np

from ..sph.state import KIND_WALL, PHASE_SEDIMENT
from .style import figure


def plot_snapshots(snapshots, params: dict, window=None):
    """snapshots: particle Datasets (scoursph.io.read_snapshot) in time order; window
    (x_min, x_max, z_min, z_max) [m] or None for all particles."""
    rows = len(snapshots)
    if window is None:
        pad = 2.0 * snapshots[0].attrs.get("dx", 0.01)
        window = (min(float(s["x"].min()) for s in snapshots) - pad,
                  max(float(s["x"].max()) for s in snapshots) + pad,
                  min(float(s["z"].min()) for s in snapshots) - pad,
                  max(float(s["z"].max()) for s in snapshots) + pad)
    aspect = (window[3] - window[2]) / (window[1] - window[0])
    panel = 0.8 * params.get("width_in", 7.0) * aspect + 0.35   # equal axes fill the width
    fig, axes = figure(params, rows=rows, height_in=panel, sharex=True, sharey=True)
    for ax, snap in zip(axes[:, 0], snapshots):
        kind, phase = snap["kind"].values, snap["phase"].values
        x, z = snap["x"].values, snap["z"].values
        wall = kind == KIND_WALL
        sand = ~wall & (phase == PHASE_SEDIMENT)
        size = params.get("marker_size", 1.5)
        for mask, colour in ((wall, params.get("wall_colour", "0.45")),
                             (~wall & ~sand, params.get("water_colour", "#1f63b4")),
                             (sand, params.get("sediment_colour", "#e8c547"))):
            ax.scatter(x[mask], z[mask], s=size, c=colour, lw=0, rasterized=True)
        ax.text(0.01, 0.9, f"t = {snap.attrs['time']:.2f} s", transform=ax.transAxes,
                fontsize=8, va="top", bbox={"fc": "w", "ec": "none", "alpha": 0.8})
        ax.set(ylabel="z [m]", aspect="equal", xlim=window[:2], ylim=window[2:])
        ax.grid(False)
    axes[-1, 0].set_xlabel("x [m]")
    axes[0, 0].set_title("water (blue) and granular (yellow) phases")
    return fig


def nearest_indices(times, wanted) -> list[int]:
    """Indices of the snapshot nearest each wanted time [s], each index once, in time order."""
    times = np.asarray(times)
    return sorted({int(np.argmin(np.abs(times - t))) for t in wanted})
