"""Throughput of the dam break with the paper's method at about 10k, 40k and 90k particles
on 1 and 2 threads (issue 2). Writes benchmarks/results/throughput.csv and throughput.png.

    python benchmarks/throughput.py [--steps 20] [--repeats 3] [--rounds 3]

Each size runs in its own process, --rounds times; within it the 1- and 2-thread runs take
turns repeat by repeat (numba.set_num_threads, see _dam_break_steps.py). wall_s is the median
over repeats of a fixed number of steps after JIT warm-up; a step is one full two-stage time
step. particle_steps_per_s counts all particles, walls included. The CSV holds the medians
over rounds, and the 2-thread speed-up is the median over rounds of each round's side-by-side
ratio (speedup.csv): with the two counts timed in separate processes minutes apart, a slow
spell of this shared machine had moved the speed-up at 12.5k particles between 1.46 and 1.9.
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
SIZES = {"10k": 68, "40k": 138, "90k": 208}   # particles across a (2 N^2 fluid + walls)


def measure(across, threads, steps, repeats, extra=(), alternate=()):
    """One child process on `threads` threads; with `alternate`, the thread counts it takes
    turns with (see _dam_break_steps.py)."""
    env = {**os.environ, "NUMBA_NUM_THREADS": str(threads)}
    cmd = [sys.executable, str(HERE / "_dam_break_steps.py"), "--across", str(across),
           "--steps", str(steps), "--repeats", str(repeats)]
    if alternate:
        cmd += ["--threads", *map(str, alternate)]
    for item in extra:
        cmd += ["--set", item]
    out = subprocess.run(cmd, env=env, capture_output=True, text=True, check=True).stdout
    return json.loads(out.strip().splitlines()[-1])


def plot(table, path):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(figsize=(6, 4))
    for threads, group in table.groupby("threads"):
        ax.plot(group["n_particles"], group["particle_steps_per_s"] / 1e6, "o-",
                label=f"{threads} thread(s)")
    ax.axhline(1.0, color="grey", ls="--", lw=0.8, label="issue 2 floor at 90k, 2 threads")
    ax.set(xlabel="particles (fluid + wall)", ylabel="million particle-steps / s",
           title="scoursph dam break, paper's method")
    ax.legend()
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--steps", type=int, default=20)
    parser.add_argument("--repeats", type=int, default=3)
    parser.add_argument("--rounds", type=int, default=3)
    parser.add_argument("--sizes", nargs="*", default=list(SIZES))
    args = parser.parse_args()
    rows, ratios = [], []
    for round_ in range(args.rounds):
        for label in args.sizes:
            r = measure(SIZES[label], 2, args.steps, args.repeats, alternate=(1, 2))
            for threads, wall_s in r["wall_s_by_threads"].items():
                rate = r["n_particles"] * r["steps"] / wall_s
                rows.append({"n_particles": r["n_particles"], "threads": int(threads),
                             "steps": r["steps"], "wall_s": wall_s,
                             "particle_steps_per_s": rate, "peak_rss_mb": r["peak_rss_mb"]})
            speedup = r["speedup"]["2"]
            ratios.append({"n_particles": r["n_particles"], "round": round_ + 1,
                           "speedup_2_threads": speedup})
            rates = ", ".join(f"{row['particle_steps_per_s'] / 1e6:.2f}" for row in rows[-2:])
            print(f"round {round_ + 1}, {label}: {r['n_particles']} particles, 1 / 2 threads: "
                  f"{rates} M particle-steps/s, speed-up {speedup:.2f}, peak RSS "
                  f"{r['peak_rss_mb']:.0f} MB", flush=True)
    table = (pd.DataFrame(rows)
             .groupby(["n_particles", "threads", "steps"], as_index=False)
             [["wall_s", "particle_steps_per_s", "peak_rss_mb"]].median())
    RESULTS.mkdir(exist_ok=True)
    table.to_csv(RESULTS / "throughput.csv", index=False)
    ratios = pd.DataFrame(ratios)
    ratios.to_csv(RESULTS / "speedup.csv", index=False)
    plot(table, RESULTS / "throughput.png")
    medians = ratios.groupby("n_particles")["speedup_2_threads"]
    print("2-thread speed-up, median over rounds (range):",
          {n: f"{g.median():.2f} ({g.min():.2f}-{g.max():.2f})" for n, g in medians})


if __name__ == "__main__":
    main()
