"""Fig. 11: regions of B-jump and wave jump in the (Fr1, h2/h1) plane.

With params["drop_step_ratio"] = s/h1 of the sweep's drop, the momentum limits of a jump at an
abrupt drop (scoursph.post.drop_regimes: Y_A, below which the jump leaves the drop for the
lower floor, and Y_B, above which the roller covers the drop) are drawn for reference.
"""
import numpy as np

from ..post.drop_regimes import drop_limits
from ..post.regime import REGIME_AXES
from .style import figure

MARKERS = {"B-jump": ("s", "C0"), "wave jump": ("o", "C3"), "undetermined": ("x", "0.5")}


def plot_regime(points, boundary, path, params: dict):
    """points: DataFrame Fr1, depth_ratio (and Fr1_imposed, depth_ratio_imposed), label (the
    sweep); boundary: {a, b, wave_side} of h2/h1 = a + b ln Fr1 or None, fitted in
    params["axes"] ("imposed" or "measured", the sweep's columns drawn); path: DataFrame Fr1,
    depth_ratio indexed by t [s] (T21, measured over the crest)."""
    fig, axes = figure(params, height_in=4.0)
    ax = axes[0, 0]
    axes_name = params.get("axes", "measured")
    froude_column, ratio_column = REGIME_AXES[axes_name]
    sweep_name = "sweep (imposed Fr1, h2/h1)" if axes_name == "imposed" else "sweep"
    for label, (marker, colour) in MARKERS.items():
        part = points[points["label"] == label]
        if len(part):
            ax.scatter(part[froude_column], part[ratio_column], marker=marker, c=colour, s=36,
                       label=f"{sweep_name}: {label} ({len(part)})", zorder=3)
    valid = path.dropna(subset=["Fr1", "depth_ratio"])
    if len(valid):
        line = ax.scatter(valid["Fr1"], valid["depth_ratio"], c=valid.index, cmap="viridis",
                          s=8, zorder=2, label="T21 run over time")
        ax.plot(valid["Fr1"], valid["depth_ratio"], "-", color="0.6", lw=0.6, zorder=1)
        fig.colorbar(line, ax=ax, label="t [s] (T21 run)")
    froude = np.concatenate([points[froude_column].dropna().values, valid["Fr1"].values])
    data_limits = ax.get_ylim()
    if boundary is not None and froude.size:
        span = np.linspace(max(froude.min() * 0.9, 1e-3), froude.max() * 1.1, 100)
        ax.plot(span, boundary["a"] + boundary["b"] * np.log(span), "k--",
                label=f"boundary h2/h1 = {boundary['a']:.2f} + {boundary['b']:.2f} ln Fr1 "
                      f"(wave jumps {boundary['wave_side']})")
        ax.set_ylim(data_limits)          # the axes show the points, not the whole line
    else:
        ax.text(0.02, 0.02, "no boundary: the sweep found fewer than 2 points of one jump type",
                transform=ax.transAxes, fontsize=7)
    step_ratio = params.get("drop_step_ratio")
    if step_ratio is not None and froude.size:
        span = np.linspace(max(1.0, froude.min() * 0.9), max(froude.max() * 1.1, 1.5), 60)
        lower, upper = drop_limits(span, step_ratio)
        ax.plot(span, lower, ":", color="0.3", lw=1,
                label=f"Y_A, drop momentum limit (S = {step_ratio:.2f}; Moore & Morgan 1959)")
        ax.plot(span, upper, "-.", color="0.3", lw=1, label="Y_B, drop momentum limit")
    ax.set(xlabel="Fr1 = U1 / sqrt(g h1) [-] (over the crest)",
           ylabel="h2 / h1 [-] (h2 over the downstream bed)",
           title="regions of occurrence of each jump type")
    ax.legend(fontsize=6.5, loc="upper center", bbox_to_anchor=(0.5, -0.21), ncol=2, frameon=False)
    return fig
