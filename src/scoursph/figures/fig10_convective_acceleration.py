"""Fig. 10: surface-parallel convective acceleration U_s dU_s/ds (Eq. 10) at equilibrium."""
from .field_maps import draw_bed_and_surface, field_panel, window_of
from .style import figure


def plot_convective_acceleration(flow, params: dict, window: dict):
    """flow: convective_term [m/s^2], fraction_sediment, surface per instant; mean_surface."""
    snap = window_of(flow.sel(instant="equilibrium"), window)
    fig, axes = figure(params, height_in=3.2)
    ax = axes[0, 0]
    field_panel(fig, ax, snap["convective_term"], params.get("cmap_acceleration", "RdBu_r"),
                params.get("limit", 5.0), "U_s dU_s/ds [m/s^2] (< 0 deceleration)",
                f"surface-parallel convective acceleration, t = {float(snap['time']):.2f} s")
    draw_bed_and_surface(ax, snap["fraction_sediment"], snap["surface"])
    ax.plot(flow["x"], flow["mean_surface"], "k--", lw=0.8, label="mean free surface (theta)")
    ax.set(xlim=(window["x_min"], window["x_max"]), ylim=(window["z_min"], window["z_max"]))
    ax.legend(fontsize=7, loc="lower right")
    return fig
