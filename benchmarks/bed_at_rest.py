"""A sediment bed under still water, 60 s: does it stay at rest? (mobile-bed checks)

    python benchmarks/bed_at_rest.py [--dx 0.0125 0.01 0.005] [--interface same_phase ...]
        [--freeze on off] [--pressure-term monaghan ...] [--end-time 60] [--jobs 2]
        [--set KEY=VALUE ... --tag _name]

Runs config/scenes/sediment_bed_still_water.yaml once per combination (one thread each,
``--jobs`` at a time, run directories under results/verification/bed_at_rest/) and measures
with ``scoursph.post.bed_at_rest`` at every snapshot: the shift of the sand surface and of the
water surface in dx, the effective pressure of every sand row against its submerged weight
(rho_b - rho_w) g d, and the water's pressure against rho_w g (eta - z) (and its gradient
against rho_w g, with the level above the top row + dx/2 where its line reaches p = 0). The effective pressure is measured as the SPH
pressure less the hydrostatic pore pressure; with ``--yield-pressure bed_depth`` Eq. 4 takes
the submerged weight itself (``sph.bed_depth``) and the SPH value only drives the motion.
The targets (mobile-bed
issue, section 1): surfaces within 0.1 dx, every sand row within 10 %, the water within 5 %.
``--water-column``: the same tank with water in place of the sand (the free surface's own
settling). Writes results/verification/bed_at_rest.csv (the last snapshot of every run) and
bed_at_rest.png (the two surface shifts against time).
"""
import argparse
import itertools
import os
import subprocess
import sys
import time
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np
import pandas as pd

from scoursph.io import read_snapshot, snapshot_count
from scoursph.post.bed_at_rest import (KIND_FLUID, PHASE_WATER, lattice_rows, rest_state,
                                       row_means, volume_depth_change)
from scoursph.scene import load_scene
from scoursph.sph.granular import yield_pressure_of

REPO = Path(__file__).resolve().parents[1]
SCENE = REPO / "config/scenes/sediment_bed_still_water.yaml"
OUT = REPO / "results/verification"
RHO_W, RHO_B, G = 1000.0, 1990.0, 9.81


def case_name(dx, interface, freeze, pressure_term, yield_pressure, continuity="mass"):
    return (f"dx{dx * 1000:g}mm_{interface}_freeze-{freeze}_{pressure_term}_{yield_pressure}"
            + ("" if continuity == "mass" else f"_{continuity}-continuity"))


def run_case(dx, interface, freeze, pressure_term, yield_pressure, continuity, end_time,
             reuse=False, extra=(), tag=""):
    run = OUT / "bed_at_rest" / (case_name(dx, interface, freeze, pressure_term, yield_pressure,
                                           continuity) + tag)
    settings = [f"resolution.dx={dx}", f"output.end_time={end_time}", "output.interval=5",
                f"numerics.density_diffusion_interface={interface}",
                f"numerics.pressure_term={pressure_term}", f"numerics.continuity={continuity}",
                f"materials.sand.yield_pressure={yield_pressure}",
                f"materials.sand.freeze_unyielded={'true' if freeze == 'on' else 'false'}",
                *extra]
    command = [sys.executable, "-m", "scoursph.cli", "run", str(SCENE), "--out", str(run),
               "--threads", "1", "--quiet"] + [a for s in settings for a in ("--set", s)]
    if reuse and (run / "particles.h5").exists():
        print(f"{run.name}: reused", flush=True)
        return run, float("nan"), settings
    started = time.perf_counter()
    done = subprocess.run(command, capture_output=True, text=True,
                          env={**os.environ, "NUMBA_NUM_THREADS": "1"})
    wall = time.perf_counter() - started
    print(f"{run.name}: exit {done.returncode}, {wall:.0f} s wall "
          f"{done.stdout.strip().splitlines()[-1] if done.stdout.strip() else done.stderr[-300:]}",
          flush=True)
    return run, wall, settings


def water_column(dx, end_time):
    """The same tank with water in place of the sand (one water column 0.15 m deep): the shift
    of its top row and of its surface by volume, in dx, at every snapshot."""
    run = OUT / "bed_at_rest" / f"dx{dx * 1000:g}mm_water_column"
    settings = [f"resolution.dx={dx}", f"output.end_time={end_time}", "output.interval=5",
                "fluid.0.material=water"]
    command = [sys.executable, "-m", "scoursph.cli", "run", str(SCENE), "--out", str(run),
               "--threads", "1", "--quiet"] + [a for s in settings for a in ("--set", s)]
    subprocess.run(command, check=True, env={**os.environ, "NUMBA_NUM_THREADS": "1"})
    first = read_snapshot(run, 0)
    rows = lattice_rows(first, PHASE_WATER, dx)
    top0 = row_means(first, rows, ["z"])["z"][0]
    depth0 = top0 + dx - first.z.values[first.kind.values == KIND_FLUID].min()
    for k in range(1, snapshot_count(run)):
        snapshot = read_snapshot(run, k)
        top = row_means(snapshot, rows, ["z"])["z"][0]
        print(f"water column, dx = {dx * 1000:g} mm, t = {float(snapshot.attrs['time']):5.1f} s: "
              f"top row {(top - top0) / dx:+.3f} dx, surface by volume "
              f"{volume_depth_change(first, snapshot, depth0) / dx:+.4f} dx")


def measure(run, dx, settings):
    """The rest state at every snapshot of a run: with the SPH pressure less the pore
    pressure, and with the pressure the model's Eq. 4 takes (last snapshot)."""
    first = read_snapshot(run, 0)
    states = [rest_state(first, read_snapshot(run, k), dx, RHO_W, RHO_B, G)
              for k in range(1, snapshot_count(run))]
    last = read_snapshot(run, snapshot_count(run) - 1)
    eq4 = yield_pressure_of(load_scene(SCENE, settings),
                            *(last[name].values for name in ("x", "z", "p", "phase", "kind")))
    return states, rest_state(first, last, dx, RHO_W, RHO_B, G, eq4)


def row_of(case, states, eq4, wall):
    dx, interface, freeze, pressure_term, yield_pressure, continuity = case
    last = states[-1]
    effective, water = np.abs(last.effective_error()), np.abs(last.water_error())
    return {"dx_m": dx, "density_diffusion_interface": interface, "freeze_unyielded": freeze,
            "pressure_term": pressure_term, "yield_pressure": yield_pressure,
            "continuity": continuity, "time_s": round(last.time, 3),
            "sand_surface_shift_dx": last.sand_surface_shift / dx,
            "water_surface_shift_dx": last.water_surface_shift / dx,
            "largest_sand_surface_shift_dx": max(abs(s.sand_surface_shift) for s in states) / dx,
            "largest_water_surface_shift_dx": max(abs(s.water_surface_shift) for s in states) / dx,
            "water_volume_surface_shift_dx": last.water_volume_surface_shift / dx,
            "largest_water_volume_surface_shift_dx":
                max(abs(s.water_volume_surface_shift) for s in states) / dx,
            "top_row_effective_pressure_Pa": last.effective_pressure[0],
            "top_row_submerged_weight_Pa": last.submerged_weight[0],
            "largest_effective_pressure_error": effective.max(),
            "largest_effective_pressure_error_below_top_row": effective[1:].max(),
            "top_row_eq4_pressure_Pa": eq4.effective_pressure[0],
            "largest_eq4_pressure_error": np.abs(eq4.effective_error()).max(),
            "largest_water_pressure_error": water.max(),
            "largest_water_pressure_error_below_top_row": water[1:].max(),
            "water_pressure_gradient_error": last.water_gradient_error(),
            "pressure_surface_offset_dx": last.pressure_surface_offset() / dx,
            "wall_time_s": wall}


def plot(series, path):
    fig, axes = plt.subplots(1, 2, figsize=(11, 4), sharex=True)
    for name, (dx, states) in series.items():
        t = [s.time for s in states]
        line, = axes[0].plot(t, [s.sand_surface_shift / dx for s in states], label=name)
        axes[1].plot(t, [s.water_surface_shift / dx for s in states], color=line.get_color())
        axes[1].plot(t, [s.water_volume_surface_shift / dx for s in states], ls="--",
                     color=line.get_color())
    for ax, what in zip(axes, ("sand surface", "water surface")):
        ax.axhspan(-0.1, 0.1, color="0.9", label="target: within 0.1 dx")
        ax.set(xlabel="t [s]", ylabel=f"{what} shift [dx]", title=f"{what}, bed at rest")
    axes[1].set_title("water surface: top row + dx/2 (solid), bed + volume / width (dashed)",
                      fontsize=8)
    axes[0].legend(fontsize=6)
    fig.suptitle("sediment_bed_still_water.yaml: d50 1.8 mm sand (rho_b 1990 kg/m^3) under "
                 "0.1 m of still water; effective pressure = SPH p - pore p", fontsize=9)
    fig.tight_layout()
    fig.savefig(path, dpi=120)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--dx", type=float, nargs="+", default=[0.0125, 0.01, 0.005])
    parser.add_argument("--interface", nargs="+",
                        default=["same_phase", "pair_mean", "own_reference"])
    parser.add_argument("--freeze", nargs="+", default=["on", "off"], choices=["on", "off"])
    parser.add_argument("--pressure-term", nargs="+", default=["monaghan"])
    parser.add_argument("--yield-pressure", nargs="+", default=["effective"])
    parser.add_argument("--continuity", nargs="+", default=["mass"], choices=["mass", "volume"])
    parser.add_argument("--end-time", type=float, default=60.0)
    parser.add_argument("--jobs", type=int, default=2)
    parser.add_argument("--set", dest="extra", action="append", default=[],
                        metavar="KEY=VALUE", help="a scene setting for every case (repeatable; "
                        "give a --tag, which also names the run directories)")
    parser.add_argument("--tag", default="",
                        help="suffix of the CSV and PNG names and, with --set, the run directories")
    parser.add_argument("--reuse", action="store_true",
                        help="measure a case's finished run directory instead of rerunning it")
    parser.add_argument("--water-column", action="store_true",
                        help="run the tank with water in place of the sand at each --dx and "
                        "print its top row's shift and its surface by volume, nothing else")
    args = parser.parse_args()
    if args.water_column:
        for dx in args.dx:
            water_column(dx, args.end_time)
        return
    cases = list(itertools.product(args.dx, args.interface, args.freeze, args.pressure_term,
                                   args.yield_pressure, args.continuity))
    with ThreadPoolExecutor(args.jobs) as pool:
        runs = list(pool.map(lambda c: run_case(*c, args.end_time, args.reuse, args.extra,
                                                args.tag if args.extra else ""), cases))
    rows, series = [], {}
    for case, (run, wall, settings) in zip(cases, runs):
        try:
            states, eq4 = measure(run, case[0], settings)
        except (OSError, KeyError, ValueError, IndexError) as error:
            print(f"{run.name}: no measurement ({error})")
            continue
        rows.append(row_of(case, states, eq4, wall))
        series[run.name] = (case[0], states)
    table = pd.DataFrame(rows)
    OUT.mkdir(parents=True, exist_ok=True)
    table.to_csv(OUT / f"bed_at_rest{args.tag}.csv", index=False, float_format="%.4g")
    plot(series, OUT / f"bed_at_rest{args.tag}.png")
    with pd.option_context("display.width", 250, "display.max_columns", 30):
        print(table.round(3).to_string(index=False))


if __name__ == "__main__":
    main()
