"""Fig. 13: maximum scour depth z_s(t) and scour length l_s(t), with the three phases marked."""
from .style import figure

PHASE_SHADES = {"I": "#d9e8f5", "II": "#f6e3c5", "III": "#dcefd9"}
PHASE_NAMES = {"I": "phase I (B-jump)", "II": "phase II (transition)",
               "III": "phase III (wave jump)"}


def plot_scour_evolution(scour, phases: dict, params: dict, table1_zs: float | None = None):
    """scour: DataFrame indexed by t [s] with max_depth, length [m]; phases: name -> (t0, t1)."""
    fig, axes = figure(params, rows=2, height_in=2.3, sharex=True)
    top, bottom = axes[0, 0], axes[1, 0]
    for ax in (top, bottom):
        for name, (t0, t1) in phases.items():
            if t1 <= t0:
                continue
            ax.axvspan(t0, t1, color=PHASE_SHADES[name], zorder=0,
                       label=PHASE_NAMES[name] if ax is top else None)
    top.plot(scour.index, scour["max_depth"], "C0.-", ms=3, label="z_s (simulated)")
    if table1_zs is not None:
        top.axhline(table1_zs, color="k", ls="--", lw=0.8,
                    label=f"measured equilibrium z_s = {table1_zs} m (Table 1)")
    top.set(ylabel="maximum scour depth z_s [m]", title="(a) maximum vertical scour depth")
    top.legend(fontsize=7, loc="lower right")
    bottom.plot(scour.index, scour["length"], "C1.-", ms=3, label="l_s (simulated)")
    bottom.set(xlabel="t [s]", ylabel="scour length l_s [m]",
               title="(b) maximum horizontal scour extent")
    bottom.legend(fontsize=7, loc="lower right")
    return fig
