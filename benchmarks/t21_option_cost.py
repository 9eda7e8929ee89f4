"""Cost of the bed options in T21: median time per step of the mobile-bed set with and
without each option, from the scene's initial state (12.5 mm, one thread).

    NUMBA_NUM_THREADS=1 python benchmarks/t21_option_cost.py [--rounds 3] [--steps 400]

The variants are t21_scour.yaml with its pair contact, multiphase pair and (relaxed)
summation density switched off in turn. Each variant is built in this process (the compiled sweeps are cached), warmed up by one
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
# t21_scour.yaml carries the three options; the variants switch them off in turn, from the
# last added (the mobile-bed set with the log-law wall function is the scene's rest)
WITHOUT_SUMMATION = ["materials.sand.density_rule=continuity",
                     "materials.sand.density_relaxation_time=0"]
WITHOUT_MULTIPHASE = WITHOUT_SUMMATION + ["numerics.pressure_term=monaghan",
                                          "numerics.continuity=mass"]
WITHOUT_CONTACT = WITHOUT_MULTIPHASE + ["numerics.pair_contact=0"]
VARIANTS = {"set": WITHOUT_CONTACT, "+ pair contact": WITHOUT_MULTIPHASE,
            "+ pair contact + multiphase pair": WITHOUT_SUMMATION,
            "+ ... + relaxed summation density (the scene)": []}


def step_time(settings, steps):
    state, model = prepare(load_scene(SCENE, ["resolution.dx=0.0125"] + settings))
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
