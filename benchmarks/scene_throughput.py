"""Throughput of the pipeline's scenes in developed flow: the rigid-bed sill and T21 at the
default profile's and the paper's dx, on 1 and 2 threads.

    python benchmarks/scene_throughput.py [--cases sill_default t21_default ...]
        [--rounds 3] [--threads 1 2] [--profile] [--baseline-src DIR]
        [--current-set KEY=VALUE ...] [--timed-window SECONDS]

For each case the scene first runs from its initial state for its development time (the
flow through the buffers established, the Verlet list rebuilt at the rate of moving flow);
the live arrays are saved to benchmarks/results/states/ and reused by later calls. Each
timing then runs in its own process (``_scene_steps.py``: NUMBA_NUM_THREADS fixed before
numba starts) over a window of fixed simulated time from that state, alternating thread
counts and, with --baseline-src, the code of another source tree (its ``src`` directory put
first on PYTHONPATH, e.g. a ``git worktree`` of an older commit) over --rounds rounds; the
CSV holds medians over rounds. --current-set gives the current code's runs scene overrides
(an option the baseline lacks, e.g. materials.sand.skip_resting=true). --profile adds the share of a step spent outside compiled
code (cProfile over a second window; an upper bound, see ``_scene_steps.py``).

Writes benchmarks/results/scene_throughput.csv and scene_throughput.png (particle-steps/s
against particle count, every scene and thread count; with a baseline, its points too).
"""
import argparse
import json
import os
import subprocess
import sys
from pathlib import Path

import pandas as pd

HERE = Path(__file__).resolve().parent
RESULTS = HERE / "results"
STATES = RESULTS / "states"

# name: scene, dx [m], development time [s], timed window [s]. The paper's dx develops over
# a short time only (T21 at dx = 2 mm: about 25 min of wall time per simulated second).
CASES = {
    "sill_default": ("sill_fixed_bed", 0.01, 1.0, 0.1),
    "t21_default": ("t21_scour", 0.0125, 1.0, 0.1),
    "t21_8mm": ("t21_scour", 0.0085, 1.0, 0.05),
    "t21_5mm": ("t21_scour", 0.005, 1.0, 0.02),
    "sill_paper": ("sill_fixed_bed", 0.002, 0.02, 0.003),
    "t21_paper": ("t21_scour", 0.002, 0.02, 0.003),
    # development time None: the state is a checkpoint's (CHECKPOINT_STATES)
    "t21_5mm_late": ("t21_scour", 0.005, None, 0.05),
}
# the reference profile's T21 run at 5 mm (config/reference.yaml) at t = 65.2 s: the hole and
# the resting bed of a long run, which 1 s of flow from rest does not have
CHECKPOINT_STATES = {
    "t21_5mm_late": (HERE.parent / "results" / "checkpoints" / "t21_scour" / "dx5mm_70s"
                     / "checkpoint_000722395.pkl"),
}


def child(args, env_src=None, threads=1):
    env = {**os.environ, "NUMBA_NUM_THREADS": str(threads)}
    if env_src:
        env["PYTHONPATH"] = os.pathsep.join([str(env_src), env.get("PYTHONPATH", "")])
    out = subprocess.run([sys.executable, str(HERE / "_scene_steps.py"), *args], env=env,
                         capture_output=True, text=True)
    if out.returncode != 0:
        raise SystemExit(f"{' '.join(args)} failed:\n{out.stderr[-2000:]}")
    return json.loads(out.stdout.strip().splitlines()[-1])


def developed_state(case: str) -> Path:
    """The live arrays after the case's development time (made once, by this source tree)."""
    scene, dx, develop_s, _ = CASES[case]
    path = STATES / f"{case}.npz"
    if path.exists():
        return path
    STATES.mkdir(parents=True, exist_ok=True)
    if develop_s is None:
        return state_from_checkpoint(CHECKPOINT_STATES[case], path)
    print(f"{case}: developing {develop_s} s of flow", flush=True)
    child(["--scene", scene, "--dx", str(dx), "--state", str(path), "--develop-s",
           str(develop_s)], threads=os.cpu_count())
    return path


def state_from_checkpoint(checkpoint: Path, path: Path) -> Path:
    """The live arrays of a checkpoint's particle state, saved to ``path``."""
    from _scene_steps import save_state
    from scoursph.io.checkpoints import inspect_checkpoint
    if not checkpoint.exists():
        raise SystemExit(f"{checkpoint} is missing: it is written by the reference profile's "
                         f"T21 run (snakemake --cores 2 --configfile config/reference.yaml)")
    save_state(path, inspect_checkpoint(checkpoint)["state"])
    return path


def plot(table, path):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(figsize=(6.5, 4.2))
    for (scene, code, threads), group in table.groupby(["scene", "code", "threads"]):
        group = group.sort_values("particles")
        ax.plot(group["particles"], group["particle_steps_per_s"] / 1e6,
                "o-" if code == "current" else "s--",
                label=f"{scene}, {threads} thread(s), {code} code")
    ax.set(xscale="log", xlabel="particles (fluid, wall, buffers)",
           ylabel="million particle-steps / s",
           title="scoursph scenes in developed flow")
    ax.legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--cases", nargs="*", default=["sill_default", "t21_default",
                                                       "sill_paper", "t21_paper"],
                        choices=list(CASES))
    parser.add_argument("--rounds", type=int, default=3)
    parser.add_argument("--threads", type=int, nargs="*", default=[1, 2])
    parser.add_argument("--profile", action="store_true")
    parser.add_argument("--baseline-src", type=Path)
    parser.add_argument("--output", default="scene_throughput")
    parser.add_argument("--current-set", nargs="*", default=[], metavar="KEY=VALUE")
    parser.add_argument("--timed-window", type=float, default=None, metavar="SECONDS",
                        help="simulated time [s] of the timed window for every case, in place "
                             "of the case's own (a longer window averages the machine's noise)")
    args = parser.parse_args()
    if args.timed_window is not None and args.timed_window <= 0:
        parser.error(f"--timed-window must be a positive time in seconds, not {args.timed_window}")
    codes = [("current", None)] + ([("baseline", args.baseline_src)] if args.baseline_src
                                   else [])
    rows = []
    for case in args.cases:
        scene, dx, develop_s, window_s = CASES[case]
        window_s = args.timed_window or window_s
        state = developed_state(case)
        for round_ in range(args.rounds):
            for threads in args.threads:
                for code, src in codes:
                    overrides = [] if src else [f"--set={o}" for o in args.current_set]
                    r = child(["--scene", scene, "--dx", str(dx), "--state", str(state),
                               "--window-s", str(window_s), *overrides]
                              + (["--profile"] if args.profile else []), src, threads)
                    r.update(case=case, scene=scene, dx_m=dx, develop_s=develop_s,
                             threads=threads, code=code,
                             steps_per_s=r["steps"] / r["wall_s"],
                             particle_steps_per_s=r["particles"] * r["steps"] / r["wall_s"])
                    if args.profile:   # both from the profiled window: an upper bound,
                        # the profiler's own overhead lands on the Python side
                        r["python_share"] = 1.0 - r["compiled_s"] / r["profiled_wall_s"]
                    print(f"round {round_ + 1}, {case}, {code}, {threads} thread(s): "
                          f"{r['particles']} particles, {r['steps_per_s']:.1f} steps/s, "
                          f"{r['particle_steps_per_s'] / 1e6:.2f} M particle-steps/s, "
                          f"{r['rebuilds_per_step']:.3f} rebuilds/step"
                          + (f", Python {r['python_share']:.0%}" if args.profile else ""),
                          flush=True)
                    rows.append(r)
    columns = ["steps_per_s", "particle_steps_per_s", "rebuilds_per_step", "wall_s", "steps"]
    if args.profile:
        columns.append("python_share")
    table = (pd.DataFrame(rows)
             .groupby(["case", "scene", "dx_m", "develop_s", "particles", "threads", "code"],
                      as_index=False, dropna=False)[columns].median())
    RESULTS.mkdir(exist_ok=True)
    table.to_csv(RESULTS / f"{args.output}.csv", index=False)
    plot(table, RESULTS / f"{args.output}.png")
    print(table.to_string(index=False))
    if args.baseline_src:
        wide = table.pivot_table(index=["case", "threads"], columns="code",
                                 values="particle_steps_per_s")
        print("current / baseline:\n", (wide["current"] / wide["baseline"]).round(2))


if __name__ == "__main__":
    main()
