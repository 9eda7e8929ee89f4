"""Fig. 7: instantaneous vorticity (Eq. 8) with streamlines at the two instants."""
import numpy as np

from .field_maps import draw_bed_and_surface, field_panel, window_of
from .style import figure


def plot_vorticity_streamlines(flow, params: dict, window: dict):
    """flow: omega [1/s], u, w [m/s], fraction_sediment, surface on (instant, z, x)."""
    fig, axes = figure(params, rows=flow.sizes["instant"], height_in=2.6)
    for ax, instant, letter in zip(axes[:, 0], flow["instant"].values, "ab"):
        snap = window_of(flow.sel(instant=instant), window)
        field_panel(fig, ax, snap["omega"], params.get("cmap_vorticity", "RdBu_r"),
                    params.get("omega_limit", 30.0), "omega [1/s] (> 0 clockwise)",
                    f"({letter}) t = {float(snap['time']):.2f} s")
        ax.streamplot(snap["x"].values, snap["z"].values, np.ma.masked_invalid(snap["u"].values),
                      np.ma.masked_invalid(snap["w"].values), color="k", linewidth=0.4,
                      arrowsize=0.5, density=params.get("streamline_density", 1.2))
        draw_bed_and_surface(ax, snap["fraction_sediment"], snap["surface"])
        ax.set(xlim=(window["x_min"], window["x_max"]), ylim=(window["z_min"], window["z_max"]))
    return fig
