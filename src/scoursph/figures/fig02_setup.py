"""Fig. 2: geometrical set-up and initial conditions of the T21 scene (particles at t = 0)."""
import numpy as np

from ..sph.state import KIND_WALL, PHASE_SEDIMENT
from .style import figure


def plot_setup(columns: dict, scene_config: dict, params: dict):
    """columns: x, z [m], u [m/s], kind, phase of every particle at t = 0 (scene.initial)."""
    fig, axes = figure(params, height_in=3.6)
    ax = axes[0, 0]
    x, z, kind, phase = (columns[k] for k in ("x", "z", "kind", "phase"))
    size = max(0.3, 2.0e4 * scene_config["resolution"]["dx"] ** 2)
    wall = kind == KIND_WALL
    sand = ~wall & (phase == PHASE_SEDIMENT)
    water = ~wall & ~sand
    ax.scatter(x[wall], z[wall], s=size, c=params.get("wall_colour", "0.45"), lw=0,
               label="rigid walls (sill, bottom, end sill)")
    ax.scatter(x[sand], z[sand], s=size, c=params.get("sediment_colour", "#e8c547"), lw=0,
               label="sand bed (d50 = 1.8 mm)")
    ax.scatter(x[water], z[water], s=size, c=params.get("water_colour", "#1f63b4"), lw=0,
               label="water")
    for inflow in scene_config.get("inflow", []):
        top = inflow["bed"] + inflow["depth"]
        ax.annotate("", (inflow["x"] + 0.1, top + 0.03), (inflow["x"], top + 0.03),
                    arrowprops={"arrowstyle": "->", "color": "k"})
        ax.text(inflow["x"], top + 0.05,
                f"inflow: h1 = {inflow['depth']:.3f} m\nU_c = {inflow['velocity']:.3f} m/s",
                fontsize=7)
    for outflow in scene_config.get("outflow", []):
        top = outflow["bed"] + outflow["depth"]
        ax.axvline(outflow["x"], color="0.3", ls=":", lw=0.8)
        ax.text(outflow["x"] - 0.01, top + 0.05, f"outlet holds\nh2 = {outflow['depth']:.3f} m",
                fontsize=7, ha="right")
    sand_top = np.max(z[sand]) if sand.any() else np.nan
    sand_bottom = np.min(z[sand]) if sand.any() else np.nan
    if sand.any():
        ax.annotate("", (0.9, sand_bottom), (0.9, sand_top), arrowprops={"arrowstyle": "<->"})
        ax.text(0.91, 0.5 * (sand_top + sand_bottom),
                f"sand {sand_top - sand_bottom + scene_config['resolution']['dx']:.2f} m",
                fontsize=7, va="center")
    ax.set(xlabel="x [m] (from the sill's downstream face)", ylabel="z [m] (from the crest)",
           aspect="equal", ylim=(float(z.min()) - 0.02, float(z.max()) + 0.17),
           title="T21 set-up and initial conditions (t = 0)")
    ax.legend(fontsize=7, loc="upper center", bbox_to_anchor=(0.5, -0.22), markerscale=4, ncol=3)
    return fig
