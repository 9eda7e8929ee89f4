"""How fast a disturbance of the uniform periodic channel grows: the scatter along x of the
first water row's w and of the top sand row's pressure, snapshot by snapshot, and its growth
rate (mobile-bed issue, section 3; docs/granular.md, "The water's continuity at the bed").

    python benchmarks/channel_growth.py --cases CASE [CASE ...] [--theta 0.2] [--dx 0.0125]
        [--end-time 4] [--interval 0.1]

Runs each case of ``channel_flow.py`` (its scene and settings) into
results/verification/channel_growth/<case>_dx<dx>mm_theta<theta>/ with snapshots every
``--interval`` s (one thread), then reads, per snapshot: the standard deviation along x of w in
the first water row (0 <= z < dx) [m/s] and of p in the top sand row (-dx <= z < 0) [Pa], both
exactly zero in the uniform initial state, and the dominant wave of the water row's w (its
mode number over the channel's length and its wavelength in dx). The growth rate [decades per
second] is the least-squares slope of log10 of the w scatter over the snapshots where it lies
between 1e-13 and 1e-4 m/s (above round-off, below saturation). Writes
results/verification/channel_growth.csv (the series), channel_growth.md (one row per case:
the largest w scatter, the rate (blank where the scatter never leaves round-off), the
dominant wave at the last fitted snapshot) and channel_growth.png.
"""
import argparse

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np
import pandas as pd

from channel_flow import CASE_SETTINGS, LENGTH, OUT, SCENES, flow_settings, run_case
from scoursph.io import read_snapshot, snapshot_count
from scoursph.post.channel import PHASE_SEDIMENT, PHASE_WATER, band

FIT_RANGE = (1e-13, 1e-4)     # m/s: the w scatter's linear regime (round-off to saturation)


def scatter_series(run, dx: float) -> pd.DataFrame:
    rows = []
    for k in range(snapshot_count(run)):
        s = read_snapshot(run, k)
        row = band(s, PHASE_WATER, 0.0, dx)
        top = band(s, PHASE_SEDIMENT, -dx, 0.0)
        order = np.argsort(s.x.values[row] % LENGTH)
        w = s.w.values[row][order]
        spectrum = np.abs(np.fft.rfft(w - w.mean()))
        mode = int(np.argmax(spectrum[1:]) + 1) if spectrum.size > 1 else 0
        rows.append({"time_s": float(s.attrs["time"]),
                     "w_scatter_first_water_row_m_s": float(w.std()),
                     "p_scatter_top_sand_row_Pa": (float(s.p.values[top].std()) if top.any()
                                                   else np.nan),
                     "dominant_mode": mode,
                     "dominant_wavelength_dx": LENGTH / mode / dx if mode else np.nan})
    return pd.DataFrame(rows)


def growth_rate(series: pd.DataFrame) -> tuple:
    """(decades per second, last fitted row) of the w scatter within FIT_RANGE."""
    scatter = series["w_scatter_first_water_row_m_s"]
    fit = series[(scatter > FIT_RANGE[0]) & (scatter < FIT_RANGE[1])]
    if len(fit) < 3:
        return np.nan, None
    slope = np.polyfit(fit["time_s"], np.log10(fit["w_scatter_first_water_row_m_s"]), 1)[0]
    return float(slope), fit.iloc[-1]


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--cases", nargs="+", required=True, choices=list(SCENES))
    parser.add_argument("--theta", type=float, default=0.2)
    parser.add_argument("--dx", type=float, default=0.0125)
    parser.add_argument("--end-time", type=float, default=4.0)
    parser.add_argument("--interval", type=float, default=0.1)
    parser.add_argument("--measure-only", action="store_true")
    args = parser.parse_args()
    tables, summary = [], []
    for case in args.cases:
        run = OUT / "channel_growth" / f"{case}_dx{args.dx * 1000:g}mm_theta{args.theta:g}"
        if not args.measure_only:
            run_case(SCENES[case], run, flow_settings(args.theta, args.dx, args.end_time,
                                                      args.interval) + CASE_SETTINGS[case],
                     water_block=0 if SCENES[case] == "channel_rigid.yaml" else 1)
        series = scatter_series(run, args.dx).assign(case=case, theta=args.theta)
        rate, last = growth_rate(series)
        summary.append({"case": case, "theta": args.theta, "dx_m": args.dx,
                        "w_scatter_max_m_s": float(series["w_scatter_first_water_row_m_s"].max()),
                        "growth_decades_per_s": rate,
                        "fitted_to_s": last["time_s"] if last is not None else np.nan,
                        "dominant_mode": last["dominant_mode"] if last is not None else np.nan,
                        "wavelength_dx": (last["dominant_wavelength_dx"] if last is not None
                                          else np.nan)})
        tables.append(series)
    OUT.mkdir(parents=True, exist_ok=True)
    pd.concat(tables, ignore_index=True).to_csv(OUT / "channel_growth.csv", index=False)
    table = pd.DataFrame(summary)
    (OUT / "channel_growth.md").write_text(table.to_markdown(index=False, floatfmt=".3g") + "\n")
    print(table.to_string(index=False))
    fig, ax = plt.subplots(figsize=(6, 4))
    for series in tables:
        ax.semilogy(series["time_s"], series["w_scatter_first_water_row_m_s"].clip(lower=1e-16),
                    label=series["case"].iloc[0])
    ax.axhspan(*FIT_RANGE, color="0.9", zorder=0, label="fitted range")
    ax.set(xlabel="t [s]", ylabel="scatter of w along x, first water row [m/s]",
           title=f"periodic channel, theta = {args.theta:g}, dx = {args.dx * 1000:g} mm")
    ax.legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(OUT / "channel_growth.png", dpi=120)


if __name__ == "__main__":
    main()
