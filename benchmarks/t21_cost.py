"""Cost of the T21 scene per profile resolution: particles, steps/s and the projected wall
time of 1 s and 180 s of flow, from a window of steps after a warm-up.

    python benchmarks/t21_cost.py [--dx 0.002 ...] [--steps 200] [--threads 2]

Writes benchmarks/results/t21_cost.csv. The window starts from the initial state (flow not yet
developed) after a warm-up of 50 steps; dt is the first window's mean, so the projection
assumes it stays (the acoustic limit sets it: dt = 0.25 h / (c + |v|max)).
"""
import argparse
import time
from pathlib import Path

import numba
import pandas as pd

from scoursph.run import prepare
from scoursph.scene import load_scene

REPO = Path(__file__).resolve().parents[1]


def measure(dx: float, steps: int, warmup: int = 50) -> dict:
    scene = load_scene(REPO / "config/scenes/t21_scour.yaml", [f"resolution.dx={dx}"])
    state, model = prepare(scene)
    model.evaluate(state)
    for _ in range(warmup):
        model.step(state)
    simulated, started = 0.0, time.perf_counter()
    for _ in range(steps):
        simulated += model.step(state)[0]
    wall = time.perf_counter() - started
    rate = steps / wall
    dt = simulated / steps
    return {"dx_m": dx, "particles": state.n, "threads": numba.get_num_threads(),
            "steps_per_s": rate, "particle_steps_per_s": rate * state.n, "dt_s": dt,
            "wall_per_simulated_s": 1.0 / (dt * rate),
            "projected_180s_h": 180.0 / (dt * rate) / 3600.0}


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--dx", type=float, nargs="+", default=[0.0125, 0.0085, 0.002])
    parser.add_argument("--steps", type=int, default=200)
    parser.add_argument("--threads", type=int, default=0)
    args = parser.parse_args()
    if args.threads:
        numba.set_num_threads(args.threads)
    rows = []
    for dx in args.dx:
        rows.append(measure(dx, args.steps))
        print({k: (round(v, 4) if isinstance(v, float) else v) for k, v in rows[-1].items()},
              flush=True)
    out = REPO / "benchmarks/results/t21_cost.csv"
    out.parent.mkdir(parents=True, exist_ok=True)
    pd.DataFrame(rows).to_csv(out, index=False)


if __name__ == "__main__":
    main()
