"""Cost of each sweep of a step and its pair-interaction rate (issue 3).

    python benchmarks/sweeps.py [--across 208] [--calls 20] [--scene sill_fixed_bed --dx 0.004]

Times each sweep of ``Model.evaluate`` separately on the dam break (paper's method) after JIT
warm-up: median of ``--calls`` calls. A pair interaction is one (i, j) entry of the neighbour
table visited by the sweep (for the neighbour list: one entry written; its cell scan tests
about 2.4 times as many candidates; its time includes the wall sweep's blocks). The wall sweep visits the fluid neighbours of the wall
particles that have some. With --scene, another scene (at --dx) is timed instead, and its
components' terms too (k-epsilon in the force sweep, the granular concentration in the
geometry sweep: the sweep with them less the sweep without), each counted over the pairs it
visits in the rows of the non-wall particles; per-particle hooks get no pair rate. The
timing is ``scoursph.post.model_cost.sweep_costs``, as the pipeline's model-cost table. Writes benchmarks/results/sweeps[_SCENE].csv and .png.
"""
import argparse
from pathlib import Path

import numpy as np

from scoursph.post.model_cost import sweep_costs
from scoursph.scene import load_scene

HERE = Path(__file__).resolve().parent
SCENES = HERE.parent / "config" / "scenes"


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--across", type=int, default=208)
    parser.add_argument("--calls", type=int, default=20)
    parser.add_argument("--scene", default="dam_break", help="a scene of config/scenes")
    parser.add_argument("--dx", type=float, default=None, help="[m], with --scene")
    args = parser.parse_args()
    dx = args.dx if args.dx else 0.1 / args.across
    scene = load_scene(SCENES / f"{args.scene}.yaml", [f"resolution.dx={dx}"])
    table = sweep_costs(scene, args.calls, args.calls)
    table = table[table["built"]].assign(
        pairs_per_s=lambda d: np.where(d["pairs"] > 0, d["pairs"] / (d["ms_per_call"] * 1e-3),
                                       np.nan))
    n, step_ms = int(table["particles"].iloc[0]), float(table["step_ms"].iloc[0])
    print(f"{n} particles, step {step_ms:.1f} ms ({n / step_ms * 1e-3:.2f} M particle-steps/s)")
    print(table[["sweep", "ms_per_call", "calls_per_step", "share_of_step", "pairs",
                 "pairs_per_s"]].to_string(index=False, float_format=lambda v: f"{v:.3g}"))
    (HERE / "results").mkdir(exist_ok=True)
    name = "sweeps" if args.scene == "dam_break" else f"sweeps_{args.scene}"
    table.rename(columns={"particles": "n_particles"}).assign(scene=args.scene).to_csv(
        HERE / "results" / f"{name}.csv", index=False)

    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(figsize=(7, 3.5))
    rated = table.dropna(subset=["pairs_per_s"])
    ax.barh(rated["sweep"], rated["pairs_per_s"] / 1e6)
    ax.axvline(300, color="grey", ls="--", lw=0.8, label="issue 3 floor, 300 M/s")
    ax.set(xlabel="million pair interactions / s", title=f"{args.scene}: sweeps at {n} particles")
    ax.legend()
    fig.tight_layout()
    fig.savefig(HERE / "results" / f"{name}.png", dpi=110)


if __name__ == "__main__":
    main()
