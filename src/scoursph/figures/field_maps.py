"""Shared drawing of gridded fields (Figs. 4, 7-10): a colour map over the scour-hole window,
the bed (sediment fraction 0.5) in yellow-brown and the free surface as a line."""
import numpy as np


def window_of(ds, window: dict):
    """ds restricted to the window {x_min, x_max, z_min, z_max} [m]."""
    return ds.sel(x=slice(window["x_min"], window["x_max"]),
                  z=slice(window["z_min"], window["z_max"]))


def draw_bed_and_surface(ax, fraction_sediment, surface=None, colour="#b8860b"):
    x, z = fraction_sediment["x"].values, fraction_sediment["z"].values
    sand = np.nan_to_num(fraction_sediment.values)
    if sand.max() >= 0.5:
        ax.contourf(x, z, sand, levels=[0.5, 10.0], colors=[colour], alpha=0.55)
        ax.contour(x, z, sand, levels=[0.5], colors=[colour], linewidths=1.0)
    if surface is not None:
        ax.plot(surface["x"], surface.values, color="0.2", lw=0.9)


def field_panel(fig, ax, field, cmap: str, limit: float, label: str, title: str):
    """Colour map of ``field`` (dims z, x) symmetric about 0 within +-limit."""
    image = ax.pcolormesh(field["x"], field["z"], field.values, cmap=cmap, vmin=-limit,
                          vmax=limit, shading="auto", rasterized=True)
    fig.colorbar(image, ax=ax, label=label, shrink=0.9)
    ax.set(xlabel="x [m]", ylabel="z [m]", title=title, aspect="equal")
    ax.grid(False)
    return image
