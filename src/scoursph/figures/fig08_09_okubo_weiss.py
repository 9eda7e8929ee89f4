"""Figs. 8 and 9: vorticity (Eq. 8) and W / W0 (Eq. 9, W0 = 0.2 sigma_W) at one instant."""
from .field_maps import draw_bed_and_surface, field_panel, window_of
from .style import figure


def plot_okubo_weiss(flow, instant: str, params: dict, window: dict):
    """flow: omega [1/s], W_over_W0 [-], W0 [1/s^2], fraction_sediment, surface per instant."""
    snap = window_of(flow.sel(instant=instant), window)
    fig, axes = figure(params, rows=2, height_in=2.6)
    t = float(snap["time"])
    field_panel(fig, axes[0, 0], snap["omega"], params.get("cmap_vorticity", "RdBu_r"),
                params.get("omega_limit", 30.0), "omega [1/s] (> 0 clockwise)",
                f"(a) vorticity, t = {t:.2f} s")
    field_panel(fig, axes[1, 0], snap["W_over_W0"], params.get("cmap_okubo_weiss", "PuOr_r"),
                params.get("w_limit", 5.0), "W / W0 [-] (< 0 vortex, > 0 strain)",
                f"(b) Okubo-Weiss W / W0, W0 = 0.2 sigma_W = {float(snap['W0']):.3g} 1/s^2")
    for ax in axes[:, 0]:
        draw_bed_and_surface(ax, snap["fraction_sediment"], snap["surface"])
        ax.set(xlim=(window["x_min"], window["x_max"]), ylim=(window["z_min"], window["z_max"]))
    return fig
