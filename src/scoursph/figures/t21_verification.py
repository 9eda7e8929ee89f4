"""Verification plot of a T21 run: z_s(t) and l_s(t), and the bed profile at several times
over the initial bed, with Table 1's measured equilibrium depth for scale."""
import numpy as np

from .style import add_provenance, plt

MEASURED_Z_S = 0.084     # [m] Table 1, T21


def plot_t21_verification(runs: dict, times, provenance: dict):
    """runs: label -> (scour DataFrame, bed DataArray z_b(time, x)); times [s] of the profiles
    (of the first run). Returns the figure."""
    fig, (ax_depth, ax_length, ax_bed) = plt.subplots(3, 1, figsize=(7.0, 8.2))
    for k, (label, (scour, bed)) in enumerate(runs.items()):
        ax_depth.plot(scour.index, scour["max_depth"], color=f"C{k}", lw=1, label=label)
        ax_length.plot(scour.index, scour["length"], color=f"C{k}", lw=1, label=label)
    ax_depth.axhline(MEASURED_Z_S, color="k", ls="--", lw=0.8,
                     label="measured equilibrium z_s = 0.084 m (Table 1)")
    ax_depth.set(xlabel="t [s]", ylabel="maximum scour depth z_s [m]")
    ax_length.set(xlabel="t [s]", ylabel="scour length l_s [m]")
    label, (_, bed) = next(iter(runs.items()))
    ax_bed.plot(bed["x"], bed.isel(time=0), color="0.3", lw=1.5, ls=":",
                label=f"initial bed (t = {float(bed['time'][0]):.0f} s)")
    colours = plt.cm.viridis(np.linspace(0.1, 0.9, len(times)))
    for colour, t in zip(colours, times):
        profile = bed.sel(time=t, method="nearest")
        ax_bed.plot(bed["x"], profile, color=colour, lw=1,
                    label=f"t = {float(profile['time']):.0f} s")
    ax_bed.axhline(-MEASURED_Z_S, color="k", ls="--", lw=0.8, label="measured -z_s")
    ax_bed.set(xlabel="x from the sill face [m]", ylabel="bed elevation z_b [m]",
               title=f"bed profiles, {label}")
    for ax in (ax_depth, ax_length, ax_bed):
        ax.legend(fontsize=7, ncol=2)
    fig.tight_layout(rect=(0, 0.03, 1, 1))
    add_provenance(fig, provenance["scene"], provenance["config"], provenance.get("note", ""))
    return fig
