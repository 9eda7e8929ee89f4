"""Restart equality on 1 and 2 threads: the T21 scene at dx = 20 mm for 0.3 s, run straight
through, and interrupted by SIGINT (after the third progress line) then resumed.

    python benchmarks/restart_equality.py      # writes benchmarks/results/restart_equality.csv

For each thread count, the largest difference between the two runs' snapshots in position
[m], velocity [m/s] and pressure [Pa] (0 means bit-identical).
"""
import os
import signal
import subprocess
import sys
import tempfile
from pathlib import Path

import h5py
import numpy as np
import pandas as pd

REPO = Path(__file__).resolve().parents[1]
SETTINGS = ["resolution.dx=0.02", "output.end_time=0.3", "output.interval=0.05",
            "output.bed.interval=0.05", "output.log_every=20", "output.progress_every_s=0.2"]


def start(out: Path, threads: int, *extra):
    command = [sys.executable, "-m", "scoursph.steps.run_sph",
               str(REPO / "config/scenes/t21_scour.yaml"), str(out),
               *[a for s in SETTINGS for a in ("--set", s)],
               "--checkpoint-dir", str(out / "ckpt"), *extra]
    return subprocess.Popen(command, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True,
                            env={**os.environ, "NUMBA_NUM_THREADS": str(threads)})


def largest_differences(a: Path, b: Path) -> dict:
    worst = {"position": 0.0, "velocity": 0.0, "p": 0.0}
    with h5py.File(a, "r") as fa, h5py.File(b, "r") as fb:
        assert sorted(fa["snapshots"]) == sorted(fb["snapshots"])
        for name in fa["snapshots"]:
            for key in worst:
                diff = np.abs(fa["snapshots"][name][key][...] - fb["snapshots"][name][key][...])
                worst[key] = max(worst[key], float(diff.max()))
    return worst


def main():
    rows = []
    with tempfile.TemporaryDirectory() as tmp:
        for threads in (1, 2):
            base = Path(tmp) / f"threads{threads}"
            reference = start(base / "reference", threads)
            interrupted = start(base / "interrupted", threads)
            lines = 0
            for line in interrupted.stdout:
                lines += line.startswith("t = ")
                if lines == 3:
                    break
            interrupted.send_signal(signal.SIGINT)
            interrupted.communicate()
            resumed = start(base / "interrupted", threads, "--resume")
            assert resumed.wait() == 0 and reference.wait() == 0
            worst = largest_differences(base / "reference/particles.h5",
                                        base / "interrupted/particles.h5")
            rows.append({"threads": threads, "interrupted_exit_status": interrupted.returncode,
                         **{f"max_diff_{k}": v for k, v in worst.items()}})
            print(rows[-1], flush=True)
    out = REPO / "benchmarks/results/restart_equality.csv"
    out.parent.mkdir(parents=True, exist_ok=True)
    pd.DataFrame(rows).to_csv(out, index=False)


if __name__ == "__main__":
    main()
