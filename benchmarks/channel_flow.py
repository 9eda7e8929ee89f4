"""The flow's stress on the bed: uniform open-channel flow, periodic in x (mobile-bed issue,
section 2).

    python benchmarks/channel_flow.py [--dx 0.0125] [--end-time 60] [--window 20] [--theta 0.1]
                                      [--cases rigid sand_immobile] [--measure-only]

Two cases at the Shields number theta = 0.1 of the paper's sand (h = 0.1 m, S = 2.97e-3,
rho g h S = 2.91 Pa):
- rigid: config/scenes/channel_rigid.yaml, a no-slip wall with the k-epsilon equilibrium wall
  function of sph/turbulence.py (which has no roughness length);
- sand_immobile: config/scenes/channel_sand_bed.yaml, the paper's sand held immobile by a
  cohesion of 1e5 Pa (every bed particle unyielded, so the freezing rule holds all that its
  static test admits, with the strain-rate flow test), the paper's arithmetic water-sand
  pair viscosity, all other constants the paper's;
- sand_immobile_harmonic: the same with the harmonic water-sand pair viscosity
  (numerics.interface_viscosity = harmonic, the default; sph/forces.py).
- rigid_shifting, sand_immobile_harmonic_shifting: rigid and sand_immobile_harmonic with the
  water's particle shifting (numerics.particle_shifting = 4; sph/shifting.py);
  rigid_shifting_1 with a coefficient of 1.
- rigid_wall_function: rigid with the rough-wall momentum wall function, k_s = 4.5 mm
  (numerics.wall_roughness; sph/wall_function.py); sand_immobile_bed_function:
  sand_immobile_harmonic with the same law at the water-sand interface
  (numerics.bed_roughness).
- sand_immobile_harmonic_bed_wall_c2 / _c3, sand_immobile_bed_function_bed_wall_c2 / _c3:
  the two sand cases with the sediment at c >= c2 (c3) a wall for k and eps: no flux, the
  log-layer bound on eps beside it (turbulence.bed_as_wall_above; sph/turbulence.py).
- sand_immobile_t21_set: sand_immobile_bed_function with the rest of t21_scour.yaml's
  numerics and bed density (the pair contact, the multiphase pair, the summation density);
  sand_immobile_t21_set_no_<option> the same without one of the three (contact, multiphase,
  summation); sand_immobile_t21_set_relaxed with the density relaxed towards the number
  density over 1 s (materials.sand.density_relaxation_time = 1);
  sand_immobile_t21_set_relaxed_<probe> with the sand at c >= c2 a wall for k and eps
  (bed_wall_c2), the water's shifting (shifting), both (bed_wall_c2_shifting), or shifting
  with the harmonic pair in place of the bed function (no_bed_function_shifting), or the
  held bed a boundary of the water's continuity (bed_continuity,
  numerics.bed_continuity = normal);
  rigid_wall_function_multiphase: rigid_wall_function with the set's multiphase pair and
  contact, which act between water particles only there.
Each runs once (one thread, run directories under results/verification/channel_flow/) and is
measured with ``scoursph.post.channel`` over the snapshots of the last ``--window`` seconds:
the water depth, the bed stress of the momentum balance rho g h S, the stresses the model puts
on the bed (rho sqrt(c_mu) k and rho nu du/dz at the first water row; in the top sand row
rho_g nu ||s||, the stress Eq. 4 compares with the yield stress) and the mean velocity of every
water row against the rough-wall log law u/u* = (1/0.41) ln(30 z / k_s), k_s = 2.5 d50 =
4.5 mm, with the roughness that fits the rows, k_s,fit = 30 z exp(-kappa u/u*) (geometric
mean over rows 2 to 7). Writes results/verification/channel_flow.csv (the rows of this call
replace those of the same case, theta and dx; the others stay) and .png (this call's cases).
"""
import argparse
import math
import os
import subprocess
import sys
from pathlib import Path

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np
import pandas as pd

from scoursph.io import read_snapshot, snapshot_count, snapshot_times
from scoursph.post import channel

REPO = Path(__file__).resolve().parents[1]
OUT = REPO / "results/verification"
G, RHO_W, RHO_S, RHO_BED, D50, POROSITY = 9.81, 1000.0, 2650.0, 1990.0, 0.0018, 0.4
K_S = 2.5 * D50
DEPTH, LENGTH, C_MU = 0.1, 0.4, 0.09
# t21_scour.yaml's numerics and bed density beyond the bed function, each left out in turn
T21_OPTIONS = {"contact": ["numerics.pair_contact=0.01"],
               "multiphase": ["numerics.pressure_term=colagrossi_landrini",
                              "numerics.continuity=volume"],
               "summation": ["materials.sand.density_rule=summation"]}
SCENES = {"rigid": "channel_rigid.yaml", "sand_immobile": "channel_sand_bed.yaml",
          "sand_immobile_harmonic": "channel_sand_bed.yaml",
          "rigid_shifting": "channel_rigid.yaml", "rigid_shifting_1": "channel_rigid.yaml",
          "sand_immobile_harmonic_shifting": "channel_sand_bed.yaml",
          "rigid_wall_function": "channel_rigid.yaml",
          "sand_immobile_bed_function": "channel_sand_bed.yaml",
          "sand_immobile_t21_set": "channel_sand_bed.yaml",
          "sand_immobile_t21_set_relaxed": "channel_sand_bed.yaml",
          **{f"sand_immobile_t21_set_no_{option}": "channel_sand_bed.yaml"
             for option in T21_OPTIONS},
          **{f"{case}_bed_wall_{c}": "channel_sand_bed.yaml"
             for case in ("sand_immobile_harmonic", "sand_immobile_bed_function")
             for c in ("c2", "c3")}}
# immobile: a cohesion far above any stress, held by the strain-rate freezing test (the
# Shields test would release the surface layer whatever the cohesion)
IMMOBILE = ["materials.sand.cohesion=100000.0", "materials.sand.freeze_flow_test=strain_rate"]
CASE_SETTINGS = {"rigid": [],
                 "sand_immobile": IMMOBILE + ["numerics.interface_viscosity=arithmetic"],
                 "sand_immobile_harmonic": IMMOBILE + ["numerics.interface_viscosity=harmonic"],
                 "rigid_shifting": ["numerics.particle_shifting=4"],
                 "rigid_shifting_1": ["numerics.particle_shifting=1"],
                 "sand_immobile_harmonic_shifting": IMMOBILE + [
                     "numerics.interface_viscosity=harmonic", "numerics.particle_shifting=4"],
                 "rigid_wall_function": [f"numerics.wall_roughness={K_S}"],
                 "sand_immobile_bed_function": IMMOBILE + [
                     "numerics.interface_viscosity=harmonic", f"numerics.bed_roughness={K_S}"]}
CASE_SETTINGS["sand_immobile_t21_set"] = CASE_SETTINGS["sand_immobile_bed_function"] + [
    setting for option in T21_OPTIONS.values() for setting in option]
CASE_SETTINGS["sand_immobile_t21_set_relaxed"] = CASE_SETTINGS["sand_immobile_t21_set"] + [
    "materials.sand.density_relaxation_time=1.0"]
for left_out in T21_OPTIONS:
    CASE_SETTINGS[f"sand_immobile_t21_set_no_{left_out}"] = (
        CASE_SETTINGS["sand_immobile_bed_function"]
        + [setting for option, settings in T21_OPTIONS.items() if option != left_out
           for setting in settings])
# the T21 set on the immobile bed with the sand at c >= c2 a wall for k and eps, the water's
# particle shifting, both, or shifting without the bed function (harmonic pair instead)
T21_SET_PROBES = {"bed_wall_c2": ["turbulence.bed_as_wall_above=c2"],
                  "shifting": ["numerics.particle_shifting=4"],
                  "bed_wall_c2_shifting": ["turbulence.bed_as_wall_above=c2",
                                           "numerics.particle_shifting=4"],
                  "no_bed_function_shifting": ["numerics.bed_roughness=0.0",
                                               "numerics.particle_shifting=4"],
                  "bed_continuity": ["numerics.bed_continuity=normal"]}
# the rigid channel with the set's pair of water particles (one phase: no interface)
SCENES["rigid_wall_function_multiphase"] = "channel_rigid.yaml"
CASE_SETTINGS["rigid_wall_function_multiphase"] = (CASE_SETTINGS["rigid_wall_function"]
                                                   + T21_OPTIONS["multiphase"]
                                                   + T21_OPTIONS["contact"])
for probe, settings in T21_SET_PROBES.items():
    SCENES[f"sand_immobile_t21_set_relaxed_{probe}"] = "channel_sand_bed.yaml"
    CASE_SETTINGS[f"sand_immobile_t21_set_relaxed_{probe}"] = (
        CASE_SETTINGS["sand_immobile_t21_set_relaxed"] + settings)
# the two sand cases with the bed (sand at c >= c2 or c3) a wall for k and eps
for case in ("sand_immobile_harmonic", "sand_immobile_bed_function"):
    for c in ("c2", "c3"):
        CASE_SETTINGS[f"{case}_bed_wall_{c}"] = (CASE_SETTINGS[case]
                                                 + [f"turbulence.bed_as_wall_above={c}"])


def flow_settings(theta: float, dx: float, end_time: float, interval: float) -> list:
    """--set values of a channel at Shields number theta: the slope by gravity, the start
    velocity at the depth-mean of the rough log law, the sound speed and initial k."""
    slope = channel.slope_for_shields(theta, DEPTH, D50, RHO_S, RHO_W)
    angle = math.atan(slope)
    u_star = channel.shear_velocity(G, DEPTH, slope)
    mean = channel.depth_mean_log_law(DEPTH, u_star, K_S)
    return [f"gravity=[{G * math.sin(angle):.8g},{-G * math.cos(angle):.8g}]",
            f"resolution.dx={dx}", f"output.end_time={end_time}", f"output.interval={interval}",
            f"fluid.{{water}}.velocity=[{mean:.6g},0.0]",
            f"sound_speed.velocity_scale={1.4 * mean:.4g}",
            f"turbulence.velocity_scale={mean:.6g}",
            f"turbulence.initial_intensity={u_star / mean:.4g}"]


def log_law_start(theta: float) -> list:
    """--set values that start the water block at the rough log law of the channel at Shields
    number theta (``velocity_profile``, scene/start_velocity.py) instead of the plug at its
    depth mean, which gives the first row over the bed (u_mean / u(dx/2))^2 times the
    uniform flow's stress at the start (3.8 at dx = 5 mm, 2.2 at 12.5 mm)."""
    u_star = channel.shear_velocity(G, DEPTH, channel.slope_for_shields(theta, DEPTH, D50, RHO_S,
                                                                        RHO_W))
    return ["fluid.{water}.velocity_profile.law=rough_log_law",
            f"fluid.{{water}}.velocity_profile.shear_velocity={u_star:.6g}",
            f"fluid.{{water}}.velocity_profile.roughness={K_S}"]


def run_case(scene_file: str, run: Path, settings: list, water_block: int) -> str:
    """One run of a channel scene with --set values (``{water}`` in a key is the index of the
    water block); returns the CLI's last line."""
    settings = [s.replace("{water}", str(water_block)) for s in settings]
    command = [sys.executable, "-m", "scoursph.cli", "run", str(REPO / "config/scenes" / scene_file),
               "--out", str(run), "--threads", "1", "--quiet"]
    command += [a for s in settings for a in ("--set", s)]
    done = subprocess.run(command, capture_output=True, text=True,
                          env={**os.environ, "NUMBA_NUM_THREADS": "1"})
    last = (done.stdout.strip().splitlines() or [done.stderr[-400:]])[-1]
    print(f"{run.name}: exit {done.returncode}: {last}", flush=True)
    return last


def merged_table(path: Path, rows: list, keys: list) -> pd.DataFrame:
    """The rows of this call over those already in the CSV at ``path``: an earlier row with
    the same values of ``keys`` is replaced, the others are kept (so that runs of other
    cases, Shields numbers or dx stay in the table)."""
    table = pd.DataFrame(rows)
    if path.exists():
        earlier = pd.read_csv(path)
        if set(keys) <= set(earlier.columns):
            new_keys = set(map(tuple, table[keys].astype(str).values))
            kept = earlier[[tuple(v) not in new_keys
                            for v in earlier[keys].astype(str).values]]
            table = pd.concat([kept, table], ignore_index=True)
    return table.sort_values(keys, kind="stable", ignore_index=True)


def window_snapshots(run: Path, window: float, until: float | None = None) -> list:
    """The snapshots of the last ``window`` seconds [s] up to ``until`` [s] (default: the
    last snapshot), so that a window can end before a run's bed broke up."""
    times = snapshot_times(run)
    end = times[-1] if until is None else min(until, times[-1])
    return [read_snapshot(run, k) for k in range(snapshot_count(run))
            if end - window - 1e-3 <= times[k] <= end + 1e-3]


def measure(run: Path, slope: float, dx: float, window: float, sand: bool) -> dict:
    """The section-2 measurements of one run over its last ``window`` seconds."""
    snaps = window_snapshots(run, window)
    depth = float(np.mean([channel.water_depth(s, LENGTH) for s in snaps]))
    u_star = channel.shear_velocity(G, depth, slope)
    rows = int(round(depth / dx))
    z, u = channel.layer_means(snaps, "u", 0.0, dx, rows)
    error = u / channel.rough_log_law(z, u_star, K_S) - 1.0
    upper = slice(1, rows - 1)          # rows 2 .. N-1: above the first row, below the surface
    k_fit = float(np.exp(np.mean(np.log(30.0 * z[upper] * np.exp(-channel.KARMAN * u[upper]
                                                                 / u_star)))))
    first = (0.0, dx)
    row = {"dx_m": dx, "depth_m": depth, "slope": slope, "u_star_m_s": u_star,
           "window_s": f"{snaps[0].attrs['time']:.0f}-{snaps[-1].attrs['time']:.0f}",
           "tau_momentum_Pa": channel.momentum_balance_stress(RHO_W, G, depth, slope),
           "tau_wall_function_Pa": channel.band_mean(
               snaps, lambda s: RHO_W * math.sqrt(C_MU) * s.k.values, channel.PHASE_WATER, *first),
           "tau_viscous_first_row_Pa": channel.band_mean(
               snaps, lambda s: RHO_W * s.nu.values * s.dudz.values, channel.PHASE_WATER, *first),
           "u_first_row_over_u_star": u[0] / u_star,
           "log_law_error_first_row": error[0],
           "log_law_error_rows_2_to_N-1_mean_abs": float(np.mean(np.abs(error[upper]))),
           "log_law_error_rows_2_to_N-1_max_abs": float(np.max(np.abs(error[upper]))),
           "k_s_fit_m": k_fit,
           "depth_mean_velocity_m_s": float(np.mean(u)),
           "depth_mean_log_law_m_s": channel.depth_mean_log_law(depth, u_star, K_S)}
    if sand:
        for name, band in (("top_sand_row", (-dx, 0.0)), ("second_sand_row", (-2 * dx, -dx))):
            row[f"tau_eq4_{name}_Pa"] = channel.band_mean(
                snaps, lambda s: RHO_BED * s.nu.values * s.strain_rate.values,
                channel.PHASE_SEDIMENT, *band)
        row["frozen_fraction_top_sand_row"] = channel.band_mean(
            snaps, lambda s: s.frozen.values, channel.PHASE_SEDIMENT, -dx, 0.0)
        row["concentration_top_sand_row"] = channel.band_mean(
            snaps, lambda s: s.conc.values, channel.PHASE_SEDIMENT, -dx, 0.0)
    return row, z / depth, u / u_star


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--dx", type=float, default=0.0125)
    parser.add_argument("--end-time", type=float, default=60.0)
    parser.add_argument("--window", type=float, default=20.0)
    parser.add_argument("--theta", type=float, default=0.1)
    parser.add_argument("--cases", nargs="+", default=list(SCENES), choices=list(SCENES))
    parser.add_argument("--measure-only", action="store_true",
                        help="measure existing run directories, run nothing")
    args = parser.parse_args(argv)
    slope = channel.slope_for_shields(args.theta, DEPTH, D50, RHO_S, RHO_W)
    rows, profiles = [], {}
    for case in args.cases:
        run = OUT / "channel_flow" / f"{case}_dx{args.dx * 1000:g}mm_theta{args.theta:g}"
        if not args.measure_only:
            run_case(SCENES[case], run,
                     flow_settings(args.theta, args.dx, args.end_time, 1.0) + CASE_SETTINGS[case],
                     water_block=0 if SCENES[case] == "channel_rigid.yaml" else 1)
        if not (run / "particles.h5").exists():     # the run stopped: nothing to measure
            rows.append({"case": case, "theta": args.theta, "dx_m": args.dx,
                         "status": "not measured"})
            continue
        row, zh, uu = measure(run, slope, args.dx, args.window,
                              SCENES[case] != "channel_rigid.yaml")
        rows.append({"case": case, "theta": args.theta, **row})
        profiles[case] = (zh, uu)
    OUT.mkdir(parents=True, exist_ok=True)
    table = merged_table(OUT / "channel_flow.csv", rows, ["case", "theta", "dx_m"])
    table.to_csv(OUT / "channel_flow.csv", index=False)
    print(pd.DataFrame(rows).T.to_string())
    fig, ax = plt.subplots(figsize=(5, 4))
    zz = np.linspace(0.02, 1.0, 100)
    ax.plot(channel.rough_log_law(zz * DEPTH, 1.0, K_S), zz, "k-",
            label="rough log law, $k_s$ = 4.5 mm")
    for case, (zh, uu) in profiles.items():
        ax.plot(uu, zh, "o", label=f"SPH, {case}, dx = {args.dx * 1000:g} mm")
    ax.set_xlabel("u / u*")
    ax.set_ylabel("z / h")
    ax.set_title(f"uniform channel, theta = {args.theta:g}, h = 0.1 m")
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(OUT / "channel_flow.png", dpi=150)


if __name__ == "__main__":
    main()
