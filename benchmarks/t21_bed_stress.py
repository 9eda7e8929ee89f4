"""The flow's grip on T21's bed: the log-law bed stress that the Shields surface test reads,
by station along the bed, at chosen snapshot times.

    python benchmarks/t21_bed_stress.py RUN_DIR [--times 2 10 30 60 165] [--window 5]
        [--x 0.02 0.05 0.1 0.15 0.2 0.3 0.4 0.6 0.8 1.0] [--out results/verification/t21_bed_stress]

For each water particle within 1.5 dx of the nearest sediment particle s: y = |r - r_s| - dx/2,
u* = kappa |v - v_s| / max(ln(30 y / k_s), 1), the rough-wall log law of the bed's wall
function (``sph/wall_function.py``, k_s = 4.5 mm), and rho_w u*^2 [Pa]. Per station (x +- dx)
the mean of rho_w u*^2 over those particles in every snapshot of the window [t - window/2,
t + window/2] (1-3 particles per station and snapshot at 12.5 mm), against the critical Shields stress
tau_c = theta_c (rho_s - rho_w) |g| d50 = 1.37 Pa (theta_c = 0.047, d50 = 1.8 mm). A station
mean, not the kernel mean over a particle's neighbours that the solver takes, so a
diagnostic of where the flow can move the bed, not a replay of the freezing rule.
Writes OUT.csv (time, x, bed level z_b [mm] of the window's last snapshot, stress [Pa],
stress / tau_c, near-bed speed [m/s], mean y [mm], particle samples) and OUT.png.
"""
import argparse
from pathlib import Path

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np
import pandas as pd
from scipy.spatial import cKDTree

from scoursph.io import read_snapshot
from scoursph.io.snapshots import snapshot_times
from scoursph.post.channel import rough_log_law
from scoursph.sph.rheology import critical_shields_stress
from scoursph.sph.state import KIND_FLUID, PHASE_SEDIMENT, PHASE_WATER
from scoursph.sph.turbulence import KARMAN

ROUGHNESS = 0.0045                                   # k_s [m], t21_scour.yaml's bed_roughness
CRITICAL_STRESS = critical_shields_stress(0.047, 2650.0, 1000.0, (0.0, -9.81), 0.0018)  # [Pa]
NEAR_BED_IN_DX = 1.5


def snapshots_in(run: Path, time: float, window: float) -> list:
    """The snapshots within [time - window/2, time + window/2] [s]."""
    times = snapshot_times(run)
    chosen = np.flatnonzero(np.abs(times - time) <= 0.5 * window + 1e-6)
    if chosen.size == 0:
        raise SystemExit(f"{run}: no snapshot within {window / 2} s of t = {time} s")
    return [read_snapshot(run, int(index)) for index in chosen]


def near_bed_samples(ds) -> dict:
    """x [m] of the water particles within NEAR_BED_IN_DX dx of the sand, their log-law
    stress [Pa], slip speed [m/s] and y [m], and the sand's x, z [m]."""
    dx = ds.attrs["dx"]
    x, z, u, w = (ds[v].values for v in ("x", "z", "u", "w"))
    moving = ds.kind.values == KIND_FLUID
    sand = moving & (ds.phase.values == PHASE_SEDIMENT)
    water = moving & (ds.phase.values == PHASE_WATER)
    distance, nearest = cKDTree(np.c_[x[sand], z[sand]]).query(np.c_[x[water], z[water]])
    y = np.maximum(distance - 0.5 * dx, 1e-6)
    slip = np.hypot(u[water] - u[sand][nearest], w[water] - w[sand][nearest])
    # u / u* of the log law at y, floored at 1 / kappa as in the wall function
    u_over_u_star = np.maximum(rough_log_law(y, 1.0, ROUGHNESS), 1.0 / KARMAN)
    stress = 1000.0 * (slip / u_over_u_star) ** 2
    near = distance < NEAR_BED_IN_DX * dx
    return {"x": x[water][near], "stress": stress[near], "slip": slip[near], "y": y[near],
            "sand_x": x[sand], "sand_z": z[sand], "dx": dx}


def station_stress(snapshots: list, time: float, stations) -> pd.DataFrame:
    samples = [near_bed_samples(ds) for ds in snapshots]
    last, dx = samples[-1], samples[-1]["dx"]
    rows = []
    for station in stations:
        pick = [np.abs(s["x"] - station) < dx for s in samples]
        stress = np.concatenate([s["stress"][p] for s, p in zip(samples, pick)])
        slip = np.concatenate([s["slip"][p] for s, p in zip(samples, pick)])
        y = np.concatenate([s["y"][p] for s, p in zip(samples, pick)])
        column = np.abs(last["sand_x"] - station) < 0.5 * dx
        rows.append({"time_s": time, "x_m": station,
                     "bed_mm": (1000.0 * (last["sand_z"][column].max() + 0.5 * dx)
                                if column.any() else np.nan),
                     "stress_Pa": stress.mean() if stress.size else np.nan,
                     "stress_over_critical": (stress.mean() / CRITICAL_STRESS
                                              if stress.size else np.nan),
                     "speed_m_s": slip.mean() if slip.size else np.nan,
                     "y_mm": 1000.0 * y.mean() if y.size else np.nan,
                     "samples": int(stress.size)})
    return pd.DataFrame(rows)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("run", type=Path)
    parser.add_argument("--times", type=float, nargs="+", default=[2, 10, 30, 60, 165])
    parser.add_argument("--window", type=float, default=5.0, help="[s]")
    parser.add_argument("--x", type=float, nargs="+",
                        default=[0.02, 0.05, 0.1, 0.15, 0.2, 0.3, 0.4, 0.6, 0.8, 1.0])
    parser.add_argument("--out", type=Path, default=Path("results/verification/t21_bed_stress"))
    args = parser.parse_args()
    table = pd.concat([station_stress(snapshots_in(args.run, t, args.window), t, args.x)
                       for t in args.times])
    args.out.parent.mkdir(parents=True, exist_ok=True)
    table.to_csv(args.out.with_suffix(".csv"), index=False, float_format="%.4g")
    fig, (top, bottom) = plt.subplots(2, 1, figsize=(7, 6), sharex=True)
    for time, rows in table.groupby("time_s"):
        top.plot(rows.x_m, rows.bed_mm, marker="o", label=f"t = {time:.0f} s")
        bottom.plot(rows.x_m, rows.stress_over_critical, marker="o")
    bottom.axhline(1.0, color="k", lw=0.8, ls="--")
    top.set_ylabel("bed level z_b [mm]")
    bottom.set_ylabel("rho u*^2 / tau_c [-]")
    bottom.set_xlabel("x from the sill face [m]")
    top.legend(fontsize=8)
    top.set_title(f"{args.run}: log-law bed stress (k_s = {1000 * ROUGHNESS} mm, "
                  f"tau_c = {CRITICAL_STRESS:.2f} Pa)", fontsize=9)
    fig.tight_layout()
    fig.savefig(args.out.with_suffix(".png"), dpi=120)
    print(table.to_string(index=False, float_format=lambda v: f"{v:.3g}"))


if __name__ == "__main__":
    main()
