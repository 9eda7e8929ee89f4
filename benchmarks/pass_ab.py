"""Same-process A/B of three per-step passes of T21 against another source tree's versions:
the Shields flow test (``rheology.held_by_water_stress``), the resting bed's wake check
(``resting_sediment.wake_disturbed``) and the outlet's strip depth
(``OutflowBuffer.strip_depth``).

    python benchmarks/pass_ab.py --baseline-src DIR [--case t21_5mm_late] [--calls 300]

From the case's state (``scene_throughput.py``) the scene takes 30 steps; then both versions
of each pass are called on the same arrays, --calls times per round, 3 rounds, and the median
time per call is written to benchmarks/results/pass_ab.csv (and .png), beside the time of a
whole step in the same process and whether both versions give the same output. Thread count:
NUMBA_NUM_THREADS. Timing a pass alone, side by side in one process, sees a saving of 0.1 ms
that the noise of whole-run timings on a shared machine hides (per-round ratios 0.84-1.26).
"""
import argparse
import importlib.util
import os
import sys
import tempfile
import time
from pathlib import Path

import numpy as np
import pandas as pd

from _scene_steps import SCENES, load_state, run_window
from scene_throughput import CASES, RESULTS, developed_state
from scoursph.post.model_cost import median_s
from scoursph.scene import load_scene
from scoursph.sph import open_boundaries, resting_sediment, rheology
from scoursph.sph.granular import GranularPhase
from scoursph.sph.resting_sediment import RestingSediment
from scoursph.sph.state import KIND_FLUID, PHASE_SEDIMENT


def baseline_module(src: Path, name: str):
    """``scoursph.sph.<name>`` of another tree, its relative imports taken from this one
    (the passes compared call nothing else that changed), compiled without numba's cache."""
    text = (src / "scoursph" / "sph" / f"{name}.py").read_text()
    path = Path(tempfile.mkdtemp()) / f"baseline_{name}.py"
    # compiled afresh: numba's cache cannot find a module loaded from a path
    path.write_text(text.replace("from .", "from scoursph.sph.")
                    .replace("cache=True", "cache=False"))
    spec = importlib.util.spec_from_file_location(f"baseline_{name}", path)
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--baseline-src", type=Path, required=True)
    parser.add_argument("--case", default="t21_5mm_late", choices=list(CASES))
    parser.add_argument("--calls", type=int, default=300)
    args = parser.parse_args()
    RESULTS.mkdir(exist_ok=True)
    old_rheology = baseline_module(args.baseline_src, "rheology")
    old_resting = baseline_module(args.baseline_src, "resting_sediment")
    old_open = baseline_module(args.baseline_src, "open_boundaries")
    old_open.depth_profile = baseline_module(args.baseline_src, "free_surface").depth_profile

    scene_name, dx, _, _ = CASES[args.case]
    scene = load_scene(SCENES / f"{scene_name}.yaml", [f"resolution.dx={dx}"])
    s, model = load_state(developed_state(args.case), scene)
    model.evaluate(s)
    for _ in range(30):
        model.step(s)
    start = time.perf_counter()
    steps, _ = run_window(model, s, CASES[args.case][3])
    step_ms = (time.perf_counter() - start) / steps * 1e3
    granular = next(c for c in model.components if isinstance(c, GranularPhase))
    resting = next(c for c in model.components if isinstance(c, RestingSediment))
    outlet = next(c for c in model.components if isinstance(c, open_boundaries.OutflowBuffer))

    n = s.n
    flow_test_args = (
        s.x, s.z, s.kind, KIND_FLUID, s.phase, PHASE_SEDIMENT, s.conc, granular.freeze_above,
        granular.surface_depth, granular.surface_layer, s.mass, s.rho, s.u, s.w, s.k,
        s.strain_rate, model.neighbours, model.moving_count, model.period_x, model.h,
        granular.rho_water, granular.water_viscosity, granular.sqrt_c_mu,
        model.bed_friction_velocity2, float(model.bed_roughness > 0.0),
        granular.critical_stress, granular.mc_capped, int(granular.bed_load))

    def outputs():
        return (np.zeros(n), np.zeros(n, np.int8), np.zeros(n), np.zeros(n),
                np.zeros(n, np.int8))

    new_out, old_out = outputs(), outputs()

    def wake(check):
        ids, flags = resting.resting_ids.copy(), resting.resting.copy()
        woken = resting.woken_ids.copy()
        return lambda: check(ids.copy(), s.frozen, model.neighbours, model.moving_count,
                             flags.copy(), woken)

    passes = {
        "Shields flow test": (
            lambda: rheology.held_by_water_stress(n, model.moving_ids, *flow_test_args,
                                                  *new_out),
            lambda: old_rheology.held_by_water_stress(n, *flow_test_args, *old_out),
            2),
        "wake check": (wake(resting_sediment.wake_disturbed),
                       wake(old_resting.wake_disturbed), 1),
        "outlet strip depth": (lambda: outlet.strip_depth(s),
                               lambda: old_open.OutflowBuffer.strip_depth(outlet, s), 1),
    }
    rows = []
    for name, (current, baseline, per_step) in passes.items():
        times = {"current": [], "baseline": []}
        for _ in range(3):
            times["current"].append(1e3 * median_s(current, args.calls))
            times["baseline"].append(1e3 * median_s(baseline, args.calls))
        # the same output: the flow test's arrays, the others' return values
        same = (all(np.array_equal(a, b) for a, b in zip(new_out, old_out))
                if name == "Shields flow test" else current() == baseline())
        current_ms, baseline_ms = np.median(times["current"]), np.median(times["baseline"])
        rows.append({"pass": name, "calls_per_step": per_step, "baseline_ms": baseline_ms,
                     "current_ms": current_ms,
                     "saved_share_of_step": per_step * (baseline_ms - current_ms) / step_ms,
                     "same_output": same})
    table = pd.DataFrame(rows).assign(
        case=args.case, particles=n, resting=int(resting.resting_ids.size),
        threads=int(os.environ.get("NUMBA_NUM_THREADS", os.cpu_count())), step_ms=step_ms)
    threads = table["threads"].iloc[0]
    stem = RESULTS / f"pass_ab_{args.case}_{threads}threads"
    table.to_csv(f"{stem}.csv", index=False)
    print(table.to_string(index=False))
    print(f"whole step {step_ms:.2f} ms; the three passes save "
          f"{table['saved_share_of_step'].sum():.1%} of it")
    plot(table, f"{stem}.png")


def plot(table, path):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(figsize=(6.0, 3.4))
    y = np.arange(len(table))
    ax.barh(y + 0.2, table["baseline_ms"], height=0.4, label="baseline")
    ax.barh(y - 0.2, table["current_ms"], height=0.4, label="current")
    ax.set(yticks=y, yticklabels=table["pass"], xlabel="median time per call [ms]",
           title=f"{table['case'].iloc[0]}, {table['threads'].iloc[0]} thread(s); "
                 f"step {table['step_ms'].iloc[0]:.2f} ms")
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


if __name__ == "__main__":
    sys.exit(main())
