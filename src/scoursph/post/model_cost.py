"""What a scene's model runs, and what each part costs per particle-step.

``sweep_costs`` builds the model of a scene, takes a few steps and times every sweep of
``Model.evaluate`` (and each component hook) on its own: the median of ``calls`` calls, after
JIT warm-up, times its calls per step (2 for the sweeps of the two-stage step, the measured
rebuild rate for the neighbour list). A component whose pair sums ride in a sweep of the
model (``force_terms``: k-epsilon in the force sweep; ``geometry_terms``: the concentration)
costs the difference between that sweep with and without its terms; the sweep's own row is
timed without them. ``OPTIONAL_TERMS`` says which terms a scene builds only when it needs
them, so the table can say what was left out and why.
"""
import statistics
import time

import numpy as np
import pandas as pd

from ..run import prepare
from ..sph import eos, walls
from ..sph.state import KIND_WALL

# component class -> (term, what makes a scene build it)
OPTIONAL_TERMS = {
    "KEpsilonTurbulence": ("k-epsilon turbulence", "turbulence block"),
    "GranularPhase": ("granular phase (Eqs. 3-6)", "sediment material"),
    "InflowBuffer": ("inflow buffer", "inflow block"),
    "OutflowBuffer": ("outflow buffer", "outflow block"),
}


def median_s(function, calls: int) -> float:
    function()
    times = []
    for _ in range(calls):
        start = time.perf_counter()
        function()
        times.append(time.perf_counter() - start)
    return statistics.median(times)


def sweep_costs(scene, calls: int = 20, steps: int = 20) -> pd.DataFrame:
    """One row per sweep: sweep, ms_per_call, calls_per_step, ns_per_particle_step, share of
    the step, pairs visited; then one row per optional term the scene did not build (cost 0,
    with the reason)."""
    s, m = prepare(scene)
    m.evaluate(s)
    for _ in range(3):
        m.step(s)
    builds, done = m.builds, m.steps_done
    step_s = median_s(lambda: m.step(s), steps)
    rebuilds = (m.builds - builds) / max(m.steps_done - done, 1)
    n, c = s.n, m.sound_speed
    wall = s.live("kind") == KIND_WALL
    count = m.count[:n].astype(np.int64)
    moving_pairs = int(count[~wall].sum())
    sweeps = {
        "neighbour list (rebuild)": (lambda: m.rebuild_neighbours(s), rebuilds, int(count.sum())),
        "equation of state": (lambda: eos.pressure_from_density(
            n, s.rho, s.rho_ref, s.kind, KIND_WALL, c, s.p), 2, 0),
        "walls (Adami)": (lambda: walls.wall_sweep(*m.wall_sweep_arguments), 2,
                          int(m.wall_blocks.lane_count.sum())),
    }
    def bare(sweep):
        return lambda: sweep(s, with_terms=False)

    if m.needs_geometry:
        sweeps["geometry (renormalization, grad v)"] = (bare(m.sweep_geometry), 2,
                                                        int(count[m.geometry_ids].sum()))
    sweeps["forces (continuity, momentum, XSPH)"] = (bare(m.sweep_forces), 2, moving_pairs)
    # the hook that adds a component's terms to a sweep: (sweep, its name, pairs visited)
    swept_by = {"geometry_terms": (m.sweep_geometry, "geometry",
                                   int(m.moving_count[:n][~wall].sum())),
                "force_terms": (m.sweep_forces, "forces", moving_pairs)}
    for component in m.components:
        name = type(component).__name__
        for hook, (sweep, sweep_name, pairs) in swept_by.items():
            if hasattr(component, hook):
                sweeps[f"{name} (in the {sweep_name} sweep)"] = (
                    lambda sweep=sweep: sweep(s), 2, pairs, bare(sweep))
        for hook in ("save_step_start", "after_geometry", "viscosity", "after_forces",
                     "advance", "end_of_step"):
            if hasattr(component, hook):
                per_step = 1 if hook in ("save_step_start", "end_of_step") else 2
                sweeps[f"{name}.{hook}"] = (
                    lambda c=component, k=hook: getattr(c, k)(m, s) if k != "advance"
                    else c.advance(m, s, 0.0), per_step, 0)
    rows = []
    for name, (function, per_step, pairs, *without) in sweeps.items():
        seconds = median_s(function, calls)
        if without:     # the cost of a component's terms in a model sweep
            seconds -= median_s(without[0], calls)
        rows.append({"sweep": name, "ms_per_call": 1e3 * seconds, "calls_per_step": per_step,
                     "ns_per_particle_step": 1e9 * seconds * per_step / n,
                     "share_of_step": seconds * per_step / step_s, "pairs": pairs,
                     "built": True, "note": ""})
    built = {type(c).__name__ for c in m.components}
    for name, (term, needs) in OPTIONAL_TERMS.items():
        if name not in built:
            rows.append({"sweep": term, "ms_per_call": 0.0, "calls_per_step": 0,
                         "ns_per_particle_step": 0.0, "share_of_step": 0.0, "pairs": 0,
                         "built": False, "note": f"not built: the scene has no {needs}"})
    table = pd.DataFrame(rows)
    table["particles"] = n
    table["step_ms"] = 1e3 * step_s
    table["ns_per_particle_step_of_step"] = 1e9 * step_s / n
    return table
