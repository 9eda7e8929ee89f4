"""Throughput of the dam break with the paper's method at about 10k, 40k and 90k particles
on 1 and 2 threads (issue 2). Writes benchmarks/results/throughput.csv and throughput.png.

    python benchmarks/throughput.py [--steps 20] [--repeats 3] [--rounds 3]

Each configuration runs in its own process (NUMBA_NUM_THREADS fixed before numba starts);
wall_s is the median over repeats of a fixed number of steps after JIT warm-up; a step is one
full two-stage time step. particle_steps_per_s counts all particles, walls included. The
1- and 2-thread runs of a size alternate, --rounds times, and the CSV holds the median over
rounds: on a shared machine one run alone can be off by 1.5x.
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


def measure(across, threads, steps, repeats, extra=()):
    env = {**os.environ, "NUMBA_NUM_THREADS": str(threads)}
    cmd = [sys.executable, str(HERE / "_dam_break_steps.py"), "--across", str(across),
           "--steps", str(steps), "--repeats", str(repeats)]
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
    rows = []
    for round_ in range(args.rounds):
        for label in args.sizes:
            for threads in (1, 2):
                r = measure(SIZES[label], threads, args.steps, args.repeats)
                r.update(threads=threads,
                         particle_steps_per_s=r["n_particles"] * r["steps"] / r["wall_s"])
                print(f"round {round_ + 1}, {label}: {r['n_particles']} particles, {threads} "
                      f"thread(s): {r['particle_steps_per_s'] / 1e6:.2f} M particle-steps/s, "
                      f"peak RSS {r['peak_rss_mb']:.0f} MB", flush=True)
                rows.append(r)
    table = (pd.DataFrame(rows)
             .groupby(["n_particles", "threads", "steps"], as_index=False)
             [["wall_s", "particle_steps_per_s", "peak_rss_mb"]].median())
    RESULTS.mkdir(exist_ok=True)
    table.to_csv(RESULTS / "throughput.csv", index=False)
    plot(table, RESULTS / "throughput.png")
    speedup = table.pivot(index="n_particles", columns="threads", values="particle_steps_per_s")
    print("2-thread speed-up:", (speedup[2] / speedup[1]).round(2).to_dict())


if __name__ == "__main__":
    main()
