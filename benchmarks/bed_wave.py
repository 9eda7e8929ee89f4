"""The wave that breaks up the periodic channel's bed: its length, growth, speed, and where the
conveyed row's speed peaks against its crest (mobile-bed issue, section 3).

    python benchmarks/bed_wave.py RUN [--until T] [--modes 1 2 3 4 5 6]

RUN is a run directory of ``bed_load.py`` (config/scenes/channel_sand_bed.yaml, periodic in
x over LENGTH = 0.4 m) with snapshots close enough to follow the wave (``--interval 0.05``).
For every snapshot up to T [s] (default: all):

- the bed level eta(x) [m]: in each column of width dx the highest sediment particle with
  c >= c2 = 0.6 (the bed, not the suspension), less its mean over the channel;
- the conveyed row's speed u_b(x) [m/s]: the mean speed of the conveyed particles (frozen =
  2) of each column, from their displacements since the snapshot before; their speed is the
  bed-load law's for the stress each reads, so its phase is that of the stress;
- for each Fourier mode m (wavelength LENGTH / m) the amplitude |eta_m| [m] and the phase
  lead of u_b over eta, arg(u_m) - arg(eta_m) [deg]: positive where the speed, hence the flux,
  peaks upstream of the crest (a crest then gains sand: Exner's equation, d eta / dt =
  -dq/dx / (1 - n), grows a mode whose flux peaks upstream of its crest), and the crest's
  speed along x [m/s] from the phase of eta between snapshots (positive downstream).

Writes RUN/bed_wave.csv (one row per snapshot and mode) and RUN/bed_wave.png (|eta_m|
against t on a log axis, the phase lead, eta(x) at a few times), and prints, per mode, the
growth rate [1/s] fitted to log |eta_m| over the snapshots where it exceeds 0.05 dx, the
median phase lead and the median crest speed over those snapshots; and the growth rate of
the conveyed speed's mode |u_m| fitted from where it exceeds 1e-12 m/s (round-off of a
uniform row), with its last phase lead and amplitude, and the median lead of that speed and
of the conveyed row's height over the row's number density (the row bunches where its speed
peaks upstream of a dense stretch, a lead between 0 and 180 deg: by the row's continuity its
density mode grows at k |u_m / n_m| sin(lead)). A held bed does not move: there the
bed level's modes stay at round-off and the speed's modes carry the instability.
"""
import argparse
from pathlib import Path

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np
import pandas as pd

from scoursph.io import read_snapshot, snapshot_count
from scoursph.sph.state import KIND_FLUID, PHASE_SEDIMENT

LENGTH = 0.4          # [m] config/scenes/channel_sand_bed.yaml
BED_CONCENTRATION = 0.6   # c2 of the paper's sand
CONVEYED = 2          # ``frozen`` of a conveyed surface particle (sph/bed_load.py)
SPEED_ROUND_OFF = 1e-12   # [m/s] a speed mode below this is round-off of the uniform row


def column_profiles(snapshot, columns: int, previous=None):
    """(eta, u_b): the bed level less its mean [m] and the conveyed row's mean speed [m/s]
    per column, the speed from each conveyed particle's displacement since the ``previous``
    snapshot (a conveyed particle shows its neighbours a held one's velocity, zero, so the
    snapshot's u is not its speed); columns without one take the row's mean, and without a
    previous snapshot the speed is zero."""
    x = snapshot["x"].values % LENGTH
    z = snapshot["z"].values
    sediment = ((snapshot["phase"].values == PHASE_SEDIMENT)
                & (snapshot["kind"].values == KIND_FLUID))
    column = np.minimum((x / LENGTH * columns).astype(int), columns - 1)
    bed = sediment & (snapshot["conc"].values >= BED_CONCENTRATION)
    top = np.full(columns, -np.inf)
    np.maximum.at(top, column[bed], z[bed])
    eta = np.where(np.isfinite(top), top, np.nan)
    eta = np.where(np.isnan(eta), np.nanmean(eta), eta)
    speed = np.zeros(columns)
    if previous is not None:
        conveyed = np.flatnonzero(sediment & (snapshot["frozen"].values == CONVEYED))
        _, found, before = np.intersect1d(snapshot["pid"].values[conveyed],
                                          previous["pid"].values, return_indices=True)
        if found.size:
            ids = conveyed[found]
            shift = x[ids] - previous["x"].values[before] % LENGTH
            shift -= LENGTH * np.round(shift / LENGTH)      # across the periodic seam
            elapsed = float(snapshot.attrs["time"]) - float(previous.attrs["time"])
            total = np.bincount(column[ids], weights=shift / elapsed, minlength=columns)
            count = np.bincount(column[ids], minlength=columns)
            speed = np.where(count > 0, total / np.maximum(count, 1), np.nan)
            speed = np.where(np.isnan(speed), np.nanmean(speed), speed)
    return eta - eta.mean(), speed


def row_modes(snapshot, modes: list) -> tuple:
    """(density, height): for each mode m the conveyed row's number density mode
    (2 / N) sum_j exp(-i k x_j) [-] (relative to the row's mean number density) and its height
    mode (2 / N) sum_j (z_j - mean z) exp(-i k x_j) [m], k = 2 pi m / LENGTH, over its N
    particles, from their own positions (a column count cannot resolve a spacing change of
    round-off size); zeros without a conveyed particle."""
    conveyed = ((snapshot["phase"].values == PHASE_SEDIMENT)
                & (snapshot["frozen"].values == CONVEYED))
    x = snapshot["x"].values[conveyed] % LENGTH
    z = snapshot["z"].values[conveyed]
    if x.size == 0:
        return np.zeros(len(modes), complex), np.zeros(len(modes), complex)
    phases = np.exp(-2j * np.pi * np.outer(modes, x) / LENGTH)
    return (phases.sum(axis=1) * 2.0 / x.size,
            (phases * (z - z.mean())).sum(axis=1) * 2.0 / x.size)


def lead(a, b) -> float:
    """arg(a) - arg(b) [deg] within (-180, 180]."""
    return float((np.degrees(np.angle(a) - np.angle(b)) + 180.0) % 360.0 - 180.0)


def wave_table(run: Path, dx: float, until: float, modes: list):
    """(the table of modes, one row per snapshot and mode; {t [s]: eta(x) [m]} of every
    snapshot read), reading each snapshot once."""
    columns = int(round(LENGTH / dx))
    rows = []
    levels = {}
    previous = None
    for k in range(snapshot_count(run)):
        snapshot = read_snapshot(run, k)
        time = float(snapshot.attrs["time"])
        if time > until:
            break
        eta, speed = column_profiles(snapshot, columns, previous)
        levels[time] = eta
        previous = snapshot
        eta_modes = np.fft.rfft(eta) / columns * 2.0
        speed_modes = np.fft.rfft(speed - speed.mean()) / columns * 2.0
        density_modes, height_modes = row_modes(snapshot, modes)
        for m, density, height in zip(modes, density_modes, height_modes):
            rows.append({"t_s": time, "mode": m, "wavelength_m": LENGTH / m,
                         "eta_amplitude_m": float(abs(eta_modes[m])),
                         "eta_phase_rad": float(np.angle(eta_modes[m])),
                         "speed_amplitude_m_s": float(abs(speed_modes[m])),
                         "speed_lead_deg": lead(speed_modes[m], eta_modes[m]),
                         "row_density_amplitude": float(abs(density)),
                         "row_height_amplitude_m": float(abs(height)),
                         "speed_lead_over_density_deg": lead(speed_modes[m], density),
                         "height_lead_over_density_deg": lead(height, density)})
    table = pd.DataFrame(rows)
    # crest speed: a crest at x_c has phase -2 pi m x_c / L, so dx_c/dt = -L/(2 pi m) dphi/dt
    table["crest_speed_m_s"] = np.nan
    for m, part in table.groupby("mode"):
        phase = np.unwrap(part["eta_phase_rad"].to_numpy())
        speed = -LENGTH / (2 * np.pi * m) * np.gradient(phase, part["t_s"].to_numpy())
        table.loc[part.index, "crest_speed_m_s"] = speed
    return table, levels


def summarise(table: pd.DataFrame, dx: float) -> pd.DataFrame:
    rows = []
    for m, part in table.groupby("mode"):
        grown = part[part["eta_amplitude_m"] > 0.05 * dx]
        rate = (np.polyfit(grown["t_s"], np.log(grown["eta_amplitude_m"]), 1)[0]
                if len(grown) >= 3 else np.nan)
        # the conveyed speed's mode from above round-off (1e-12 m/s) on
        rising = part[part["speed_amplitude_m_s"] > SPEED_ROUND_OFF]
        speed_rate = (np.polyfit(rising["t_s"], np.log(rising["speed_amplitude_m_s"]), 1)[0]
                      if len(rising) >= 3 else np.nan)
        rows.append({"mode": m, "wavelength_m": LENGTH / m, "snapshots_above_0.05dx": len(grown),
                     "growth_rate_1_s": rate, "speed_growth_rate_1_s": speed_rate,
                     "speed_lead_deg_last": float(rising["speed_lead_deg"].iloc[-1]) if len(rising) else np.nan,
                     # the conveyed row's spacing: the speed's and the height's phase against
                     # its number density, median over the snapshots above round-off
                     "median_speed_lead_over_density_deg":
                         float(rising["speed_lead_over_density_deg"].median()) if len(rising) else np.nan,
                     "median_height_lead_over_density_deg":
                         float(rising["height_lead_over_density_deg"].median()) if len(rising) else np.nan,
                     "speed_amplitude_last_m_s": float(part["speed_amplitude_m_s"].iloc[-1]),
                     "median_speed_lead_deg": float(grown["speed_lead_deg"].median()) if len(grown) else np.nan,
                     "median_crest_speed_m_s": float(grown["crest_speed_m_s"].median()) if len(grown) else np.nan,
                     "largest_amplitude_m": float(part["eta_amplitude_m"].max())})
    return pd.DataFrame(rows)


def plot(run: Path, table: pd.DataFrame, levels: dict, dx: float, path: Path) -> None:
    fig, axes = plt.subplots(1, 3, figsize=(13, 3.8))
    for m, part in table.groupby("mode"):
        label = f"mode {m} ({LENGTH / m * 100:.0f} cm)"
        axes[0].semilogy(part["t_s"], part["eta_amplitude_m"] * 1e3, label=label)
        axes[1].plot(part["t_s"], part["speed_lead_deg"], ".", ms=3, label=label)
    axes[0].axhline(0.05 * dx * 1e3, color="k", lw=0.5, ls=":")
    axes[0].set(xlabel="t [s]", ylabel="|eta_m| [mm]", title="bed-level modes")
    axes[1].set(xlabel="t [s]", ylabel="lead of u_b over eta [deg]",
                title="conveyed speed's phase against the bed", ylim=(-180, 180))
    times = sorted(levels)
    for time in times[:: max(1, len(times) // 5)]:
        eta = levels[time]
        axes[2].plot((np.arange(eta.size) + 0.5) * dx, eta * 1e3, label=f"t = {time:.2f} s")
    axes[2].set(xlabel="x [m]", ylabel="eta [mm]", title="bed level less its mean")
    for ax in axes:
        ax.legend(fontsize=7)
    fig.suptitle(f"{run.name}", fontsize=8)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("run", type=Path)
    parser.add_argument("--until", type=float, default=np.inf, help="last snapshot time [s]")
    parser.add_argument("--modes", type=int, nargs="+", default=[1, 2, 3, 4, 5, 6])
    args = parser.parse_args()
    dx = float(read_snapshot(args.run, 0).attrs["dx"])
    table, levels = wave_table(args.run, dx, args.until, args.modes)
    table.to_csv(args.run / "bed_wave.csv", index=False)
    plot(args.run, table, levels, dx, args.run / "bed_wave.png")
    with pd.option_context("display.width", 200, "display.float_format", "{:.4g}".format):
        print(summarise(table, dx).to_string(index=False))


if __name__ == "__main__":
    main()
