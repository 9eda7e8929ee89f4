"""Instantaneous (or time-averaged) velocity field with streamlines and the free surface."""
import numpy as np
import xarray as xr

from .style import add_provenance, plt


def plot_flow_field(grid: xr.Dataset, surface: xr.DataArray, path, title: str, scene: str,
                    config: str, particles=None, metadata=None) -> None:
    """grid: u, w [m/s] on (z, x) with coords x, z [m]; surface: z_s(x) [m]; particles: optional
    (x, z) of wall particles drawn in grey; metadata: PNG text chunks (the provenance)."""
    x, z = grid["x"].values, grid["z"].values
    u, w = grid["u"].values, grid["w"].values
    speed = np.hypot(u, w)
    fig, ax = plt.subplots(figsize=(10, 4.2))
    if particles is not None:
        ax.scatter(particles[0], particles[1], s=1.5, c="0.6", lw=0)
    image = ax.pcolormesh(x, z, speed, shading="auto", cmap="viridis")
    fig.colorbar(image, ax=ax, label="|V| [m/s]")
    ax.streamplot(x, z, np.nan_to_num(u), np.nan_to_num(w), density=1.4, color="w",
                  linewidth=0.5, arrowsize=0.6)
    ax.plot(surface["x"], surface.values, "r-", lw=1.2, label="free surface (water fraction 0.5)")
    ax.set(xlabel="x [m]", ylabel="z [m]", title=title, aspect="equal")
    ax.legend(loc="upper right", fontsize=7)
    add_provenance(fig, scene, config)
    fig.tight_layout(rect=(0, 0.03, 1, 1))
    fig.savefig(path, metadata=metadata)
    plt.close(fig)
