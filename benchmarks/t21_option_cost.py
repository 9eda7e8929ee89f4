"""Cost of the bed options in T21: median time per step of the mobile-bed set with and
without each option, from the scene's initial state (12.5 mm, one thread).

    NUMBA_NUM_THREADS=1 python benchmarks/t21_option_cost.py [--rounds 3] [--steps 400]

Each variant is built in this process (the compiled sweeps are cached), warmed up by one
evaluation and 3 steps, and timed over --steps steps; the variants alternate over --rounds
rounds and the medians are compared as ratios to the set without the options. From the
initial state, not from a developed flow: ``scene_throughput.py`` starts from a saved state
of the default options, where switching the bed's density rule on sets off a transient that
its window measures instead of the option. Writes benchmarks/results/t21_option_cost.csv and
.png.
"""
import argparse
import time
from pathlib import Path

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np
import pandas as pd

from scoursph.run import prepare
from scoursph.scene import load_scene

HERE = Path(__file__).resolve().parent
SCENE = HERE.parent / "config/scenes/t21_scour.yaml"
# the mobile-bed set with the log-law wall function (docs/t21_scour.md)
MOBILE_BED_SET = ["resolution.dx=0.0125", "materials.sand.yield_pressure=bed_depth",
                  "materials.sand.freeze_flow_test=shields",
                  "numerics.interface_viscosity=harmonic",
                  "numerics.density_diffusion_interface=same_phase",
                  "gravity=[0.08436, -9.80964]", "inflow.0.regulation=net_discharge",
                  "outflow.0.velocity=hold_depth", "numerics.wall_roughness=0.0045",
                  "numerics.bed_roughness=0.0045"]
CONTACT = ["numerics.pair_contact=0.01"]
MULTIPHASE = ["numerics.pressure_term=colagrossi_landrini", "numerics.continuity=volume"]
VARIANTS = {"set": [], "+ pair contact": CONTACT,
            "+ pair contact + multiphase pair": CONTACT + MULTIPHASE,
            "+ ... + summation density": CONTACT + MULTIPHASE
            + ["materials.sand.density_rule=summation"]}


def step_time(settings, steps):
    state, model = prepare(load_scene(SCENE, MOBILE_BED_SET + settings))
    model.evaluate(state)
    for _ in range(3):
        model.step(state)
    started = time.perf_counter()
    for _ in range(steps):
        model.step(state)
    return (time.perf_counter() - started) / steps


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--rounds", type=int, default=3)
    parser.add_argument("--steps", type=int, default=400)
    args = parser.parse_args()
    times = {name: [] for name in VARIANTS}
    for _ in range(args.rounds):
        for name, settings in VARIANTS.items():
            times[name].append(step_time(settings, args.steps))
    reference = np.median(times["set"])
    table = pd.DataFrame([{"variant": name, "median_ms_per_step": 1e3 * np.median(t),
                           "steps_per_s_vs_set": reference / np.median(t), "rounds": len(t)}
                          for name, t in times.items()])
    out = HERE / "results"
    out.mkdir(exist_ok=True)
    table.to_csv(out / "t21_option_cost.csv", index=False, float_format="%.4g")
    fig, ax = plt.subplots(figsize=(7, 3))
    ax.barh(table.variant, table.steps_per_s_vs_set)
    ax.axvline(1.0, color="0.5", lw=0.8)
    ax.set(xlabel="steps per second / the set's [-]",
           title=f"T21, dx = 12.5 mm, 1 thread, first {args.steps} steps, "
                 f"median of {args.rounds}")
    fig.tight_layout()
    fig.savefig(out / "t21_option_cost.png", dpi=120)
    print(table.round(3).to_string(index=False))


if __name__ == "__main__":
    main()
