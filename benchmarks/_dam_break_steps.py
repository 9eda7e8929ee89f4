"""Child process of the benchmarks: time N steps of the dam break after JIT warm-up.

Prints one JSON line: n_particles, steps, wall_s (median of repeats), peak_rss_mb.
Thread count comes from NUMBA_NUM_THREADS, set by the parent. With --threads 1 2 the thread
counts take turns within each repeat in this one process (numba.set_num_threads, the list
rebuilt for the new count), and the line also holds wall_s_by_threads (median per count) and
speedup (median over repeats of each repeat's ratio of the first count's time to the others'):
side by side, so that a slow spell of the shared machine hits both counts alike.
"""
import argparse
import json
import resource
import statistics
import time
from pathlib import Path

import numba

from scoursph.run import prepare
from scoursph.scene import load_scene

SCENE = Path(__file__).resolve().parents[1] / "config" / "scenes" / "dam_break.yaml"


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--across", type=int, required=True, help="particles across a")
    parser.add_argument("--steps", type=int, default=20)
    parser.add_argument("--repeats", type=int, default=3)
    parser.add_argument("--set", action="append", default=[])
    parser.add_argument("--threads", type=int, nargs="*", default=[],
                        help="thread counts to alternate (at most NUMBA_NUM_THREADS)")
    args = parser.parse_args()
    scene = load_scene(SCENE, [f"resolution.dx={0.1 / args.across}", *args.set])
    state, model = prepare(scene)
    for _ in range(3):                       # compile (or load the cache) and settle
        model.step(state)
    counts = args.threads or [numba.get_num_threads()]
    walls = {threads: [] for threads in counts}
    for _ in range(args.repeats):
        for threads in counts:
            numba.set_num_threads(threads)
            model.rebuild_neighbours(state)     # the wall sweep's per-thread parts
            start = time.perf_counter()
            for _ in range(args.steps):
                model.step(state)
            walls[threads].append(time.perf_counter() - start)
    rss_mb = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024.0
    result = {"n_particles": state.n, "steps": args.steps,
              "wall_s": statistics.median(walls[counts[0]]), "peak_rss_mb": rss_mb}
    if len(counts) > 1:
        result["wall_s_by_threads"] = {t: statistics.median(w) for t, w in walls.items()}
        result["speedup"] = {t: statistics.median(a / b for a, b in zip(walls[counts[0]], w))
                             for t, w in walls.items() if t != counts[0]}
    print(json.dumps(result))


if __name__ == "__main__":
    main()
