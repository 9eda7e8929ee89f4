"""Classic hydraulic jump: toe position and outlet depth over time, the time-mean water depth
against the sequent depths of the Belanger equation and, if given, the time-mean momentum
function int (p/rho + u^2) dz against its inflow value U1^2 h1 + g h1^2 / 2 (conserved across a
jump on a frictionless horizontal bed)."""
from pathlib import Path

import numpy as np
import pandas as pd

from .style import add_provenance, plt


def plot_hydraulic_jump(toe_track: pd.DataFrame, log: pd.DataFrame, centres: np.ndarray,
                        mean_depth: np.ndarray,
                        h1: float, h2_belanger: float, averaged_from: float, path: Path,
                        scene: str, config: str, mean_momentum: np.ndarray | None = None,
                        u1: float | None = None) -> None:
    """toe_track: columns t [s], toe_m [m] (scoursph.post.sequent); log: log.jsonl, whose
    outlet_depth_m is drawn if the outflow has a tailgate; mean_depth [m] and mean_momentum
    [m^3/s^2] at centres [m]: time means over t >= averaged_from [s]; u1 the inflow velocity
    [m/s] (needed with mean_momentum)."""
    panels = 3 if mean_momentum is not None else 2
    fig, axes = plt.subplots(panels, 1, figsize=(8, 3.25 * panels))
    top, bottom = axes[0], axes[1]
    top.plot(toe_track["t"], toe_track["toe_m"], "o-", ms=2, label="toe (depth > (h1 + h2) / 2)")
    top.set(xlabel="t [s]", ylabel="toe position x [m]", title="jump toe")
    lines = top.get_legend_handles_labels()[0]
    if "outlet_depth_m" in log:
        gate = top.twinx()
        gate.plot(log["t"], 100 * log["outlet_depth_m"], "C1-", lw=0.8, label="outlet depth (tailgate)")
        gate.axhline(100 * h2_belanger, color="C1", ls=":", label="Belanger h2 (inflow Fr1)")
        gate.set_ylabel("outlet depth [cm]")
        gate.grid(False)
        lines += gate.get_legend_handles_labels()[0]
    top.legend(lines, [line.get_label() for line in lines], loc="lower right", fontsize=7)
    bottom.plot(centres, 100 * mean_depth, "o-", ms=3, label=f"SPH, mean over t >= {averaged_from:g} s")
    bottom.axhline(100 * h1, color="0.4", ls="--", label="inflow depth h1")
    bottom.axhline(100 * h2_belanger, color="C1", ls=":", label="Belanger h2")
    bottom.set(xlabel="x [m]", ylabel="water depth [cm]", title="time-mean depth profile")
    bottom.legend(fontsize=7)
    if mean_momentum is not None:
        inflow = u1**2 * h1 + 9.81 * h1**2 / 2
        axes[2].plot(centres, 1e3 * mean_momentum, "o-", ms=3, label="SPH, time mean")
        axes[2].axhline(1e3 * inflow, color="C1", ls=":", label="inflow U1^2 h1 + g h1^2 / 2")
        axes[2].set(xlabel="x [m]", ylabel="momentum function [1e-3 m^3/s^2]",
                    title="int (p/rho + u^2) dz: conserved across the jump (frictionless bed)")
        axes[2].legend(fontsize=7)
    add_provenance(fig, scene, config)
    fig.tight_layout(rect=(0, 0.03, 1, 1))
    fig.savefig(path)
    plt.close(fig)
