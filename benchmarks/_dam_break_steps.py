"""Child process of the benchmarks: time N steps of the dam break after JIT warm-up.

Prints one JSON line: n_particles, steps, wall_s (median of repeats), peak_rss_mb.
Thread count comes from NUMBA_NUM_THREADS, set by the parent.
"""
import argparse
import json
import resource
import statistics
import time
from pathlib import Path

from scoursph.run import prepare
from scoursph.scene import load_scene

SCENE = Path(__file__).resolve().parents[1] / "config" / "scenes" / "dam_break.yaml"


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--across", type=int, required=True, help="particles across a")
    parser.add_argument("--steps", type=int, default=20)
    parser.add_argument("--repeats", type=int, default=3)
    parser.add_argument("--set", action="append", default=[])
    args = parser.parse_args()
    scene = load_scene(SCENE, [f"resolution.dx={0.1 / args.across}", *args.set])
    state, model = prepare(scene)
    for _ in range(3):                       # compile (or load the cache) and settle
        model.step(state)
    walls = []
    for _ in range(args.repeats):
        start = time.perf_counter()
        for _ in range(args.steps):
            model.step(state)
        walls.append(time.perf_counter() - start)
    rss_mb = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024.0
    print(json.dumps({"n_particles": state.n, "steps": args.steps,
                      "wall_s": statistics.median(walls), "peak_rss_mb": rss_mb}))


if __name__ == "__main__":
    main()
