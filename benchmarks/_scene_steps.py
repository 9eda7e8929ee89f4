"""Child process of ``scene_throughput.py``: time a window of developed flow of one scene.

    python benchmarks/_scene_steps.py --scene t21_scour --dx 0.0125 --state FILE.npz
                                      [--window-s 0.05] [--profile] [--save-after N FILE.npz]
                                      [--set KEY=VALUE ...]

The state comes from FILE.npz (the live arrays of a ``ParticleState``, written by
``scene_throughput.py`` after it ran the scene for its development time), so that every code
version and thread count times the same flow. The model is built afresh from the scene and
takes the saved arrays; one evaluation and 3 steps (JIT warm-up, cached) come before the
window. The window is a fixed simulated time (--window-s), not a step count: a step count
from rest times a list that is rarely rebuilt. Thread count: NUMBA_NUM_THREADS, set by the
parent. Prints one JSON line: particles, steps, wall_s, simulated_s, rebuilds_per_step and,
with --profile, compiled_s (the time inside numba-compiled functions of scoursph, from
cProfile over a second window of the same length) and profiled_wall_s (that window's wall
time); 1 - compiled_s / profiled_wall_s counts everything else (interpreter, NumPy calls from
Python, the profiler's own overhead) as Python time: an upper bound.
--save-after N FILE writes the live arrays after N steps from the loaded state (the
round-off comparison of two code versions); --develop-s S runs the scene from its initial
state for S seconds and saves the state to --state (``scene_throughput.developed_state``).
"""
import argparse
import cProfile
import json
import pstats
import time
from pathlib import Path

import numpy as np

from scoursph.run import prepare
from scoursph.scene import load_scene

SCENES = Path(__file__).resolve().parents[1] / "config" / "scenes"


def load_state(path, scene):
    """The scene's model and a state holding the saved live arrays."""
    state, model = prepare(scene)
    saved = np.load(path)
    n = int(saved["n"])
    if n > state.capacity:
        raise SystemExit(f"{path}: {n} particles exceed the scene's capacity {state.capacity}")
    for name, values in state.arrays.items():
        # a field that the saving code did not have (one added since) starts at zero
        values[:n] = saved[name] if name in saved.files else 0
    state.n = n
    state.layout += 1
    return state, model


def save_state(path, state):
    np.savez(path, n=state.n, **{name: state.live(name) for name in state.arrays})


def compiled_code_keys():
    """cProfile keys (file, line, name) of the numba dispatchers of scoursph."""
    import sys

    from numba.core.registry import CPUDispatcher
    keys = set()
    for name, module in list(sys.modules.items()):
        if not name.startswith("scoursph"):
            continue
        for value in vars(module).values():
            if isinstance(value, CPUDispatcher):
                code = value.py_func.__code__
                keys.add((code.co_filename, code.co_firstlineno, code.co_name))
    return keys


def run_window(model, state, window_s):
    simulated, steps = 0.0, 0
    while simulated < window_s:
        simulated += model.step(state)[0]
        steps += 1
    return steps, simulated


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--scene", required=True)
    parser.add_argument("--dx", type=float, required=True)
    parser.add_argument("--state", required=True,
                        help="the saved state to time from; with --develop-s, where to save it")
    parser.add_argument("--develop-s", type=float, default=0.0,
                        help="run the scene from its initial state for this long [s] and save "
                             "the state to --state instead of timing")
    parser.add_argument("--window-s", type=float, default=0.05)
    parser.add_argument("--profile", action="store_true")
    parser.add_argument("--save-after", nargs=2, metavar=("STEPS", "FILE"))
    parser.add_argument("--set", action="append", default=[], metavar="KEY=VALUE",
                        help="a scene override beyond the dx (repeatable)")
    args = parser.parse_args()
    scene = load_scene(SCENES / f"{args.scene}.yaml", [f"resolution.dx={args.dx}", *args.set])
    if args.develop_s > 0.0:
        state, model = prepare(scene)
        model.evaluate(state)
        run_window(model, state, args.develop_s)
        save_state(args.state, state)
        print(json.dumps({"particles": state.n, "developed_s": args.develop_s}))
        return
    state, model = load_state(args.state, scene)
    model.evaluate(state)
    if args.save_after:
        for _ in range(int(args.save_after[0])):
            model.step(state)
        save_state(args.save_after[1], state)
        print(json.dumps({"particles": state.n, "steps": int(args.save_after[0])}))
        return
    for _ in range(3):
        model.step(state)
    builds = model.builds
    start = time.perf_counter()
    steps, simulated = run_window(model, state, args.window_s)
    wall = time.perf_counter() - start
    result = {"particles": state.n, "steps": steps, "wall_s": wall, "simulated_s": simulated,
              "rebuilds_per_step": (model.builds - builds) / steps}
    if args.profile:
        profile = cProfile.Profile()
        start = time.perf_counter()
        profile.enable()
        profiled_steps, _ = run_window(model, state, args.window_s)
        profile.disable()
        profiled_wall = time.perf_counter() - start
        keys = compiled_code_keys()
        compiled = sum(entry[2] for key, entry in pstats.Stats(profile).stats.items()
                       if key in keys)
        # scaled to the steps of the timed window
        result["compiled_s"] = compiled / profiled_steps * steps
        result["profiled_wall_s"] = profiled_wall / profiled_steps * steps
    print(json.dumps(result))


if __name__ == "__main__":
    main()
