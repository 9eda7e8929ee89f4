"""Sensitivity of the T21 run: z_s(t) and the final bed profile of every variant that exists."""
from .style import figure


def plot_sensitivity(variants: dict, params: dict, table1_zs: float | None = None):
    """variants: name -> (scour DataFrame indexed by t [s] with max_depth [m], bed z_b(time, x))."""
    fig, axes = figure(params, rows=2, height_in=2.6)
    top, bottom = axes[0, 0], axes[1, 0]
    for k, (name, (scour, bed)) in enumerate(variants.items()):
        colour = f"C{k % 10}"
        top.plot(scour.index, scour["max_depth"], ".-", ms=3, color=colour, label=name)
        if bed.sizes.get("time", 0):
            last = bed.isel(time=-1)
            bottom.plot(bed["x"].values - bed.attrs.get("x_origin", 0.0), last.values,
                        color=colour, label=f"{name}, t = {float(last['time']):.1f} s")
    if table1_zs is not None:
        top.axhline(table1_zs, color="k", ls="--", lw=0.8, label="Table 1 z_s (measured)")
    top.set(xlabel="t [s]", ylabel="z_s [m]", title="maximum scour depth")
    bottom.axhline(0.0, color="k", ls=":", lw=0.8)
    bottom.set(xlabel="x [m] (from the sill)", ylabel="z_b [m]", title="final bed profile")
    top.legend(fontsize=7, ncol=2)
    bottom.legend(fontsize=7, ncol=2)
    return fig
