"""Cost of each sweep of a step and its pair-interaction rate (issue 3).

    python benchmarks/sweeps.py [--across 208] [--calls 20]

Times each sweep of ``Model.evaluate`` separately on the dam break (paper's method) after JIT
warm-up: median of ``--calls`` calls. A pair interaction is one (i, j) entry of the neighbour
table visited by the sweep. Writes benchmarks/results/sweeps.csv and sweeps.png.
"""
import argparse
import statistics
import time
from pathlib import Path

import numpy as np
import pandas as pd

from scoursph.run import prepare
from scoursph.scene import load_scene
from scoursph.sph import eos, forces, walls
from scoursph.sph.correction import geometry_sweep
from scoursph.sph.state import KIND_WALL

HERE = Path(__file__).resolve().parent
SCENE = HERE.parent / "config" / "scenes" / "dam_break.yaml"


def median_ms(function, calls):
    function()
    times = []
    for _ in range(calls):
        start = time.perf_counter()
        function()
        times.append(time.perf_counter() - start)
    return 1e3 * statistics.median(times)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--across", type=int, default=208)
    parser.add_argument("--calls", type=int, default=20)
    args = parser.parse_args()
    scene = load_scene(SCENE, [f"resolution.dx={0.1 / args.across}"])
    s, m = prepare(scene)
    for _ in range(3):
        m.step(s)
    n, h, c = s.n, m.h, m.sound_speed
    wall = s.live("kind") == KIND_WALL
    count = m.count[:n].astype(np.int64)
    sweeps = {
        "neighbour list": (lambda: m.find_neighbours(s), int(count.sum())),
        "equation of state": (lambda: eos.pressure_from_density(
            n, s.rho, s.rho_ref, s.kind, KIND_WALL, c, s.p), 0),
        "walls (Adami)": (lambda: walls.wall_sweep(
            n, s.x, s.z, s.u, s.w, s.rho, s.p, s.rho_ref, s.kind, KIND_WALL, m.neighbours,
            m.count, h, m.period_x, *m.gravity, c, m.slip_sign, m.walls_only_push,
            s.u_grad, s.w_grad, s.u_mirror, s.w_mirror), int(count[wall].sum())),
        "geometry (renormalization, grad v)": (lambda: geometry_sweep(
            n, s.x, s.z, m.volume, s.u_grad, s.w_grad, m.neighbours, m.count, h, m.period_x,
            m.min_determinant, s.m11, s.m12, s.m21, s.m22, s.dudx, s.dudz, s.dwdx, s.dwdz),
            int(count.sum())),
        "forces (continuity, momentum, XSPH)": (lambda: forces.force_sweep(
            n, s.x, s.z, s.u, s.w, s.u_grad, s.w_grad, s.u_mirror, s.w_mirror, s.rho, s.p,
            s.mass, m.volume, m.p_over_rho2, m.density_excess, m.fluid_flag, s.rho_ref, s.nu,
            m.neighbours, m.count, h, m.period_x,
            s.m11, s.m12, s.m21, s.m22, m.stress_divergence, m.walls_only_push, s.txx, s.txz,
            s.tzz, *m.gravity, c, m.diffusion_coef, m.numerics["artificial_viscosity"],
            m.numerics["xsph"], m.contact_radius, m.contact_coef, s.ax, s.az, s.drho, s.xsph_u, s.xsph_w), int(count[~wall].sum())),
    }
    step_ms = median_ms(lambda: m.step(s), args.calls)
    rows = []
    for name, (function, pairs) in sweeps.items():
        ms = median_ms(function, args.calls)
        rows.append({"sweep": name, "ms_per_call": ms, "calls_per_step": 2,
                     "share_of_step": 2 * ms / step_ms, "pairs": pairs,
                     "pairs_per_s": pairs / (ms * 1e-3) if pairs else np.nan})
    table = pd.DataFrame(rows)
    print(f"{n} particles, step {step_ms:.1f} ms ({n / step_ms * 1e-3:.2f} M particle-steps/s)")
    print(table.to_string(index=False, float_format=lambda v: f"{v:.3g}"))
    (HERE / "results").mkdir(exist_ok=True)
    table.assign(n_particles=n, step_ms=step_ms).to_csv(HERE / "results" / "sweeps.csv", index=False)

    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(figsize=(7, 3.5))
    rated = table.dropna()
    ax.barh(rated["sweep"], rated["pairs_per_s"] / 1e6)
    ax.axvline(300, color="grey", ls="--", lw=0.8, label="issue 3 floor, 300 M/s")
    ax.set(xlabel="million pair interactions / s (2 threads)", title=f"sweeps at {n} particles")
    ax.legend()
    fig.tight_layout()
    fig.savefig(HERE / "results" / "sweeps.png", dpi=110)


if __name__ == "__main__":
    main()
