"""Fig. 4: time-mean velocity vectors in the scour hole with the simulated bed profile."""
import numpy as np

from .field_maps import draw_bed_and_surface, window_of
from .style import figure


def plot_velocity_hole(flow, bed_profile, params: dict, window: dict, measured_bed=None):
    """flow: mean_u, mean_w [m/s], mean_fraction_sediment, mean_surface on (z, x); bed_profile:
    z_b(x) [m] at equilibrium; measured_bed: DataFrame x_m, z_b_m or None."""
    fig, axes = figure(params, height_in=3.6)
    ax = axes[0, 0]
    part = window_of(flow, window)
    every = int(params.get("arrow_every", 1))
    u = part["mean_u"].values[::every, ::every]
    w = part["mean_w"].values[::every, ::every]
    x, z = np.meshgrid(part["x"].values[::every], part["z"].values[::every])
    speed = np.hypot(u, w)
    arrows = ax.quiver(x, z, u, w, speed, cmap="viridis", scale=params.get("arrow_scale", 8.0),
                       scale_units="width", width=0.0025)
    fig.colorbar(arrows, ax=ax, label="|V_xz| [m/s]", shrink=0.9)
    ax.quiverkey(arrows, 0.05, 0.93, 0.5, "0.5 m/s", labelpos="E", coordinates="axes",
                 fontproperties={"size": 7})
    draw_bed_and_surface(ax, part["mean_fraction_sediment"])
    ax.plot(bed_profile["x"], bed_profile.values, "o", ms=2, color="C0",
            label="simulated bed profile")
    if measured_bed is not None:
        ax.plot(measured_bed["x_m"], measured_bed["z_b_m"], "ko", ms=2.5,
                label="measured bed (data/measurements)")
    ax.set(xlabel="x [m] (from the sill)", ylabel="z [m]", aspect="equal",
           xlim=(window["x_min"], window["x_max"]), ylim=(window["z_min"], window["z_max"]),
           title=f"time-mean velocity, t = {flow.attrs['mean_from_s']:.2f}-"
                 f"{flow.attrs['mean_to_s']:.2f} s ({flow.attrs['mean_snapshots']} snapshots)")
    ax.legend(fontsize=7, loc="lower right")
    ax.grid(False)
    return fig
