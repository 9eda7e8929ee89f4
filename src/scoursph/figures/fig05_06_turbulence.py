"""Figs. 5 and 6: profiles of U', W' and K / U_c^2 against Z / z_s at several x / x_s."""
import numpy as np

from .style import figure

QUANTITIES = {"U_prime": "U' = std(u) / U_c [-]", "W_prime": "W' = std(w) / U_c [-]",
              "K_norm": "K / U_c^2 [-]"}


def in_the_flow(stats):
    """Probes with any motion (a probe inside the frozen bed records u = w = 0 exactly)."""
    moving = (np.abs(stats["U"].values) + stats["U_prime"].values + stats["W_prime"].values) > 0
    return stats.isel(probe=np.nonzero(moving & np.isfinite(stats["U_prime"].values))[0])


def plot_profiles(stats, quantities, params: dict, x_label: str):
    """stats: U_prime, W_prime, K_norm on dim probe with coords x_over_xs, Z_over_zs."""
    fig, axes = figure(params, cols=len(quantities), height_in=3.6, sharey=True)
    stats = in_the_flow(stats)
    stations = np.unique(np.round(stats["x_over_xs"].values, 3))
    for ax, name, letter in zip(axes[0], quantities, "abc"):
        for k, station in enumerate(stations):
            column = stats.isel(probe=np.nonzero(
                np.isclose(np.round(stats["x_over_xs"].values, 3), station))[0])
            order = np.argsort(column["Z_over_zs"].values)
            ax.plot(column[name].values[order], column["Z_over_zs"].values[order], "o-", ms=2.5,
                    lw=0.9, color=f"C{k % 10}", label=f"{x_label} = {station:g}")
        ax.set(xlabel=QUANTITIES[name], title=f"({letter})" if len(quantities) > 1 else "")
    axes[0, 0].set_ylabel("Z / z_s [-] (Z from the original bed)")
    axes[0, -1].legend(fontsize=6.5, loc="best")
    return fig


def plot_turbulence(stats, quantities, params: dict):
    """plot_profiles, or a figure that says the run recorded no probes."""
    if "U_prime" not in stats or stats.sizes.get("probe", 0) == 0:
        fig, axes = figure(params, height_in=2.0)
        axes[0, 0].text(0.5, 0.5, stats.attrs.get("note", "no probe statistics"),
                        ha="center", va="center", transform=axes[0, 0].transAxes)
        axes[0, 0].set_axis_off()
        return fig
    x_label = "x / x_s" if stats.attrs.get("scaling", "").startswith("simulated") else "x [m]"
    fig = plot_profiles(stats, quantities, params, x_label)
    fig.suptitle(f"probe record t = {stats.attrs.get('t_from', float('nan')):.2f}-"
                 f"{stats.attrs.get('t_to', float('nan')):.2f} s, "
                 f"{stats.attrs.get('samples', '?')} samples", fontsize=8)
    return fig
