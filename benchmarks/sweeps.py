"""Cost of each sweep of a step and its pair-interaction rate (issue 3).

    python benchmarks/sweeps.py [--across 208] [--calls 20] [--scene sill_fixed_bed --dx 0.004]

Times each sweep of ``Model.evaluate`` separately on the dam break (paper's method) after JIT
warm-up: median of ``--calls`` calls. A pair interaction is one (i, j) entry of the neighbour
table visited by the sweep (for the neighbour list: one entry written; its cell scan tests
about 2.4 times as many candidates; its time includes the wall sweep's blocks). The wall sweep visits the fluid neighbours of the wall
particles that have some. With --scene, another scene (at --dx) is timed instead, and its
components' sweeps too (k-epsilon, granular phase), each counted over the pairs it visits
in the rows of the non-wall particles (``pair_sweeps`` of the component; its per-particle
hooks get no pair rate). Writes benchmarks/results/sweeps[_SCENE].csv and .png.
"""
import argparse
from pathlib import Path

import numpy as np
import pandas as pd

from scoursph.post.model_cost import median_s
from scoursph.run import prepare
from scoursph.scene import load_scene
from scoursph.sph import eos, walls
from scoursph.sph.state import KIND_WALL

HERE = Path(__file__).resolve().parent
SCENES = HERE.parent / "config" / "scenes"


def median_ms(function, calls):
    return 1e3 * median_s(function, calls)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--across", type=int, default=208)
    parser.add_argument("--calls", type=int, default=20)
    parser.add_argument("--scene", default="dam_break", help="a scene of config/scenes")
    parser.add_argument("--dx", type=float, default=None, help="[m], with --scene")
    args = parser.parse_args()
    dx = args.dx if args.dx else 0.1 / args.across
    scene = load_scene(SCENES / f"{args.scene}.yaml", [f"resolution.dx={dx}"])
    s, m = prepare(scene)
    for _ in range(3):
        m.step(s)
    n, c = s.n, m.sound_speed
    wall = s.live("kind") == KIND_WALL
    count = m.count[:n].astype(np.int64)
    moving_pairs = int(count[~wall].sum())
    sweeps = {
        # a full rebuild (find_neighbours itself rebuilds only every few steps), with the
        # wall sweep's blocks
        "neighbour list (rebuild)": (lambda: m.rebuild_neighbours(s), int(count.sum())),
        "equation of state": (lambda: eos.pressure_from_density(
            n, s.rho, s.rho_ref, s.kind, KIND_WALL, c, s.p), 0),
        "walls (Adami)": (lambda: walls.wall_sweep(*m.wall_sweep_arguments),
                          int(m.wall_blocks.lane_count.sum())),
        "geometry (renormalization, grad v)": (lambda: m.sweep_geometry(s),
                                               int(count[m.geometry_ids].sum())),
        "forces (continuity, momentum, XSPH)": (lambda: m.sweep_forces(s), moving_pairs),
    }
    row_pairs = {"all": moving_pairs, "moving": int(m.moving_count[:n][~wall].sum())}
    for component in m.components:          # k-epsilon, granular phase (other scenes)
        for hook in ("after_geometry", "viscosity", "after_forces"):
            if hasattr(component, hook):    # per-particle hooks: no pair rate
                pairs = row_pairs.get(getattr(component, "pair_sweeps", {}).get(hook), 0)
                sweeps[f"{type(component).__name__}.{hook}"] = (
                    lambda c=component, k=hook: getattr(c, k)(m, s), pairs)
    builds, steps = m.builds, m.steps_done
    step_ms = median_ms(lambda: m.step(s), args.calls)
    rebuilds_per_step = (m.builds - builds) / (m.steps_done - steps)
    rows = []
    for name, (function, pairs) in sweeps.items():
        ms = median_ms(function, args.calls)
        per_step = rebuilds_per_step if name.startswith("neighbour list") else 2
        rows.append({"sweep": name, "ms_per_call": ms, "calls_per_step": per_step,
                     "share_of_step": per_step * ms / step_ms, "pairs": pairs,
                     "pairs_per_s": pairs / (ms * 1e-3) if pairs else np.nan})
    table = pd.DataFrame(rows)
    print(f"{n} particles, step {step_ms:.1f} ms ({n / step_ms * 1e-3:.2f} M particle-steps/s)")
    print(table.to_string(index=False, float_format=lambda v: f"{v:.3g}"))
    (HERE / "results").mkdir(exist_ok=True)
    name = "sweeps" if args.scene == "dam_break" else f"sweeps_{args.scene}"
    table.assign(n_particles=n, step_ms=step_ms, scene=args.scene).to_csv(
        HERE / "results" / f"{name}.csv", index=False)

    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(figsize=(7, 3.5))
    rated = table.dropna()
    ax.barh(rated["sweep"], rated["pairs_per_s"] / 1e6)
    ax.axvline(300, color="grey", ls="--", lw=0.8, label="issue 3 floor, 300 M/s")
    ax.set(xlabel="million pair interactions / s (2 threads)", title=f"{args.scene}: sweeps at {n} particles")
    ax.legend()
    fig.tight_layout()
    fig.savefig(HERE / "results" / f"{name}.png", dpi=110)


if __name__ == "__main__":
    main()
