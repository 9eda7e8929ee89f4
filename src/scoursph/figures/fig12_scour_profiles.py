"""Fig. 12: scour (bed) profiles z_b(x) at several times, over the original bed."""
import numpy as np
from matplotlib import colormaps

from .style import figure


def plot_scour_profiles(bed, times, params: dict):
    """bed: z_b(time, x) [m] (attrs z_ref, x_origin); times [s]: the profiles drawn (nearest
    record times)."""
    fig, axes = figure(params, height_in=3.4)
    ax = axes[0, 0]
    record = np.asarray(bed["time"].values)
    chosen = sorted({float(record[np.argmin(np.abs(record - t))]) for t in times})
    cmap = colormaps["viridis"]
    x = bed["x"].values - bed.attrs.get("x_origin", 0.0)
    for k, t in enumerate(chosen):
        ax.plot(x, bed.sel(time=t).values, color=cmap(k / max(1, len(chosen) - 1)),
                label=f"t = {t:.3g} s")
    ax.axhline(bed.attrs.get("z_ref", 0.0), color="k", ls="--", lw=0.8, label="original bed")
    ax.set(xlabel="x [m] (from the sill)", ylabel="bed elevation z_b [m]",
           title="scour profiles (sediment fraction 0.5)")
    ax.legend(fontsize=7, ncol=2)
    return fig
