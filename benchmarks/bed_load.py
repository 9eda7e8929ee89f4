"""Threshold of motion and bed load of the paper's sand in a uniform periodic channel
(mobile-bed issue, section 3).

    python benchmarks/bed_load.py [--dx 0.0125] [--theta 0.02 0.05 0.1 0.2 0.4]
        [--variant paper] [--end-time 40] [--window 15] [--until T] [--measure-only]
        [--start plug|log_law] [--set KEY=VALUE ... --tag _NAME]

config/scenes/channel_sand_bed.yaml (water 0.1 m deep over 0.05 m of the paper's sand:
d50 = 1.8 mm, grains 2650 kg/m^3, porosity 0.4, chi = 10 Pa, phi = 41 deg, eta_max = 0.01
m^2/s, c_f = 0.01, c1-c3 = 0.3/0.6/0.99; no density diffusion across the interface), the
slope set for each Shields number theta = rho_w g h S / ((rho_s - rho_w) g d50). Variants
(``VARIANTS``) change only the choices the paper leaves open: the freezing rule, the
pressure of Eq. 4 and the viscosity of a water-sand pair. One run per (variant, theta), one
thread, run directories under results/verification/bed_load/. Measured with
``scoursph.post.channel`` over the last ``--window`` seconds (up to ``--until`` if
given: a window before the bed broke up): the grain volume flux per unit width q_s [m^2/s] from the particles'
displacements between consecutive snapshots (``sediment_flux``; (1 - n) times the bulk
volume), also from the snapshots' velocities as a check; q_* = q_s / sqrt((s - 1) g d50^3)
against Wong & Parker (2006) 3.97 (theta - 0.0495)^1.5 and Meyer-Peter & Mueller (1948)
8 (theta - 0.047)^1.5; the mean velocity of the top and of the bottom sand row; and in the
top sand row (the band -dx <= z < 0 of the initial bed) the stress rho_g nu ||s|| that Eq. 4
compares with the yield stress, ||s|| itself, the frozen fraction and an estimate of Eq. 4's
yield stress (the SPH pressure less a hydrostatic pore pressure under the uniform depth; in
the CSV only, as it scatters with the pressure noise).
Writes results/verification/bed_load.csv, bed_load.md (the table for docs) and bed_load.png:
the rows of this call replace those of the same variant, dx and theta, the others stay.
The CSV also gives when the bed broke up (``bed_break_up``, from log.jsonl).
"""
import argparse
import math

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt
import matplotlib.ticker
import numpy as np
import pandas as pd

from channel_flow import (D50, DEPTH, G, LENGTH, OUT, POROSITY, RHO_BED, RHO_S, RHO_W,
                          flow_settings, log_law_start, merged_table, run_case,
                          window_snapshots)
from scoursph.io.runlog import read_log
from scoursph.post import channel

# the paper's choices: the arithmetic pair of Eq. 2, freezing above c2 by the strain rate
PAPER = ["numerics.interface_viscosity=arithmetic", "materials.sand.freeze_flow_test=strain_rate"]
# the defaults: the harmonic pair and the Shields test of the surface layer
DEFAULTS = ["numerics.interface_viscosity=harmonic", "materials.sand.freeze_flow_test=shields"]
BED_LOG_LAW = DEFAULTS + ["numerics.bed_roughness=0.0045"]
CONTACT = ["numerics.pair_contact=0.01"]
MULTIPHASE = ["numerics.pressure_term=colagrossi_landrini", "numerics.continuity=volume"]
RELAXED = ["materials.sand.density_rule=summation", "materials.sand.density_relaxation_time=1.0"]
BED_LOAD = ["materials.sand.surface_transport=bed_load"]
# the bed set of t21_scour.yaml (the variants below build up to it one choice at a time)
T21_SET = BED_LOG_LAW + CONTACT + MULTIPHASE + RELAXED + BED_LOAD + [
    "numerics.bed_continuity=normal", "materials.sand.conveyed_spreading=16",
    "materials.sand.static_test=bed_contact"]
VARIANTS = {
    "paper": PAPER,
    "no_freezing": PAPER + ["materials.sand.freeze_unyielded=false"],
    "freeze_above_c3": PAPER + ["materials.sand.freeze_above=c3"],
    "bed_depth_pressure": PAPER + ["materials.sand.yield_pressure=bed_depth"],
    "harmonic": ["numerics.interface_viscosity=harmonic",
                 "materials.sand.freeze_flow_test=strain_rate"],
    "harmonic_shields": DEFAULTS,
    "harmonic_shields_shifting": DEFAULTS + ["numerics.particle_shifting=4"],
    # the defaults with the bed's log-law wall function, k_s = 2.5 d50 (sph/wall_function.py)
    "bed_log_law": BED_LOG_LAW,
    # bed_log_law with the pair contact (numerics.pair_contact, sph/forces.py)
    "bed_log_law_pair_contact": BED_LOG_LAW + CONTACT,
    # ... with the multiphase pair of the pressure term and continuity (Colagrossi & Landrini
    # 2003: (p_i + p_j)/(rho_i rho_j) with rho_i V_j)
    "multiphase": BED_LOG_LAW + CONTACT + MULTIPHASE,
    # ... with the sand's density from its number density (sph/summation_density.py)
    "multiphase_summation": BED_LOG_LAW + CONTACT + MULTIPHASE
    + ["materials.sand.density_rule=summation"],
    # ... relaxed towards the number density over 1 s (materials.sand.density_relaxation_time):
    # the set of t21_scour.yaml
    "multiphase_relaxed": BED_LOG_LAW + CONTACT + MULTIPHASE + RELAXED,
    # multiphase_relaxed with the released surface layer conveyed at a bed-load law's speed
    # (materials.sand.surface_transport: bed_load, sph/bed_load.py)
    "multiphase_relaxed_bed_load": BED_LOG_LAW + CONTACT + MULTIPHASE + RELAXED + BED_LOAD,
    # ... with the water's particle shifting (numerics.particle_shifting = 4, sph/shifting.py):
    # at theta >= 0.2 the water column over the bed otherwise loses depth (docs/granular.md)
    "multiphase_relaxed_bed_load_shifting": BED_LOG_LAW + CONTACT + MULTIPHASE + RELAXED
    + BED_LOAD + ["numerics.particle_shifting=4"],
    # ... without the pair contact (numerics.pair_contact = 0)
    "multiphase_relaxed_bed_load_no_contact": BED_LOG_LAW + MULTIPHASE + RELAXED + BED_LOAD,
    # ... with the sand at c >= c2 a wall for k and eps (the channel's log law at theta = 0.1)
    "multiphase_relaxed_bed_load_bed_wall_c2": BED_LOG_LAW + CONTACT + MULTIPHASE + RELAXED
    + BED_LOAD + ["turbulence.bed_as_wall_above=c2"],
    # ... with the held bed a boundary of the water's continuity (the relative
    # velocity's normal part only, numerics.bed_continuity = normal, sph/bed_interface.py)
    "multiphase_relaxed_bed_load_bed_continuity": BED_LOG_LAW + CONTACT + MULTIPHASE
    + RELAXED + BED_LOAD + ["numerics.bed_continuity=normal"],
    # ... with the conveyed row's spreading (materials.sand.conveyed_spreading = 16,
    # sph/bed_load.py): its speed corrected down its own concentration gradient
    "multiphase_relaxed_bed_load_bed_continuity_spreading": BED_LOG_LAW + CONTACT + MULTIPHASE
    + RELAXED + BED_LOAD + ["numerics.bed_continuity=normal",
                            "materials.sand.conveyed_spreading=16"],
    # ... with the static test leaving out the push into the bed (materials.sand.static_test
    # = bed_contact, sph/rheology.py): the set of t21_scour.yaml
    "multiphase_relaxed_bed_load_bed_continuity_spreading_contact": T21_SET,
    # ... with one evaluation of the rates per step (numerics.integrator = lagged_predictor,
    # sph/integrator.py)
    "multiphase_relaxed_bed_load_bed_continuity_spreading_contact_lagged": T21_SET
    + ["numerics.integrator=lagged_predictor"],
    # ... with the conveyed path on the held bed's tangent (materials.sand.conveyed_path =
    # bed_tangent, sph/bed_load.py)
    "multiphase_relaxed_bed_load_bed_continuity_spreading_contact_tangent": T21_SET
    + ["materials.sand.conveyed_path=bed_tangent"],
    # ... with the lagged predictor and the conveyed path on the tangent of the bed beneath
    # the released row (materials.sand.conveyed_path = held_bed_tangent, sph/bed_load.py)
    "multiphase_relaxed_bed_load_bed_continuity_spreading_contact_lagged_held_tangent": T21_SET
    + ["numerics.integrator=lagged_predictor", "materials.sand.conveyed_path=held_bed_tangent"],
    # the set of t21_scour.yaml with the conveyed particles showing their neighbours the
    # conveying velocity (materials.sand.conveyed_velocity = conveying, sph/bed_load.py)
    "multiphase_relaxed_bed_load_bed_continuity_spreading_contact_conveying": T21_SET
    + ["materials.sand.conveyed_velocity=conveying"],
    # the set of t21_scour.yaml with the conveyed row's flux relaxed over the saturation
    # length L = 2.2 (rho_s / rho_w) d50 = 10.5 mm (Claudin & Andreotti 2006;
    # materials.sand.saturation_length, sph/bed_load.py)
    "multiphase_relaxed_bed_load_bed_continuity_spreading_contact_saturation": T21_SET
    + ["materials.sand.saturation_length=0.0105"],
    # the defaults with the bed (sand at c >= c2) a wall for k and eps (sph/turbulence.py)
    "harmonic_shields_bed_wall_c2": DEFAULTS + ["turbulence.bed_as_wall_above=c2"],
}


def bed_break_up(run) -> tuple[float, float]:
    """When the bed broke up [s]: the last log record in which every bed particle is still
    held or conveyed (n_frozen + n_conveyed as in the first record) and the first in which
    fewer are, the others freed to move by Eqs. 4-6; (last record's time, nan) if it never
    broke up. The top row switching between held and conveyed near the threshold is not a
    break-up."""
    log = read_log(run).dropna(subset=["n_frozen", "n_conveyed"])
    bound = log["n_frozen"] + log["n_conveyed"]
    broken = np.flatnonzero(bound.values < bound.values[0])
    if broken.size == 0:
        return float(log["t"].iloc[-1]), math.nan
    first = broken[0]
    return float(log["t"].iloc[max(first - 1, 0)]), float(log["t"].iloc[first])


def measure(run, theta: float, dx: float, window: float, until: float | None = None) -> dict:
    snaps = window_snapshots(run, window, until)
    fluxes = [channel.sediment_flux(a, b, LENGTH, POROSITY) for a, b in zip(snaps[:-1], snaps[1:])]
    q_s = float(np.mean(fluxes))
    q_velocity = float(np.mean([channel.band_mean([s], lambda t: t.u.values,
                                                  channel.PHASE_SEDIMENT, -1.0, 1.0)
                                * (1.0 - POROSITY) * _sediment_volume(s) / LENGTH
                                for s in snaps]))
    q_star = float(channel.einstein_number(q_s, G, D50, RHO_S, RHO_W))
    wong_parker = float(channel.wong_parker(theta))
    top = (-dx, 0.0)
    return {"theta": theta, "dx_m": dx,
            "window_s": f"{snaps[0].attrs['time']:.0f}-{snaps[-1].attrs['time']:.0f}",
            **dict(zip(["bed_intact_until_s", "bed_broke_up_at_s"], bed_break_up(run))),
            "q_s_m2_s": q_s, "q_s_from_velocity_m2_s": q_velocity, "q_star": q_star,
            "q_star_wong_parker": wong_parker,
            "q_star_mpm": float(channel.meyer_peter_mueller(theta)),
            "ratio_to_wong_parker": q_star / wong_parker if wong_parker > 0 else math.nan,
            "tau_momentum_Pa": channel.momentum_balance_stress(
                RHO_W, G, DEPTH, channel.slope_for_shields(theta, DEPTH, D50, RHO_S, RHO_W)),
            "tau_eq4_top_sand_row_Pa": channel.band_mean(
                snaps, lambda s: RHO_BED * s.nu.values * s.strain_rate.values,
                channel.PHASE_SEDIMENT, *top),
            "strain_rate_top_sand_row_1_s": channel.band_mean(
                snaps, lambda s: s.strain_rate.values, channel.PHASE_SEDIMENT, *top),
            "yield_stress_top_sand_row_Pa": channel.band_mean(
                snaps, lambda s: _yield_stress(s), channel.PHASE_SEDIMENT, *top),
            "frozen_fraction_top_sand_row": channel.band_mean(
                snaps, lambda s: s.frozen.values == 1, channel.PHASE_SEDIMENT, *top),
            "frozen_fraction_bed": channel.band_mean(
                snaps, lambda s: s.frozen.values == 1, channel.PHASE_SEDIMENT, -1.0, 1.0),
            # conveyed at the bed-load law's speed (frozen = 2, surface_transport: bed_load;
            # their velocity in the snapshot is zero, so q_s_from_velocity leaves them out)
            "conveyed_fraction_top_sand_row": channel.band_mean(
                snaps, lambda s: s.frozen.values == 2, channel.PHASE_SEDIMENT, *top),
            "sand_u_top_row_m_s": channel.band_mean(
                snaps, lambda s: s.u.values, channel.PHASE_SEDIMENT, *top),
            "sand_u_bottom_row_m_s": channel.band_mean(
                snaps, lambda s: s.u.values, channel.PHASE_SEDIMENT, -4 * dx, -3 * dx),
            "sand_above_bed_fraction": _fraction_above(snaps[-1], 0.0),
            "depth_mean_velocity_m_s": float(np.mean([channel.band_mean(
                [s], lambda t: t.u.values, channel.PHASE_WATER, 0.0, 1.0) for s in snaps]))}


def _yield_stress(snapshot):
    """Eq. 4's yield stress chi cos phi + max(p', 0) sin phi with the paper's chi = 10 Pa and
    phi = 41 deg, p' = p - rho_w g (eta - z) the effective pressure under a hydrostatic pore
    pressure below the water surface eta = 0.1 m (the uniform depth). [Pa]"""
    phi = math.radians(41.0)
    effective = snapshot.p.values - RHO_W * G * (DEPTH - snapshot.z.values)
    return 10.0 * math.cos(phi) + np.maximum(effective, 0.0) * math.sin(phi)


def _sediment_volume(snapshot) -> float:
    keep = (snapshot.phase.values == channel.PHASE_SEDIMENT) & (snapshot.kind.values == 0)
    return float(np.sum(snapshot.mass.values[keep] / snapshot.rho.values[keep]))


def _fraction_above(snapshot, level: float) -> float:
    """Share of the sediment volume above ``level`` (the initial bed surface)."""
    keep = (snapshot.phase.values == channel.PHASE_SEDIMENT) & (snapshot.kind.values == 0)
    volume = snapshot.mass.values[keep] / snapshot.rho.values[keep]
    return float(np.sum(volume[snapshot.z.values[keep] > level]) / np.sum(volume))


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--dx", type=float, default=0.0125)
    parser.add_argument("--theta", type=float, nargs="+", default=[0.02, 0.05, 0.1, 0.2, 0.4])
    parser.add_argument("--variant", nargs="+", default=["paper"], choices=list(VARIANTS))
    parser.add_argument("--end-time", type=float, default=40.0)
    parser.add_argument("--window", type=float, default=15.0)
    parser.add_argument("--interval", type=float, default=0.1,
                        help="snapshot interval [s]: sand must move < L/2 = 0.2 m in it")
    parser.add_argument("--until", type=float, default=None,
                        help="end of the measuring window [s] (default: the last snapshot), "
                             "for a window before the bed broke up")
    parser.add_argument("--measure-only", action="store_true")
    parser.add_argument("--start", choices=["plug", "log_law"], default="plug",
                        help="the water's start: the plug at the log law's depth mean (the "
                             "runs before), or the log law itself (needs a --tag)")
    parser.add_argument("--set", dest="extra", action="append", default=[], metavar="KEY=VALUE",
                        help="a scene setting added to the variant's (repeatable; a probe: "
                             "name it with --tag)")
    parser.add_argument("--tag", default="",
                        help="appended to the variant's name in the run directory and the "
                             "table, for a run with --set")
    args = parser.parse_args(argv)
    if (args.extra or args.start != "plug") and not args.tag:
        parser.error("--set and --start need a --tag, so that the probe's run does not "
                     "overwrite the variant's")
    rows = []
    for variant in args.variant:
        for theta in args.theta:
            name = variant + args.tag
            run = OUT / "bed_load" / f"{name}_dx{args.dx * 1000:g}mm_theta{theta:g}"
            if not args.measure_only:
                run_case("channel_sand_bed.yaml", run,
                         flow_settings(theta, args.dx, args.end_time, args.interval)
                         + (log_law_start(theta) if args.start == "log_law" else [])
                         + ["output.log_every=2000"] + VARIANTS[variant] + args.extra,
                         water_block=1)
            try:
                rows.append({"variant": name,
                             **measure(run, theta, args.dx, args.window, args.until)})
            except (OSError, IndexError) as error:
                print(f"{run.name}: not measured ({error})")
    if not rows:
        raise SystemExit(f"no run was measured: {OUT / 'bed_load.csv'} is left as it was")
    OUT.mkdir(parents=True, exist_ok=True)
    table = merged_table(OUT / "bed_load.csv", rows, ["variant", "dx_m", "theta"])
    table.to_csv(OUT / "bed_load.csv", index=False)
    columns = ["variant", "theta", "dx_m", "tau_momentum_Pa", "q_s_m2_s", "q_star",
               "q_star_wong_parker", "q_star_mpm", "tau_eq4_top_sand_row_Pa",
               "strain_rate_top_sand_row_1_s",
               "frozen_fraction_top_sand_row", "sand_u_top_row_m_s", "sand_u_bottom_row_m_s"]
    (OUT / "bed_load.md").write_text(table[columns].to_markdown(index=False, floatfmt=".3g") + "\n")
    print(pd.DataFrame(rows).T.to_string())
    fig, ax = plt.subplots(figsize=(5, 4))
    th = np.logspace(np.log10(0.015), np.log10(0.5), 200)
    ax.plot(th, channel.wong_parker(th), "k-", label="Wong & Parker (2006)")
    ax.plot(th, channel.meyer_peter_mueller(th), "k--", label="Meyer-Peter & Mueller (1948)")
    for (variant, dx), part in table.groupby(["variant", "dx_m"]):
        ax.plot(part.theta, np.maximum(np.abs(part.q_star), 1e-6), "o-",
                label=f"SPH {variant}, dx = {dx * 1000:g} mm")
    ax.set_xscale("log")
    ax.set_xticks([0.02, 0.05, 0.1, 0.2, 0.4], ["0.02", "0.05", "0.1", "0.2", "0.4"])
    ax.xaxis.set_minor_formatter(matplotlib.ticker.NullFormatter())
    ax.set_yscale("log")
    ax.set_ylim(1e-6, 10)
    ax.set_xlabel("Shields number theta")
    ax.set_ylabel("q* = q_s / sqrt((s-1) g d50^3)")
    ax.set_title("bed load of the paper's sand; |q*| < 1e-6 drawn at 1e-6", fontsize=9)
    ax.legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(OUT / "bed_load.png", dpi=150)


if __name__ == "__main__":
    main()
