"""PySPH's WCSPH on the dam break to T = 2.5: its surge front against the same references as
scoursph's, for the speed-accuracy study (rule run_pysph_case).

    python benchmarks/pysph_front.py --across 40 --out results/studies/speed_accuracy_pysph/pysph_a40.json
        [--until-s 0.18] [--threads 1]

Both codes start from the same particles (``peer_pysph.write_particles``: scoursph's initial
columns of config/scenes/dam_break.yaml at dx = a / across) and PySPH runs the WCSPH scheme of
``_pysph_dam_break.py`` (artificial viscosity alpha = 0.1, XSPH 0.5, no density diffusion, the
EPEC two-evaluation integrator, a fixed step of scoursph's first acoustic step) in its own
environment, benchmarks/.venv-pysph (built the first time, a few minutes). The JSON holds the
wall time of the run after PySPH's code generation, its particles and steps, and the front's
RMS errors from ``scoursph.post.dam_break_accuracy`` (no residual height: not recorded).
"""
import argparse
import json
import os
import subprocess
import tempfile
from pathlib import Path

import numpy as np
import pandas as pd

from peer_pysph import HERE, VENV_PYTHON, ensure_pysph, write_particles
from scoursph.post.dam_break_accuracy import front_and_height_errors
from scoursph.post.surge import dimensionless_front

COLUMN_WIDTH = 0.1   # a [m]


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--across", type=int, required=True)
    parser.add_argument("--out", required=True)
    parser.add_argument("--until-s", type=float, default=0.18)
    parser.add_argument("--threads", type=int, default=1)
    parser.add_argument("--reference-dir", default=str(HERE.parent / "data" / "reference"))
    args = parser.parse_args()
    ensure_pysph()
    with tempfile.TemporaryDirectory() as work:
        particles = Path(work) / "particles.npz"
        write_particles(args.across, particles)
        env = {**os.environ, "OMP_NUM_THREADS": str(args.threads)}
        command = [str(VENV_PYTHON), str(HERE / "_pysph_dam_break.py"), "--particles",
                   str(particles), "--until-s", str(args.until_s)]
        if args.threads > 1:
            command.append("--openmp")
        out = subprocess.run(command, env=env, capture_output=True, text=True, check=True)
    run = json.loads(out.stdout.strip().splitlines()[-1])
    series = pd.DataFrame(dimensionless_front(np.array(run["t_s"]), np.array(run["front_m"]),
                                              float("nan"), COLUMN_WIDTH))
    result = {"variant": "PySPH WCSPH", "a_over_dx": args.across, "status": run["status"],
              "wall_time_s": run["wall_time_s"], "particles": run["n_particles"],
              "steps": run["steps"], "particle_steps": run["steps"] * run["n_particles"],
              **front_and_height_errors(series, args.reference_dir)}
    Path(args.out).parent.mkdir(parents=True, exist_ok=True)
    Path(args.out).write_text(json.dumps(result, indent=1))
    print(result)


if __name__ == "__main__":
    main()
