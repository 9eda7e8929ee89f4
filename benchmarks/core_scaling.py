"""What two threads can give on this machine, apart from the solver: two loops timed on 1 and
2 threads, one latency-bound (a chain of square roots per element: each thread waits on its
own results) and one throughput-bound (vectorised multiply-adds over an array that fits in
L1: the execution units are the limit). Two cores of their own give 2x on both; two
hardware threads that share a core give about 2x on the first and much less on the second.

    python benchmarks/core_scaling.py [--repeats 50]

Writes benchmarks/results/core_scaling.csv (median wall time of each loop on 1 and 2 threads
and the speed-up).
"""
import argparse
from pathlib import Path

import numba
import numpy as np
import pandas as pd
from numba import njit, prange

from scoursph.post.model_cost import median_s

RESULTS = Path(__file__).resolve().parent / "results"


@njit(parallel=True)
def latency_bound(a, out, reps):
    for i in prange(a.size):
        s = 0.0
        for r in range(reps):
            s += np.sqrt(a[i] + r)
        out[i] = s


@njit(parallel=True, fastmath=True)
def throughput_bound(a, out, reps):
    for c in prange(out.size):       # one chunk per thread, each the whole array
        s = 0.0
        for r in range(reps):
            for i in range(a.size):
                s += a[i] * 1.0001 + r
        out[c] = s


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeats", type=int, default=50)
    args = parser.parse_args()
    a = np.random.default_rng(0).random(4096)
    loops = {
        # the same total work on 1 and 2 threads: 2700 elements x 35 square roots
        "latency-bound (sqrt chain, 2700 x 35)": lambda: latency_bound(a[:2700], np.empty(2700), 35),
        # two chunks of 2000 passes over 4096 elements: 1 thread does both, 2 threads one each
        "throughput-bound (vector FMA, L1-resident)": lambda: throughput_bound(a, np.empty(2), 2000),
    }
    rows = []
    for name, function in loops.items():
        times = {}
        for threads in (1, 2):
            numba.set_num_threads(threads)
            times[threads] = median_s(function, args.repeats)
        rows.append({"loop": name, "wall_1_thread_s": times[1], "wall_2_threads_s": times[2],
                     "speed_up": times[1] / times[2]})
        print(f"{name}: speed-up on 2 threads {times[1] / times[2]:.2f}", flush=True)
    RESULTS.mkdir(exist_ok=True)
    pd.DataFrame(rows).to_csv(RESULTS / "core_scaling.csv", index=False)


if __name__ == "__main__":
    main()
