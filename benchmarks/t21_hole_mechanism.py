"""Which motion carries the sand out of T21's scour hole: free (Eqs. 4-6), conveyed (bed load)
or held, across sections of the bed, per time window (docs/t21_scour.md).

    scoursph run config/scenes/t21_scour.yaml --out RUN --set 'output.fields=[frozen]' ...
    python benchmarks/t21_hole_mechanism.py NAME=RUN [NAME=RUN ...]
        [--sections 0.05 0.1 0.2 0.3] [--window 5]
        [--out results/verification/t21_hole_mechanism]

A run must have written ``frozen`` in its snapshots. For each run, window and section it
gives the sediment mass carried downstream across the section [kg/m/s, net] by the particles
that were free, conveyed or held over each snapshot interval
(``scoursph.post.section_flux``), and as q* = q_s / sqrt((s - 1) g d50^3) of the grains'
volume flux q_s = (1 - n) mass flux / rho_b (porosity n = 0.4, rho_b = 1990 kg/m^3, the
scene's), for comparison with a bed-load law; and for the particles that cross a section downstream, their height above the
held bed and their depth under the top water particle [dx]. Writes OUT.csv and OUT.png (the flux by state against time at each section).
"""
from __future__ import annotations

import argparse
from pathlib import Path

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np
import pandas as pd

from scoursph.io.snapshots import read_snapshot, snapshot_times
from scoursph.post.section_flux import STATES, section_crossings, sediment_columns

REPO = Path(__file__).resolve().parents[1]
RHO_BED, RHO_GRAIN, RHO_WATER, POROSITY, D50, G = 1990.0, 2650.0, 1000.0, 0.4, 0.0018, 9.81


def shields_flux_number(mass_flux: float) -> float:
    """q* of a bed mass flux [kg/m/s] of the scene's saturated bed (porosity 0.4): the grains'
    volume flux (1 - n) mass_flux / rho_b over sqrt((s - 1) g d50^3)."""
    grains = (1.0 - POROSITY) * mass_flux / RHO_BED
    return grains / np.sqrt((RHO_GRAIN / RHO_WATER - 1.0) * G * D50 ** 3)


def crossing_heights(before, after, snapshot, x_section, dx):
    """(height above the held bed, depth under the top water particle) [dx] of each sediment
    particle that crossed x_section downstream between the ``sediment_columns`` ``before``
    and ``after`` (those of ``snapshot``), against the held sediment and the water of
    ``snapshot`` within dx of it in x (held: frozen >= 1)."""
    _, index_before, index_after = np.intersect1d(before["pid"], after["pid"],
                                                  return_indices=True)
    crossed = index_after[(before["x"][index_before] < x_section)
                          & (after["x"][index_after] >= x_section)]
    held_x, held_z = (after[name][after["frozen"] >= 1] for name in ("x", "z"))
    water = (snapshot.kind.values == 0) & (snapshot.phase.values == 0)
    water_x, water_z = snapshot.x.values[water], snapshot.z.values[water]
    rows = []
    for x, z in zip(after["x"][crossed], after["z"][crossed]):
        bed, above = np.abs(held_x - x) < dx, np.abs(water_x - x) < dx
        if bed.any() and above.any():
            rows.append(((z - held_z[bed].max()) / dx, (water_z[above].max() - z) / dx))
    return rows


def fluxes(run, sections, window):
    """The net mass flux [kg/m/s] by window, section and state of one run, and the
    crossings' heights (``crossing_heights``) by section."""
    times = snapshot_times(run)
    first = read_snapshot(run, 0)
    dx = float(first.attrs["dx"])
    edges = np.arange(0.0, times[-1] + 1e-9, window)
    carried = np.zeros((len(edges) - 1, len(sections), len(STATES)))
    heights = {x_section: [] for x_section in sections}
    before = sediment_columns(first)
    for k in range(1, len(times)):
        snapshot = read_snapshot(run, k)
        after = sediment_columns(snapshot)
        slot = int(np.searchsorted(edges, 0.5 * (times[k - 1] + times[k])) - 1)
        if 0 <= slot < len(edges) - 1:
            carried[slot] += section_crossings(before, after, sections)
        for x_section in sections:
            heights[x_section] += crossing_heights(before, after, snapshot, x_section, dx)
        before = after
    return edges, carried / window, heights


def main():
    parser = argparse.ArgumentParser(description=__doc__,
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("runs", nargs="+", metavar="NAME=RUN")
    parser.add_argument("--sections", type=float, nargs="+", default=[0.05, 0.1, 0.2, 0.3])
    parser.add_argument("--window", type=float, default=5.0, help="[s]")
    parser.add_argument("--out", default=str(REPO / "results/verification/t21_hole_mechanism"))
    args = parser.parse_args()
    rows = []
    fig, axes = plt.subplots(len(args.runs), len(args.sections), sharex=True, sharey=True,
                             figsize=(3.2 * len(args.sections), 2.6 * len(args.runs)),
                             squeeze=False)
    for r, item in enumerate(args.runs):
        name, run = item.split("=", 1)
        edges, flux, heights = fluxes(run, args.sections, args.window)
        for x_section, crossings in heights.items():
            if crossings:
                above, under = np.array(crossings).T
                print(f"{name}, x = {x_section:g} m: {len(crossings)} crossings downstream; above "
                      f"the held bed {np.median(above):.2f} dx (median), under the top water "
                      f"particle {np.median(under):.2f} dx; {np.mean(under < 0.5):.0%} in the "
                      f"top row, {np.mean(above < 1.5):.0%} within 1.5 dx of the bed")
        middle = 0.5 * (edges[1:] + edges[:-1])
        for s, x_section in enumerate(args.sections):
            for k, state in enumerate(STATES):
                axes[r, s].plot(middle, 1e3 * flux[:, s, k], marker="o", ms=3, label=state)
                for w in range(len(middle)):
                    rows.append({"run": name, "from_s": edges[w], "to_s": edges[w + 1],
                                 "section_x_m": x_section, "state": state,
                                 "mass_flux_kg_per_m_s": flux[w, s, k],
                                 "q_star": shields_flux_number(flux[w, s, k])})
            axes[r, s].axhline(0.0, color="0.6", lw=0.5)
            axes[r, s].set_title(f"{name}: x = {x_section:g} m", fontsize=8)
            axes[r, s].set_xlabel("t [s]")
        axes[r, 0].set_ylabel("sand carried downstream [g/m/s]")
    axes[0, 0].legend(fontsize=7)
    fig.suptitle("T21: sediment mass flux across sections by state (free: Eqs. 4-6; conveyed: "
                 "bed load; held: released and held within an interval); "
                 f"{args.window:g} s windows", fontsize=9)
    fig.tight_layout()
    out = Path(args.out)
    out.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(out.with_suffix(".png"), dpi=110)
    table = pd.DataFrame(rows)
    table.to_csv(out.with_suffix(".csv"), index=False, float_format="%.5g")
    wide = table.pivot_table(index=["run", "section_x_m", "from_s"], columns="state",
                             values="mass_flux_kg_per_m_s").reset_index()
    wide["free_share"] = wide["free"] / (wide["free"] + wide["conveyed"] + wide["held"])
    with pd.option_context("display.width", 200, "display.max_rows", 500):
        print("mass flux [g/m/s] downstream, net:")
        print((wide.assign(**{s: 1e3 * wide[s] for s in STATES})).round(3).to_string(index=False))
    print(f"wrote {out.with_suffix('.csv')} and .png")


if __name__ == "__main__":
    main()
