"""Do two versions of the code compute the same flow? Largest difference after N steps.

    python benchmarks/code_equality.py --baseline-src DIR [--cases t21_default ...]
        [--steps 200] [--threads 2]

From each case's developed state (``scene_throughput.py``), this source tree and the one in
DIR (its ``src``, e.g. a ``git worktree`` of an older commit) each take --steps steps; the
particles are matched by id and the largest absolute difference of position [m], velocity
[m/s], density [kg/m^3] and pressure [Pa] is written to benchmarks/results/code_equality.csv,
beside the scale of each (the largest |value|) so that round-off reads as about 1e-12 of it.
"""
import argparse
from pathlib import Path

import numpy as np
import pandas as pd

from scene_throughput import CASES, RESULTS, child, developed_state

FIELDS = {"x": "m", "z": "m", "u": "m/s", "w": "m/s", "rho": "kg/m^3", "p": "Pa", "k": "m^2/s^2"}


def by_id(path):
    saved = np.load(path)
    order = np.argsort(saved["pid"])
    return {name: saved[name][order] for name in (*FIELDS, "pid")}


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--baseline-src", type=Path, required=True)
    parser.add_argument("--cases", nargs="*", default=["sill_default", "t21_default"],
                        choices=list(CASES))
    parser.add_argument("--steps", type=int, default=200)
    parser.add_argument("--threads", type=int, default=2)
    args = parser.parse_args()
    rows = []
    for case in args.cases:
        scene, dx, _, _ = CASES[case]
        state = developed_state(case)
        runs = {}
        for code, src in (("current", None), ("baseline", args.baseline_src)):
            out = RESULTS / "states" / f"{case}_{code}_after_{args.steps}.npz"
            child(["--scene", scene, "--dx", str(dx), "--state", str(state),
                   "--save-after", str(args.steps), str(out)], src, args.threads)
            runs[code] = by_id(out)
        a, b = runs["current"], runs["baseline"]
        same_particles = a["pid"].size == b["pid"].size and np.array_equal(a["pid"], b["pid"])
        row = {"case": case, "steps": args.steps, "particles": a["pid"].size,
               "same_particles": same_particles}
        for name, unit in FIELDS.items():
            if same_particles:
                row[f"max_diff_{name}_{unit}"] = float(np.max(np.abs(a[name] - b[name])))
            row[f"scale_{name}_{unit}"] = float(np.max(np.abs(b[name])))
        print(row, flush=True)
        rows.append(row)
    pd.DataFrame(rows).to_csv(RESULTS / "code_equality.csv", index=False)


if __name__ == "__main__":
    main()
